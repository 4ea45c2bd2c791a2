#pragma once

#include "sph/dictionary/InputError.hpp"

#include <Eigen/Core>

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

namespace sph {

class Dictionary;

namespace detail {

// Owning pointer that deep-copies, so that Dictionary (a tree) is a value type.
template <class T>
class DeepPtr {
public:
    DeepPtr() = default;
    explicit DeepPtr(std::unique_ptr<T> p) : p_(std::move(p)) {}
    DeepPtr(const DeepPtr& o) : p_(o.p_ ? std::make_unique<T>(*o.p_) : nullptr) {}
    DeepPtr(DeepPtr&&) noexcept = default;
    DeepPtr& operator=(const DeepPtr& o) {
        if (this != &o) p_ = o.p_ ? std::make_unique<T>(*o.p_) : nullptr;
        return *this;
    }
    DeepPtr& operator=(DeepPtr&&) noexcept = default;

    T* get() const { return p_.get(); }
    T& operator*() const { return *p_; }
    T* operator->() const { return p_.get(); }
    explicit operator bool() const { return p_ != nullptr; }

private:
    std::unique_ptr<T> p_;
};

template <class>
inline constexpr bool alwaysFalse = false;

}  // namespace detail

// One node of a parsed value: a single token, a ( ... ) list, or a { ... }
// dictionary that appears inside a list (e.g. "regions ( box { min (0 0); } );").
struct ValueNode {
    enum class Kind { Word, Number, String, List, Dict };

    Kind kind = Kind::Word;
    std::string text;                  // Word / Number (as written) / String (unescaped)
    int line = 0;                      // where it was written
    std::vector<ValueNode> items;      // List
    detail::DeepPtr<Dictionary> dict;  // Dict

    ValueNode();
    ValueNode(Kind k, std::string t, int line);
    // Out of line: they need the complete Dictionary type.
    ValueNode(const ValueNode&);
    ValueNode(ValueNode&&) noexcept;
    ValueNode& operator=(const ValueNode&);
    ValueNode& operator=(ValueNode&&) noexcept;
    ~ValueNode();

    bool isScalar() const { return kind == Kind::Word || kind == Kind::Number || kind == Kind::String; }
    // Same structure and text (line numbers are ignored).
    bool operator==(const ValueNode& o) const;
    bool operator!=(const ValueNode& o) const { return !(*this == o); }
};

// An OpenFOAM-style dictionary: ordered "keyword value;" entries and
// "keyword { ... }" sub-dictionaries, read with #include and $macro support.
// Every error is an InputError naming the file and line.
class Dictionary {
public:
    Dictionary();

    static Dictionary fromFile(const std::string& path);
    static Dictionary fromString(const std::string& text, const std::string& sourceName = "<string>");

    const std::string& name() const { return name_; }  // file stem, or the sub-dict keyword
    const std::string& fileName() const { return file_; }
    int line() const { return line_; }          // where this dictionary starts
    int endLine() const { return endLine_; }    // where it ends (its '}' or the last line)
    const std::string& scope() const { return scope_; }  // "functions/front"; "" at top level

    bool found(const std::string& key) const;
    bool isDict(const std::string& key) const;
    std::vector<std::string> keys() const;  // in file order, without FoamFile
    int lineOf(const std::string& key) const;
    const std::string& fileOf(const std::string& key) const;  // differs from fileName() for #included entries
    const Dictionary& subDict(const std::string& key) const;
    // nullptr if absent; still an error if present but not a dictionary.
    const Dictionary* subDictPtr(const std::string& key) const;
    // The raw token tree of a value entry (error if missing or a sub-dictionary).
    const std::vector<ValueNode>& value(const std::string& key) const;

    // Supported T: double, float, int, long, std::size_t, bool, std::string,
    // std::vector<double>, std::vector<int>, std::vector<std::string>,
    // std::vector<std::vector<double>>, Eigen::Vector2d, Eigen::Vector3d.
    template <class T>
    T get(const std::string& key) const;
    // Falls back only when the key is absent; a malformed value is still an error.
    template <class T>
    T getOrDefault(const std::string& key, const T& deflt) const;
    // So that getOrDefault("name", "text") yields a std::string.
    std::string getOrDefault(const std::string& key, const char* deflt) const;

    double getPositive(const std::string& key) const;                      // > 0
    double getInRange(const std::string& key, double lo, double hi) const;  // lo <= v <= hi
    std::string getWord(const std::string& key, const std::vector<std::string>& valid) const;
    std::string getWordOrDefault(const std::string& key, const std::vector<std::string>& valid,
                                 const std::string& deflt) const;

    // The value as text, e.g. "(0 -9.81 0)"; a sub-dictionary gives its "{ ... }" block.
    std::string valueText(const std::string& key) const;

    // Error (at the first offending entry) if any keyword is not in `allowed`.
    void checkKeys(const std::vector<std::string>& allowed) const;
    // Throws "<file>:<line>: keyword '<key>': <message>" (the dictionary's
    // location when the key is absent).
    [[noreturn]] void fail(const std::string& key, const std::string& message) const;
    // The same location without the "keyword '<key>': " prefix, for callers
    // that phrase the message themselves: throw d.errorAt("kernel", "...");
    InputError errorAt(const std::string& key, const std::string& message) const;

    // Editing (for a foamDictionary-like utility). `path` is '/'-separated;
    // missing sub-dictionaries are created. valueText is parsed like a file
    // value ("(0 0 1)", "{ type box; }"); a trailing ';' is optional.
    void set(const std::string& path, const std::string& valueText);
    bool remove(const std::string& path);  // false if nothing was there
    const Dictionary& lookupPath(const std::string& path) const;  // "a/b" sub-dict path

    // OpenFOAM layout (FoamFile header first, 4-space indent); parses back to
    // an equal dictionary. Comments are not kept.
    std::string toString() const;

    // Same entries and values (line numbers and file names are ignored).
    bool operator==(const Dictionary& o) const;
    bool operator!=(const Dictionary& o) const { return !(*this == o); }

private:
    friend class DictionaryParser;

    struct Entry {
        std::string key;
        std::string file;
        int line = 0;
        std::vector<ValueNode> value;      // for a value entry
        detail::DeepPtr<Dictionary> dict;  // for a sub-dictionary entry
    };

    const Entry* findEntry(const std::string& key) const;
    Entry* findEntry(const std::string& key);
    const Entry& requireEntry(const std::string& key) const;
    void addEntry(Entry e);
    void rename(const std::string& name, const std::string& scope);

    std::string describe() const;
    InputError missingKeyError(const std::string& key) const;
    [[noreturn]] void failEntry(const Entry& e, const std::string& message) const;
    [[noreturn]] void failExpected(const Entry& e, const std::string& expected) const;

    const ValueNode& scalarOf(const Entry& e, const std::string& expected) const;
    const ValueNode& listOf(const Entry& e, const std::string& expected) const;
    double numberOf(const Entry& e) const;
    long long integerOf(const Entry& e, long long lo, long long hi, const std::string& expected) const;
    std::vector<double> numbersOf(const Entry& e, const std::string& expected) const;
    std::vector<double> fixedNumbersOf(const Entry& e, std::size_t n) const;

    void writeEntry(std::string& out, const Entry& e, int indent) const;

    std::string name_;
    std::string file_;
    std::string scope_;
    int line_ = 0;
    int endLine_ = 0;
    std::vector<Entry> entries_;
};

template <class T>
T Dictionary::get(const std::string&) const {
    static_assert(detail::alwaysFalse<T>, "Dictionary::get<T>: unsupported type");
    return T();
}

template <> double Dictionary::get<double>(const std::string&) const;
template <> float Dictionary::get<float>(const std::string&) const;
template <> int Dictionary::get<int>(const std::string&) const;
template <> long Dictionary::get<long>(const std::string&) const;
template <> std::size_t Dictionary::get<std::size_t>(const std::string&) const;
template <> bool Dictionary::get<bool>(const std::string&) const;
template <> std::string Dictionary::get<std::string>(const std::string&) const;
template <> std::vector<double> Dictionary::get<std::vector<double>>(const std::string&) const;
template <> std::vector<int> Dictionary::get<std::vector<int>>(const std::string&) const;
template <> std::vector<std::string> Dictionary::get<std::vector<std::string>>(const std::string&) const;
template <> std::vector<std::vector<double>> Dictionary::get<std::vector<std::vector<double>>>(const std::string&) const;
template <> Eigen::Vector2d Dictionary::get<Eigen::Vector2d>(const std::string&) const;
template <> Eigen::Vector3d Dictionary::get<Eigen::Vector3d>(const std::string&) const;

template <class T>
T Dictionary::getOrDefault(const std::string& key, const T& deflt) const {
    return found(key) ? get<T>(key) : deflt;
}

}  // namespace sph
