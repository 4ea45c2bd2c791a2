#include "sph/dictionary/Tokenizer.hpp"

#include "sph/dictionary/InputError.hpp"

#include <cctype>
#include <charconv>
#include <system_error>
#include <utility>

namespace sph {

namespace {

bool isSpace(char c) { return std::isspace(static_cast<unsigned char>(c)) != 0; }
bool isPunct(char c) { return c == '{' || c == '}' || c == '(' || c == ')' || c == ';'; }
bool isDigit(char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; }

}  // namespace

std::string Token::display() const {
    switch (kind) {
        case Kind::String: return Tokenizer::quote(text);
        case Kind::Macro: return "$" + text;
        case Kind::Directive: return "#" + text;
        case Kind::End: return "end of file";
        default: return text;
    }
}

Tokenizer::Tokenizer(std::string text, std::string fileName)
    : text_(std::move(text)), file_(std::move(fileName)) {}

bool Tokenizer::isNumber(const std::string& s) {
    // Cheap shape check first: from_chars alone would accept "inf" and "nan",
    // which OpenFOAM treats as words.
    const std::size_t i = (!s.empty() && (s[0] == '+' || s[0] == '-')) ? 1 : 0;
    if (i >= s.size()) return false;
    const bool startsLikeNumber = isDigit(s[i]) || (s[i] == '.' && i + 1 < s.size() && isDigit(s[i + 1]));
    if (!startsLikeNumber) return false;
    for (char c : s)
        if (!isDigit(c) && c != '.' && c != 'e' && c != 'E' && c != '+' && c != '-') return false;
    double v = 0;
    const char* end = s.data() + s.size();
    const char* begin = s.data() + (s[0] == '+' ? 1 : 0);  // from_chars rejects a leading '+'
    const auto res = std::from_chars(begin, end, v);
    // Out of range still counts as a number; the typed getters report it.
    return res.ptr == end && (res.ec == std::errc() || res.ec == std::errc::result_out_of_range);
}

std::string Tokenizer::quote(const std::string& s) {
    std::string out = "\"";
    for (char c : s) {
        if (c == '"' || c == '\\') out += '\\';
        out += c;
    }
    return out + "\"";
}

char Tokenizer::peek(std::size_t ahead) const {
    return pos_ + ahead < text_.size() ? text_[pos_ + ahead] : '\0';
}

void Tokenizer::advance() {
    if (text_[pos_] == '\n') ++line_;
    ++pos_;
}

bool Tokenizer::atCommentStart() const { return peek() == '/' && (peek(1) == '/' || peek(1) == '*'); }

void Tokenizer::skipSpaceAndComments() {
    while (!atEnd()) {
        if (isSpace(peek())) {
            advance();
        } else if (peek() == '/' && peek(1) == '/') {
            while (!atEnd() && peek() != '\n') advance();
        } else if (peek() == '/' && peek(1) == '*') {
            const int start = line_;
            advance();
            advance();
            while (!(peek() == '*' && peek(1) == '/')) {
                if (atEnd()) throw InputError("unterminated comment: '/*' has no matching '*/'", file_, start);
                advance();
            }
            advance();
            advance();
        } else {
            return;
        }
    }
}

std::vector<Token> Tokenizer::tokenize() {
    std::vector<Token> out;
    for (;;) {
        skipSpaceAndComments();
        if (atEnd()) {
            out.push_back(make(Token::Kind::End, "", line_));
            return out;
        }
        out.push_back(nextToken());
    }
}

Token Tokenizer::make(Token::Kind kind, std::string text, int line) const {
    Token t;
    t.kind = kind;
    t.text = std::move(text);
    t.file = file_;
    t.line = line;
    return t;
}

Token Tokenizer::nextToken() {
    const int line = line_;
    const char c = peek();
    if (isPunct(c)) {
        advance();
        return make(Token::Kind::Punct, std::string(1, c), line);
    }
    if (c == '"') return readString();
    if (c == '$') return readMacro();
    if (c == '#' && std::isalpha(static_cast<unsigned char>(peek(1)))) {
        advance();
        return make(Token::Kind::Directive, readWordText(), line);
    }
    std::string w = readWordText();
    const Token::Kind kind = isNumber(w) ? Token::Kind::Number : Token::Kind::Word;
    return make(kind, std::move(w), line);
}

// A word runs up to whitespace, punctuation, a quote or a comment. Like
// OpenFOAM, a balanced "(...)" without spaces stays part of the word, so
// div(phi,U) is one word while "uniform (0 0 0)" is a word and a list.
std::string Tokenizer::readWordText() {
    const std::size_t start = pos_;
    while (!atEnd()) {
        const char c = peek();
        if (isSpace(c) || c == '"' || c == '{' || c == '}' || c == ';' || c == ')' || atCommentStart()) break;
        if (c == '(') {
            const std::size_t close = matchingParen(pos_);
            if (pos_ == start || close == std::string::npos) break;
            pos_ = close + 1;  // no newline inside, so the line count is unchanged
            continue;
        }
        advance();
    }
    if (pos_ == start) advance();  // never stall on an odd character
    return text_.substr(start, pos_ - start);
}

std::size_t Tokenizer::matchingParen(std::size_t open) const {
    int depth = 0;
    for (std::size_t i = open; i < text_.size(); ++i) {
        const char c = text_[i];
        if (c == '(') {
            ++depth;
        } else if (c == ')') {
            if (--depth == 0) return i;
        } else if (isSpace(c) || c == '"' || c == '{' || c == '}' || c == ';') {
            return std::string::npos;
        }
    }
    return std::string::npos;
}

Token Tokenizer::readString() {
    const int start = line_;
    advance();  // opening quote
    std::string s;
    for (;;) {
        // A raw newline almost always means a forgotten closing quote; stopping
        // here reports it at the right line instead of swallowing the file.
        if (atEnd() || peek() == '\n')
            throw InputError("unterminated string: missing closing '\"'", file_, start);
        const char c = peek();
        if (c == '\\' && (peek(1) == '"' || peek(1) == '\\')) {
            s += peek(1);
            advance();
            advance();
        } else if (c == '\\' && peek(1) == '\n') {  // line continuation
            advance();
            advance();
        } else if (c == '"') {
            advance();
            return make(Token::Kind::String, std::move(s), start);
        } else {
            s += c;
            advance();
        }
    }
}

// $name, $a/b (path from the top-level dictionary) or ${a/b}.
Token Tokenizer::readMacro() {
    const int line = line_;
    advance();  // '$'
    std::string name;
    if (peek() == '{') {
        advance();
        while (peek() != '}') {
            if (atEnd() || peek() == '\n') throw InputError("unterminated macro: '${' has no matching '}'", file_, line);
            name += peek();
            advance();
        }
        advance();
    } else {
        while (!atEnd()) {
            const char c = peek();
            if (isSpace(c) || isPunct(c) || c == '"' || c == '$' || atCommentStart()) break;
            name += c;
            advance();
        }
    }
    if (name.empty()) throw InputError("'$' must be followed by a keyword name", file_, line);
    return make(Token::Kind::Macro, std::move(name), line);
}

}  // namespace sph
