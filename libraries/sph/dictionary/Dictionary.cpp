#include "sph/dictionary/Dictionary.hpp"

#include "sph/dictionary/DictionaryParser.hpp"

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

namespace dictionaryDetail {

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

}  // namespace dictionaryDetail

using namespace dictionaryDetail;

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
