#include "sph/dictionary/DictionaryParser.hpp"

#include <algorithm>
#include <filesystem>
#include <utility>

namespace fs = std::filesystem;

namespace sph {

using namespace dictionaryDetail;

void DictionaryParser::parseRoot(const std::string& text, const std::string& file, Dictionary& into) {
    into.file_ = file;
    into.name_ = fs::path(file).stem().string();
    into.line_ = 1;
    Stream ts{Tokenizer(text, file).tokenize()};
    scopes_ = {&into};
    parseEntries(ts, into, false);
    expectEndOfFile(ts);
    const std::vector<Token>& t = ts.tokens;
    into.endLine_ = t.size() >= 2 ? t[t.size() - 2].line : 1;  // the last token's line
}

// A stray '}' ends parseEntries early; at file level that is an error.
void DictionaryParser::expectEndOfFile(const Stream& ts) {
    const Token& t = ts.peek();
    if (t.kind != Token::Kind::End)
        throw InputError("unexpected '" + t.display() + "': no dictionary is open here (too many closing braces?)",
                         t.file, t.line);
}

void DictionaryParser::parseEntries(Stream& ts, Dictionary& dict, bool dropHeader) {
    for (;;) {
        const Token& t = ts.peek();
        if (t.kind == Token::Kind::End || t.is('}')) return;
        ts.next();
        switch (t.kind) {
            case Token::Kind::Punct:
                if (t.is(';')) break;  // tolerate stray ';' such as "};"
                throw InputError("expected a keyword, got '" + t.text + "'", t.file, t.line);
            case Token::Kind::Directive: directive(ts, t, dict); break;
            case Token::Kind::Macro: mergeMacro(ts, t, dict); break;
            default: parseEntry(ts, t, dict, dropHeader);
        }
    }
}

void DictionaryParser::parseEntry(Stream& ts, const Token& key, Dictionary& dict, bool dropHeader) {
    Entry e;
    e.key = key.text;
    e.file = key.file;
    e.line = key.line;
    if (ts.peek().is('{')) {
        const Token& open = ts.next();
        e.dict = parseDictBody(ts, open, key.text, childScope(dict.scope_, key.text));
        e.dict->line_ = key.line;
    } else {
        e.value = parseValue(ts, key);
        // "key $someDict;" copies that dictionary.
        if (e.value.size() == 1 && e.value[0].kind == ValueNode::Kind::Dict) {
            e.dict = std::move(e.value[0].dict);
            e.value.clear();
            e.dict->rename(key.text, childScope(dict.scope_, key.text));
        } else {
            // A dictionary among other tokens ("key $someDict (1 2);") is neither a
            // value nor a sub-dictionary (found by the fuzzer: it wrote back as a
            // sub-dictionary followed by stray tokens).
            for (const auto& n : e.value)
                if (n.kind == ValueNode::Kind::Dict)
                    throw InputError("keyword '" + key.text + "': a macro that names a dictionary must be the whole value "
                                     "(\"" + key.text + " $name;\"), not one of several tokens", key.file, n.line);
        }
    }
    // An included file's own header must not replace the includer's.
    if (dropHeader && e.key == headerKey) return;
    dict.addEntry(std::move(e));
}

detail::DeepPtr<Dictionary> DictionaryParser::parseDictBody(Stream& ts, const Token& open, const std::string& name,
                                                            const std::string& scope) {
    auto sub = std::make_unique<Dictionary>();
    sub->name_ = name;
    sub->scope_ = scope;
    sub->file_ = open.file;
    sub->line_ = open.line;
    scopes_.push_back(sub.get());
    parseEntries(ts, *sub, false);
    scopes_.pop_back();
    const Token& close = ts.next();
    if (!close.is('}'))
        throw InputError("dictionary '" + name + "' is missing its closing '}' (reached end of file)", open.file,
                         open.line);
    sub->endLine_ = close.line;
    return detail::DeepPtr<Dictionary>(std::move(sub));
}

ValueNode DictionaryParser::scalarNode(const Token& t) {
    const auto kind = t.kind == Token::Kind::Number   ? ValueNode::Kind::Number
                      : t.kind == Token::Kind::String ? ValueNode::Kind::String
                                                      : ValueNode::Kind::Word;
    return ValueNode(kind, t.text, t.line);
}

std::vector<ValueNode> DictionaryParser::parseValue(Stream& ts, const Token& key) {
    const std::string where = "keyword '" + key.text + "': ";
    std::vector<ValueNode> out;
    for (;;) {
        const Token& t = ts.next();
        switch (t.kind) {
            case Token::Kind::End:
                throw InputError(where + "missing ';' at the end of the value (reached end of file)", key.file,
                                 key.line);
            case Token::Kind::Punct:
                if (t.is(';')) return out;
                if (t.is('(')) {
                    out.push_back(parseList(ts, t, key, childScope(scopes_.back()->scope_, key.text)));
                    break;
                }
                if (t.is(')')) throw InputError(where + "unexpected ')' without a matching '('", t.file, t.line);
                // '{' or '}' after a value: the ';' ending it was forgotten.
                throw InputError(where + "missing ';' at the end of the value (found '" + t.text + "' on line " +
                                     std::to_string(t.line) + ")",
                                 key.file, key.line);
            case Token::Kind::Macro: expandMacro(t, out); break;
            case Token::Kind::Directive:
                throw InputError(where + "'#" + t.text + "' is not allowed inside a value (missing ';'?)", t.file,
                                 t.line);
            default: out.push_back(scalarNode(t));
        }
    }
}

ValueNode DictionaryParser::parseList(Stream& ts, const Token& open, const Token& key, const std::string& scope) {
    const std::string where =
        "keyword '" + key.text + "': list opened at line " + std::to_string(open.line) + " ";
    ValueNode list(ValueNode::Kind::List, "", open.line);
    for (;;) {
        const Token& t = ts.next();
        switch (t.kind) {
            case Token::Kind::End:
                throw InputError(where + "is missing its closing ')' (reached end of file)", open.file, open.line);
            case Token::Kind::Punct:
                if (t.is(')')) return list;
                if (t.is('(')) {
                    list.items.push_back(parseList(ts, t, key, scope));
                } else if (t.is('{')) {
                    // "name { ... }" inside a list: keep the name as a word before the dict.
                    const bool named = !list.items.empty() && list.items.back().kind == ValueNode::Kind::Word;
                    const std::string name = named ? list.items.back().text : "";
                    ValueNode d(ValueNode::Kind::Dict, "", t.line);
                    d.dict = parseDictBody(ts, t, name, scope + "/" + (named ? name : "{}"));
                    list.items.push_back(std::move(d));
                } else {
                    throw InputError(where + "is missing its closing ')' (found '" + t.text + "' on line " +
                                         std::to_string(t.line) + ")",
                                     open.file, open.line);
                }
                break;
            case Token::Kind::Macro: expandMacro(t, list.items); break;
            case Token::Kind::Directive:
                throw InputError("'#" + t.text + "' is not allowed inside a list", t.file, t.line);
            default: list.items.push_back(scalarNode(t));
        }
    }
}

// $name looks in the open dictionaries, innermost first; $a/b (or $/a/b) is a
// path from the top-level dictionary.
const DictionaryParser::Entry& DictionaryParser::resolveMacro(const Token& t) const {
    const std::string& name = t.text;
    if (name.find('/') == std::string::npos) {
        for (auto it = scopes_.rbegin(); it != scopes_.rend(); ++it)
            if (const Entry* e = (*it)->findEntry(name)) return *e;
        throw InputError("unknown macro '$" + name + "': no keyword '" + name +
                             "' above this point in this or an enclosing dictionary",
                         t.file, t.line);
    }
    std::vector<std::string> parts = splitPath(name[0] == '/' ? name.substr(1) : name);
    const Dictionary* d = &top_;
    std::string walked;
    for (std::size_t i = 0; i < parts.size(); ++i) {
        const Entry* e = d->findEntry(parts[i]);
        if (!e) {
            const std::string in = walked.empty() ? "the top-level dictionary" : "dictionary '" + walked + "'";
            throw InputError("unknown macro '$" + name + "': no keyword '" + parts[i] + "' in " + in, t.file,
                             t.line);
        }
        if (i + 1 == parts.size()) return *e;
        walked = childScope(walked, parts[i]);
        if (!e->dict)
            throw InputError("unknown macro '$" + name + "': '" + walked + "' is not a dictionary", t.file, t.line);
        d = e->dict.get();
    }
    throw InputError("unknown macro '$" + name + "'", t.file, t.line);  // unreachable: parts is never empty
}

void DictionaryParser::expandMacro(const Token& t, std::vector<ValueNode>& out) const {
    const Entry& e = resolveMacro(t);
    if (e.dict) {
        ValueNode d(ValueNode::Kind::Dict, "", t.line);
        d.dict = e.dict;
        out.push_back(std::move(d));
    } else {
        out.insert(out.end(), e.value.begin(), e.value.end());
    }
}

// "$someDict;" at keyword position merges that dictionary's entries here.
void DictionaryParser::mergeMacro(Stream& ts, const Token& t, Dictionary& dict) {
    const Entry& e = resolveMacro(t);
    if (!e.dict)
        throw InputError("macro '$" + t.text + "' is used in place of a keyword, so it must name a dictionary",
                         t.file, t.line);
    const Dictionary copy = *e.dict;  // copy first: adding may reallocate the entry it lives in
    for (const Entry& sub : copy.entries_) dict.addEntry(sub);
    if (ts.peek().is(';')) ts.next();
}

void DictionaryParser::directive(Stream& ts, const Token& t, Dictionary& dict) {
    if (t.text != "include" && t.text != "includeIfPresent")
        throw InputError("unknown directive '#" + t.text + "'; supported directives are: #include, #includeIfPresent",
                         t.file, t.line);
    const Token& fileTok = ts.next();
    if (fileTok.kind != Token::Kind::String && fileTok.kind != Token::Kind::Word)
        throw InputError("#" + t.text + " must be followed by a file name in quotes, got '" + fileTok.display() + "'",
                         t.file, t.line);
    include(fileTok, t, dict, t.text == "includeIfPresent");
}

// Paths are relative to the including file's folder.
void DictionaryParser::include(const Token& fileTok, const Token& at, Dictionary& dict, bool optional) {
    const fs::path asGiven(fileTok.text);
    const fs::path resolved = asGiven.is_absolute() ? asGiven : fs::path(at.file).parent_path() / asGiven;
    const std::string shown = resolved.lexically_normal().string();
    std::string text;
    if (!readFile(shown, text)) {
        if (optional) return;
        std::string msg = "cannot open include file '" + fileTok.text + "'";
        if (shown != fileTok.text) msg += " (looked for '" + shown + "')";
        throw InputError(msg, at.file, at.line);
    }
    const fs::path canonical = canonicalOf(shown);
    for (const auto& f : includeStack_) {
        if (f.canonical != canonical) continue;
        std::string chain;
        for (const auto& g : includeStack_) chain += g.shown + " -> ";
        throw InputError("include cycle: " + chain + shown, at.file, at.line);
    }
    includeStack_.push_back({canonical, shown});
    Stream ts{Tokenizer(text, shown).tokenize()};
    parseEntries(ts, dict, true);
    expectEndOfFile(ts);
    includeStack_.pop_back();
}

// The value of Dictionary::set: parsed as the entry "key <valueText>;" in the
// scope of `into`, so $macros resolve as they would in the file.
void DictionaryParser::parseSetValue(const std::string& valueText, const std::string& key,
                                     std::vector<Dictionary*> scopes, Dictionary& into) {
    const std::string source = "<value of '" + childScope(into.scope_, key) + "'>";
    std::vector<Token> tokens = Tokenizer(valueText, source).tokenize();
    const bool isDict = tokens.front().is('{');
    const bool hasSemicolon = tokens.size() >= 2 && tokens[tokens.size() - 2].is(';');
    if (!isDict && !hasSemicolon) {
        Token semi = tokens.back();
        semi.kind = Token::Kind::Punct;
        semi.text = ";";
        tokens.insert(tokens.end() - 1, semi);
    }
    Token keyTok;
    keyTok.kind = Token::Kind::Word;
    keyTok.text = key;
    keyTok.file = source;
    keyTok.line = 1;
    Stream ts{std::move(tokens)};
    scopes_ = std::move(scopes);
    parseEntry(ts, keyTok, into, false);
    if (ts.peek().is(';')) ts.next();
    if (ts.peek().kind != Token::Kind::End)
        throw InputError("unexpected '" + ts.peek().display() + "' after the value", source, ts.peek().line);
}

}  // namespace sph
