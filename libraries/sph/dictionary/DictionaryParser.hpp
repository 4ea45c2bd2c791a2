#pragma once
// Internal to the dictionary library (Dictionary.cpp, DictionaryParser.cpp,
// DictionaryAccess.cpp): the parser and the helpers the three share.
#include "sph/dictionary/Dictionary.hpp"
#include "sph/dictionary/Tokenizer.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace sph {

namespace dictionaryDetail {

inline const char* const headerKey = "FoamFile";

std::string childScope(const std::string& parent, const std::string& key);
std::string join(const std::vector<std::string>& words, const std::string& sep);
std::vector<std::string> splitPath(const std::string& path);
// The closest candidate within a small distance, or "" if none is close.
std::string closestMatch(const std::string& word, const std::vector<std::string>& candidates);
bool parseDouble(const std::string& s, double& v);
// Accepts "42" and also integral floats such as "1e3".
bool parseInteger(const std::string& s, long long& v);
std::string formatNumber(double v);
std::string writeKey(const std::string& key);
std::string writeNode(const ValueNode& n);
std::string writeNodes(const std::vector<ValueNode>& nodes);
std::string writeInlineDict(const Dictionary& d);
bool readFile(const std::string& path, std::string& text);
std::filesystem::path canonicalOf(const std::string& path);

}  // namespace dictionaryDetail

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
    void pushInclude(const std::string& file) { includeStack_.push_back({dictionaryDetail::canonicalOf(file), file}); }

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
        std::filesystem::path canonical;
        std::string shown;
    };
    std::vector<IncludedFile> includeStack_;  // files being read, to detect cycles
};

}  // namespace sph
