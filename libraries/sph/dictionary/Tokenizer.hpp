#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace sph {

// One lexical token of an OpenFOAM-style dictionary, with its origin so that
// every later error can name the file and line.
struct Token {
    enum class Kind {
        Word,       // identifier-like: application, p_rgh, Wendland.C2, div(phi,U)
        Number,     // 1, -9.81, 1e-4 (text kept exactly as written)
        String,     // "..." (text holds the contents, escapes resolved)
        Punct,      // one of { } ( ) ;
        Macro,      // $name or ${a/b} (text holds the name without '$')
        Directive,  // #include (text holds the name without '#')
        End         // end of input
    };

    Kind kind = Kind::End;
    std::string text;
    std::string file;
    int line = 0;

    bool is(char c) const { return kind == Kind::Punct && text.size() == 1 && text[0] == c; }
    // The token as it would be written in a file, for error messages.
    std::string display() const;
};

// Splits dictionary text into tokens, skipping whitespace and both comment
// styles. Throws InputError for unterminated comments and strings.
class Tokenizer {
public:
    Tokenizer(std::string text, std::string fileName);

    // All tokens, always terminated by one End token (which carries the last line).
    std::vector<Token> tokenize();

    // True if `s` is a complete int/float literal ("1", "-9.81", "1e-4").
    static bool isNumber(const std::string& s);
    // `s` in double quotes with '"' and '\' escaped, so it reads back unchanged.
    static std::string quote(const std::string& s);

private:
    char peek(std::size_t ahead = 0) const;
    bool atEnd() const { return pos_ >= text_.size(); }
    void advance();
    bool atCommentStart() const;
    void skipSpaceAndComments();
    Token nextToken();
    Token make(Token::Kind kind, std::string text, int line) const;
    std::string readWordText();
    std::size_t matchingParen(std::size_t open) const;
    Token readString();
    Token readMacro();

    std::string text_;
    std::string file_;
    std::size_t pos_ = 0;
    int line_ = 1;
};

}  // namespace sph
