// Typed access to a dictionary's entries, with the errors that name the file,
// the line and what was expected.
#include "sph/dictionary/DictionaryParser.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace sph {

using namespace dictionaryDetail;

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
}  // namespace sph
