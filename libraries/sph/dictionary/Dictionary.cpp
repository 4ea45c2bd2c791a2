#include "sph/dictionary/Dictionary.hpp"

#include "sph/dictionary/Tokenizer.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <system_error>
#include <utility>

namespace fs = std::filesystem;

namespace sph {

namespace {

const char* const headerKey = "FoamFile";

std::string childScope(const std::string& parent, const std::string& key) {
    return parent.empty() ? key : parent + "/" + key;
}

std::string join(const std::vector<std::string>& words, const std::string& sep) {
    std::string out;
    for (std::size_t i = 0; i < words.size(); ++i) out += (i ? sep : "") + words[i];
    return out;
}

std::vector<std::string> splitPath(const std::string& path) {
    std::vector<std::string> parts;
    std::string cur;
    for (char c : path) {
        if (c == '/') {
            parts.push_back(cur);
            cur.clear();
        } else {
            cur += c;
        }
    }
    parts.push_back(cur);
    return parts;
}

// Levenshtein distance, for "did you mean" hints on typos.
std::size_t editDistance(const std::string& a, const std::string& b) {
    std::vector<std::size_t> prev(b.size() + 1), cur(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j) prev[j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i) {
        cur[0] = i;
        for (std::size_t j = 1; j <= b.size(); ++j)
            cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1)});
        std::swap(prev, cur);
    }
    return prev[b.size()];
}

// The closest candidate within a small distance, or "" if none is close.
std::string closestMatch(const std::string& word, const std::vector<std::string>& candidates) {
    // Short words allow one edit: "x" vs "B" is not a typo worth suggesting.
    const std::size_t maxDist = word.size() <= 4 ? 1 : word.size() <= 8 ? 2 : word.size() / 4;
    std::string best;
    std::size_t bestDist = maxDist + 1;
    for (const auto& c : candidates) {
        const std::size_t d = editDistance(word, c);
        if (d < bestDist && d < c.size()) {
            best = c;
            bestDist = d;
        }
    }
    return best;
}

bool parseDouble(const std::string& s, double& v) {
    const char* begin = s.data() + (!s.empty() && s[0] == '+' ? 1 : 0);
    const char* end = s.data() + s.size();
    const auto res = std::from_chars(begin, end, v);
    return res.ptr == end && res.ec == std::errc();
}

// Accepts "42" and also integral floats such as "1e3".
bool parseInteger(const std::string& s, long long& v) {
    const char* begin = s.data() + (!s.empty() && s[0] == '+' ? 1 : 0);
    const char* end = s.data() + s.size();
    const auto res = std::from_chars(begin, end, v);
    if (res.ptr == end && res.ec == std::errc()) return true;
    double d = 0;
    if (!parseDouble(s, d) || d != std::floor(d) || std::fabs(d) >= 9.2e18) return false;
    v = static_cast<long long>(d);
    return true;
}

std::string formatNumber(double v) {
    std::ostringstream os;
    os << v;
    return os.str();
}

// A keyword is written bare when it reads back as the same single token.
std::string writeKey(const std::string& key) {
    std::vector<Token> t = Tokenizer(key, "").tokenize();
    const bool bare = t.size() == 2 && t[0].text == key &&
                      (t[0].kind == Token::Kind::Word || t[0].kind == Token::Kind::Number);
    return bare ? key : Tokenizer::quote(key);
}

std::string writeInlineDict(const Dictionary& d);

std::string writeNodes(const std::vector<ValueNode>& nodes);

std::string writeNode(const ValueNode& n) {
    switch (n.kind) {
        case ValueNode::Kind::String: return Tokenizer::quote(n.text);
        case ValueNode::Kind::List: return "(" + writeNodes(n.items) + ")";
        case ValueNode::Kind::Dict: return writeInlineDict(*n.dict);
        default: return n.text;
    }
}

std::string writeNodes(const std::vector<ValueNode>& nodes) {
    std::string out;
    for (std::size_t i = 0; i < nodes.size(); ++i) out += (i ? " " : "") + writeNode(nodes[i]);
    return out;
}

// Dictionaries inside lists are written on one line: "{ type box; min (0 0); }".
std::string writeInlineDict(const Dictionary& d) {
    std::string out = "{ ";
    for (const auto& k : d.keys()) {
        if (d.isDict(k)) {
            out += writeKey(k) + " " + writeInlineDict(d.subDict(k)) + " ";
        } else {
            const std::string v = writeNodes(d.value(k));
            out += writeKey(k) + (v.empty() ? "" : " " + v) + "; ";
        }
    }
    return out + "}";
}

bool readFile(const std::string& path, std::string& text) {
    std::error_code ec;
    if (fs::is_directory(path, ec)) return false;
    std::ifstream in(path, std::ios::binary);
    if (!in) return false;
    std::ostringstream ss;
    ss << in.rdbuf();
    text = ss.str();
    return true;
}

fs::path canonicalOf(const std::string& path) {
    std::error_code ec;
    fs::path p = fs::weakly_canonical(path, ec);
    return ec ? fs::absolute(path).lexically_normal() : p;
}

}  // namespace

// ---------------------------------------------------------------- ValueNode
// Defined here, where Dictionary is complete (DeepPtr copies it).

ValueNode::ValueNode() = default;
ValueNode::ValueNode(Kind k, std::string t, int l) : kind(k), text(std::move(t)), line(l) {}
ValueNode::ValueNode(const ValueNode&) = default;
ValueNode::ValueNode(ValueNode&&) noexcept = default;
ValueNode& ValueNode::operator=(const ValueNode&) = default;
ValueNode& ValueNode::operator=(ValueNode&&) noexcept = default;
ValueNode::~ValueNode() = default;

bool ValueNode::operator==(const ValueNode& o) const {
    if (kind != o.kind) return false;
    switch (kind) {
        case Kind::List: return items == o.items;
        case Kind::Dict: return *dict == *o.dict;
        default: return text == o.text;
    }
}

// ---------------------------------------------------------------- parser

// Recursive-descent parser over the token stream of one file. It builds the
// tree directly, expanding #include and $macros as it goes (macros see only
// entries defined above them, like OpenFOAM).
class DictionaryParser {
public:
    using Entry = Dictionary::Entry;

    explicit DictionaryParser(Dictionary& top) : top_(top) {}

    void parseRoot(const std::string& text, const std::string& file, Dictionary& into);
    void parseSetValue(const std::string& valueText, const std::string& key, std::vector<Dictionary*> scopes,
                       Dictionary& into);
    void pushInclude(const std::string& file) { includeStack_.push_back({canonicalOf(file), file}); }

private:
    struct Stream {
        std::vector<Token> tokens;
        std::size_t pos = 0;
        const Token& peek() const { return tokens[pos]; }
        const Token& next() {
            const Token& t = tokens[pos];
            if (t.kind != Token::Kind::End) ++pos;
            return t;
        }
    };

    void parseEntries(Stream& ts, Dictionary& dict, bool dropHeader);
    void parseEntry(Stream& ts, const Token& key, Dictionary& dict, bool dropHeader);
    detail::DeepPtr<Dictionary> parseDictBody(Stream& ts, const Token& open, const std::string& name,
                                              const std::string& scope);
    std::vector<ValueNode> parseValue(Stream& ts, const Token& key);
    ValueNode parseList(Stream& ts, const Token& open, const Token& key, const std::string& scope);
    static ValueNode scalarNode(const Token& t);

    const Entry& resolveMacro(const Token& t) const;
    void expandMacro(const Token& t, std::vector<ValueNode>& out) const;
    void mergeMacro(Stream& ts, const Token& t, Dictionary& dict);
    void directive(Stream& ts, const Token& t, Dictionary& dict);
    void include(const Token& fileTok, const Token& at, Dictionary& dict, bool optional);
    static void expectEndOfFile(const Stream& ts);

    Dictionary& top_;                  // for scoped macros $a/b
    std::vector<Dictionary*> scopes_;  // open dictionaries, innermost last, for $name
    struct IncludedFile {
        fs::path canonical;
        std::string shown;
    };
    std::vector<IncludedFile> includeStack_;  // files being read, to detect cycles
};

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

// ---------------------------------------------------------------- reading

Dictionary::Dictionary() = default;

Dictionary Dictionary::fromFile(const std::string& path) {
    std::string text;
    if (!readFile(path, text)) throw InputError("cannot open dictionary file '" + path + "'", path, 0);
    Dictionary d;
    DictionaryParser parser(d);
    parser.pushInclude(path);
    parser.parseRoot(text, path, d);
    // Not even a FoamFile header: a file emptied by accident (a failed copy, a
    // full disk) would otherwise read as "all defaults" where every entry is optional.
    if (d.entries_.empty())
        throw InputError("dictionary file '" + path + "' is empty (no FoamFile header, no entries); restore it, or remove it where it is optional", path, 0);
    return d;
}

Dictionary Dictionary::fromString(const std::string& text, const std::string& sourceName) {
    Dictionary d;
    DictionaryParser parser(d);
    parser.parseRoot(text, sourceName, d);
    return d;
}

// Duplicates follow OpenFOAM's default (#inputMode merge): a later value
// replaces the earlier one in place; a later sub-dictionary is merged into an
// earlier one of the same name, its own entries winning.
void Dictionary::addEntry(Entry e) {
    Entry* old = findEntry(e.key);
    if (!old) {
        entries_.push_back(std::move(e));
    } else if (old->dict && e.dict) {
        for (Entry& sub : e.dict->entries_) old->dict->addEntry(std::move(sub));
    } else {
        *old = std::move(e);
    }
}

void Dictionary::rename(const std::string& name, const std::string& scope) {
    name_ = name;
    scope_ = scope;
    for (Entry& e : entries_)
        if (e.dict) e.dict->rename(e.dict->name_, childScope(scope, e.key));
}

// ---------------------------------------------------------------- lookup

const Dictionary::Entry* Dictionary::findEntry(const std::string& key) const {
    for (const Entry& e : entries_)
        if (e.key == key) return &e;
    return nullptr;
}

Dictionary::Entry* Dictionary::findEntry(const std::string& key) {
    return const_cast<Entry*>(static_cast<const Dictionary*>(this)->findEntry(key));
}

const Dictionary::Entry& Dictionary::requireEntry(const std::string& key) const {
    if (const Entry* e = findEntry(key)) return *e;
    throw missingKeyError(key);
}

bool Dictionary::found(const std::string& key) const { return findEntry(key) != nullptr; }

bool Dictionary::isDict(const std::string& key) const {
    const Entry* e = findEntry(key);
    return e && e->dict;
}

std::vector<std::string> Dictionary::keys() const {
    std::vector<std::string> out;
    for (const Entry& e : entries_)
        if (e.key != headerKey) out.push_back(e.key);
    return out;
}

int Dictionary::lineOf(const std::string& key) const { return requireEntry(key).line; }

const std::string& Dictionary::fileOf(const std::string& key) const { return requireEntry(key).file; }

const Dictionary& Dictionary::subDict(const std::string& key) const {
    const Entry& e = requireEntry(key);
    if (!e.dict) failExpected(e, "a sub-dictionary { ... }");
    return *e.dict;
}

const Dictionary* Dictionary::subDictPtr(const std::string& key) const {
    const Entry* e = findEntry(key);
    if (!e) return nullptr;
    if (!e->dict) failExpected(*e, "a sub-dictionary { ... }");
    return e->dict.get();
}

const std::vector<ValueNode>& Dictionary::value(const std::string& key) const {
    const Entry& e = requireEntry(key);
    if (e.dict) failEntry(e, "expected a value, got a sub-dictionary");
    return e.value;
}

const Dictionary& Dictionary::lookupPath(const std::string& path) const {
    const Dictionary* d = this;
    if (path.empty()) return *d;
    for (const std::string& part : splitPath(path)) d = &d->subDict(part);
    return *d;
}

// ---------------------------------------------------------------- errors

// "dictionary 'controlDict' (file system/controlDict)" or
// "dictionary 'functions/front' (lines 20-22 of system/controlDict)".
std::string Dictionary::describe() const {
    const std::string shownName = scope_.empty() ? name_ : scope_;
    std::string out = "dictionary '" + shownName + "'";
    if (file_.empty()) return out;
    if (scope_.empty() || line_ <= 0) return out + " (file " + file_ + ")";
    return out + " (lines " + std::to_string(line_) + "-" + std::to_string(endLine_) + " of " + file_ + ")";
}

InputError Dictionary::missingKeyError(const std::string& key) const {
    std::string msg = "keyword '" + key + "' is missing from " + describe();
    const std::string near = closestMatch(key, keys());
    if (!near.empty()) msg += "; did you mean '" + near + "' (line " + std::to_string(findEntry(near)->line) + ")?";
    return InputError(msg, file_, scope_.empty() ? 0 : line_);
}

InputError Dictionary::errorAt(const std::string& key, const std::string& message) const {
    if (const Entry* e = findEntry(key)) return InputError(message, e->file, e->line);
    return InputError(message, file_, scope_.empty() ? 0 : line_);
}

void Dictionary::fail(const std::string& key, const std::string& message) const {
    throw errorAt(key, "keyword '" + key + "': " + message);
}

void Dictionary::failEntry(const Entry& e, const std::string& message) const {
    throw InputError("keyword '" + e.key + "': " + message, e.file, e.line);
}

// "expected <what>, got '<value>'", with a hint when a value runs over several
// lines: that is nearly always a forgotten ';'.
void Dictionary::failExpected(const Entry& e, const std::string& expected) const {
    std::string got;
    if (e.dict) {
        got = "a sub-dictionary";
    } else if (e.value.empty()) {
        got = "nothing";
    } else {
        std::string text = writeNodes(e.value);
        if (text.size() > 80) text = text.substr(0, 77) + "...";
        got = "'" + text + "'";
        const int first = e.value.front().line;
        if (e.value.size() > 1 && e.value.back().line != first)
            got += " (missing ';' at the end of line " + std::to_string(first) + "?)";
    }
    failEntry(e, "expected " + expected + ", got " + got);
}

// ---------------------------------------------------------------- typed access

const ValueNode& Dictionary::scalarOf(const Entry& e, const std::string& expected) const {
    if (e.dict || e.value.size() != 1 || !e.value[0].isScalar()) failExpected(e, expected);
    return e.value[0];
}

// The list of a value: "(...)" or OpenFOAM's counted form "3(...)".
const ValueNode& Dictionary::listOf(const Entry& e, const std::string& expected) const {
    if (!e.dict && e.value.size() == 1 && e.value[0].kind == ValueNode::Kind::List) return e.value[0];
    if (!e.dict && e.value.size() == 2 && e.value[0].kind == ValueNode::Kind::Number &&
        e.value[1].kind == ValueNode::Kind::List) {
        long long n = -1;
        if (parseInteger(e.value[0].text, n) && n == static_cast<long long>(e.value[1].items.size()))
            return e.value[1];
    }
    failExpected(e, expected);
}

double Dictionary::numberOf(const Entry& e) const {
    const ValueNode& n = scalarOf(e, "a number");
    double v = 0;
    if (n.kind != ValueNode::Kind::Number) failExpected(e, "a number");
    if (!parseDouble(n.text, v)) failEntry(e, "number '" + n.text + "' is out of range");
    return v;
}

long long Dictionary::integerOf(const Entry& e, long long lo, long long hi, const std::string& expected) const {
    const ValueNode& n = scalarOf(e, expected);
    long long v = 0;
    if (n.kind != ValueNode::Kind::Number || !parseInteger(n.text, v) || v < lo || v > hi)
        failExpected(e, expected);
    return v;
}

std::vector<double> Dictionary::numbersOf(const Entry& e, const std::string& expected) const {
    const ValueNode& list = listOf(e, expected);
    std::vector<double> out;
    for (const ValueNode& item : list.items) {
        double v = 0;
        if (item.kind != ValueNode::Kind::Number || !parseDouble(item.text, v)) failExpected(e, expected);
        out.push_back(v);
    }
    return out;
}

std::vector<double> Dictionary::fixedNumbersOf(const Entry& e, std::size_t n) const {
    const std::string expected = "a list of " + std::to_string(n) + " numbers";
    std::vector<double> v = numbersOf(e, expected);
    if (v.size() != n) failExpected(e, expected);
    return v;
}

template <>
double Dictionary::get<double>(const std::string& key) const {
    return numberOf(requireEntry(key));
}

template <>
float Dictionary::get<float>(const std::string& key) const {
    return static_cast<float>(get<double>(key));
}

template <>
int Dictionary::get<int>(const std::string& key) const {
    return static_cast<int>(integerOf(requireEntry(key), std::numeric_limits<int>::min(),
                                      std::numeric_limits<int>::max(), "an integer"));
}

template <>
long Dictionary::get<long>(const std::string& key) const {
    return static_cast<long>(integerOf(requireEntry(key), std::numeric_limits<long>::min(),
                                       std::numeric_limits<long>::max(), "an integer"));
}

template <>
std::size_t Dictionary::get<std::size_t>(const std::string& key) const {
    return static_cast<std::size_t>(
        integerOf(requireEntry(key), 0, std::numeric_limits<long long>::max(), "a non-negative integer"));
}

template <>
bool Dictionary::get<bool>(const std::string& key) const {
    const Entry& e = requireEntry(key);
    const std::string expected = "a switch (yes/no, on/off, true/false)";
    const ValueNode& n = scalarOf(e, expected);
    if (n.text == "yes" || n.text == "on" || n.text == "true") return true;
    if (n.text == "no" || n.text == "off" || n.text == "false") return false;
    failExpected(e, expected);
}

template <>
std::string Dictionary::get<std::string>(const std::string& key) const {
    return scalarOf(requireEntry(key), "a word or string").text;
}

template <>
std::vector<double> Dictionary::get<std::vector<double>>(const std::string& key) const {
    return numbersOf(requireEntry(key), "a list of numbers");
}

template <>
std::vector<int> Dictionary::get<std::vector<int>>(const std::string& key) const {
    const Entry& e = requireEntry(key);
    const std::string expected = "a list of integers";
    std::vector<int> out;
    for (const ValueNode& item : listOf(e, expected).items) {
        long long v = 0;
        if (item.kind != ValueNode::Kind::Number || !parseInteger(item.text, v) ||
            v < std::numeric_limits<int>::min() || v > std::numeric_limits<int>::max())
            failExpected(e, expected);
        out.push_back(static_cast<int>(v));
    }
    return out;
}

template <>
std::vector<std::string> Dictionary::get<std::vector<std::string>>(const std::string& key) const {
    const Entry& e = requireEntry(key);
    const std::string expected = "a list of words";
    std::vector<std::string> out;
    for (const ValueNode& item : listOf(e, expected).items) {
        if (!item.isScalar()) failExpected(e, expected);
        out.push_back(item.text);
    }
    return out;
}

template <>
std::vector<std::vector<double>> Dictionary::get<std::vector<std::vector<double>>>(const std::string& key) const {
    const Entry& e = requireEntry(key);
    const std::string expected = "a list of lists of numbers";
    std::vector<std::vector<double>> out;
    for (const ValueNode& row : listOf(e, expected).items) {
        if (row.kind != ValueNode::Kind::List) failExpected(e, expected);
        std::vector<double> r;
        for (const ValueNode& item : row.items) {
            double v = 0;
            if (item.kind != ValueNode::Kind::Number || !parseDouble(item.text, v)) failExpected(e, expected);
            r.push_back(v);
        }
        out.push_back(std::move(r));
    }
    return out;
}

template <>
Eigen::Vector2d Dictionary::get<Eigen::Vector2d>(const std::string& key) const {
    const std::vector<double> v = fixedNumbersOf(requireEntry(key), 2);
    return Eigen::Vector2d(v[0], v[1]);
}

template <>
Eigen::Vector3d Dictionary::get<Eigen::Vector3d>(const std::string& key) const {
    const std::vector<double> v = fixedNumbersOf(requireEntry(key), 3);
    return Eigen::Vector3d(v[0], v[1], v[2]);
}

double Dictionary::getPositive(const std::string& key) const {
    const double v = get<double>(key);
    if (!(v > 0)) fail(key, "expected a positive number (> 0), got " + valueText(key));
    return v;
}

double Dictionary::getInRange(const std::string& key, double lo, double hi) const {
    const double v = get<double>(key);
    if (!(v >= lo && v <= hi))
        fail(key, "expected a number in the range [" + formatNumber(lo) + ", " + formatNumber(hi) + "], got " +
                      valueText(key));
    return v;
}

std::string Dictionary::getWord(const std::string& key, const std::vector<std::string>& valid) const {
    const std::string w = get<std::string>(key);
    if (std::find(valid.begin(), valid.end(), w) != valid.end()) return w;
    throw errorAt(key, "unknown " + key + " '" + w + "'; valid choices are: " + join(valid, ", "));
}

std::string Dictionary::getOrDefault(const std::string& key, const char* deflt) const {
    return getOrDefault<std::string>(key, deflt);
}

std::string Dictionary::getWordOrDefault(const std::string& key, const std::vector<std::string>& valid,
                                         const std::string& deflt) const {
    return found(key) ? getWord(key, valid) : deflt;
}

void Dictionary::checkKeys(const std::vector<std::string>& allowed) const {
    for (const Entry& e : entries_) {
        if (e.key == headerKey || std::find(allowed.begin(), allowed.end(), e.key) != allowed.end()) continue;
        std::string msg = "unknown keyword '" + e.key + "' in dictionary '" + (scope_.empty() ? name_ : scope_) + "'";
        const std::string near = closestMatch(e.key, allowed);
        if (!near.empty()) msg += " (did you mean '" + near + "'?)";
        throw InputError(msg + "; allowed keywords are: " + join(allowed, ", "), e.file, e.line);
    }
}

// ---------------------------------------------------------------- editing

void Dictionary::set(const std::string& path, const std::string& valueText) {
    const std::vector<std::string> parts = splitPath(path);
    for (const std::string& p : parts)
        if (p.empty()) throw InputError("invalid keyword path '" + path + "': empty component");
    std::vector<Dictionary*> scopes{this};
    Dictionary* d = this;
    for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
        Entry* e = d->findEntry(parts[i]);
        if (!e) {
            Entry created;
            created.key = parts[i];
            created.file = d->file_;
            created.dict = detail::DeepPtr<Dictionary>(std::make_unique<Dictionary>());
            created.dict->name_ = parts[i];
            created.dict->file_ = d->file_;
            created.dict->scope_ = childScope(d->scope_, parts[i]);
            d->entries_.push_back(std::move(created));
            e = &d->entries_.back();
        } else if (!e->dict) {
            throw InputError("cannot set '" + path + "': keyword '" + parts[i] + "' is not a dictionary", e->file,
                             e->line);
        }
        d = e->dict.get();
        scopes.push_back(d);
    }
    // Parse into a scratch dictionary, then replace (not merge) the old entry in place.
    Dictionary scratch;
    scratch.scope_ = d->scope_;
    scratch.file_ = d->file_;
    scopes.push_back(&scratch);
    DictionaryParser parser(*this);
    parser.parseSetValue(valueText, parts.back(), scopes, scratch);
    Entry& fresh = scratch.entries_.front();
    fresh.file = d->file_;
    fresh.line = 0;
    if (Entry* old = d->findEntry(fresh.key)) *old = std::move(fresh);
    else d->entries_.push_back(std::move(fresh));
}

bool Dictionary::remove(const std::string& path) {
    const std::vector<std::string> parts = splitPath(path);
    Dictionary* d = this;
    for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
        Entry* e = d->findEntry(parts[i]);
        if (!e || !e->dict) return false;
        d = e->dict.get();
    }
    const auto it = std::find_if(d->entries_.begin(), d->entries_.end(),
                                 [&](const Entry& e) { return e.key == parts.back(); });
    if (it == d->entries_.end()) return false;
    d->entries_.erase(it);
    return true;
}

// ---------------------------------------------------------------- writing

std::string Dictionary::valueText(const std::string& key) const {
    const Entry& e = requireEntry(key);
    if (!e.dict) return writeNodes(e.value);
    std::string out = "{\n";
    for (const Entry& sub : e.dict->entries_) writeEntry(out, sub, 1);
    return out + "}";
}

void Dictionary::writeEntry(std::string& out, const Entry& e, int indent) const {
    const std::string pad(4 * static_cast<std::size_t>(indent), ' ');
    const std::string key = writeKey(e.key);
    if (e.dict) {
        out += pad + key + "\n" + pad + "{\n";
        for (const Entry& sub : e.dict->entries_) writeEntry(out, sub, indent + 1);
        out += pad + "}\n";
        if (indent == 0) out += "\n";
        return;
    }
    const std::string value = writeNodes(e.value);
    if (value.empty()) {
        out += pad + key + ";\n";
        return;
    }
    // OpenFOAM aligns values at column 16.
    const std::size_t gap = key.size() < 15 ? 16 - key.size() : 1;
    out += pad + key + std::string(gap, ' ') + value + ";\n";
}

std::string Dictionary::toString() const {
    std::string out;
    const Entry* header = findEntry(headerKey);
    if (header) {
        out += "/*--------------------------------*- C++ -*----------------------------------*\\\n"
               "\\*---------------------------------------------------------------------------*/\n";
        writeEntry(out, *header, 0);
        out += "// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //\n\n";
    }
    for (const Entry& e : entries_)
        if (e.key != headerKey) writeEntry(out, e, 0);
    if (header) out += "\n// ************************************************************************* //\n";
    return out;
}

bool Dictionary::operator==(const Dictionary& o) const {
    if (keys() != o.keys()) return false;
    const Entry* h1 = findEntry(headerKey);
    const Entry* h2 = o.findEntry(headerKey);
    if (!h1 != !h2) return false;
    const auto same = [](const Entry& a, const Entry& b) {
        if (!a.dict != !b.dict) return false;
        return a.dict ? *a.dict == *b.dict : a.value == b.value;
    };
    if (h1 && !same(*h1, *h2)) return false;
    for (const std::string& k : keys())
        if (!same(*findEntry(k), *o.findEntry(k))) return false;
    return true;
}

}  // namespace sph
