#pragma once
// Reading a function object's own dictionary: points checked against the case
// dimension (a bad point names its own line), axis names, allowed keywords.
#include "sph/core/Types.hpp"
#include "sph/dictionary/Dictionary.hpp"
#include "sph/dictionary/InputError.hpp"

#include <string>
#include <vector>

namespace sph::fo {

// The base class's keys plus the type's own, so that a typo is an error, not a silent default.
inline void checkFunctionKeys(const Dictionary& d, std::vector<std::string> own) {
    own.insert(own.end(), {"type", "writeControl", "writeInterval"});
    d.checkKeys(own);
}

inline std::string componentsMessage(std::size_t got, int D) {
    return "expected " + std::to_string(D) + " components (the case is " + std::to_string(D) + "D), got " +
           std::to_string(got);
}

template <int D>
Vec<D> toVec(const std::vector<double>& v) {
    Vec<D> x;
    for (int k = 0; k < D; ++k) x[k] = v[k];
    return x;
}

template <int D>
Vec<D> readPoint(const Dictionary& d, const std::string& key) {
    const auto v = d.get<std::vector<double>>(key);
    if (int(v.size()) != D) d.fail(key, componentsMessage(v.size(), D));
    return toVec<D>(v);
}

template <int D>
Vec<D> readPointOrDefault(const Dictionary& d, const std::string& key, const Vec<D>& deflt) {
    return d.found(key) ? readPoint<D>(d, key) : deflt;
}

// A non-empty list of points "((x y) (x y) ...)"; an error names the line of the offending point.
template <int D>
std::vector<Vec<D>> readPoints(const Dictionary& d, const std::string& key) {
    const auto rows = d.get<std::vector<std::vector<double>>>(key);
    if (rows.empty()) d.fail(key, "expected at least one point");
    const auto& items = d.value(key).front().items;  // get<> has checked the shape
    std::vector<Vec<D>> out;
    for (std::size_t k = 0; k < rows.size(); ++k) {
        if (int(rows[k].size()) != D)
            throw InputError("keyword '" + key + "': point " + std::to_string(k) + ": " +
                                 componentsMessage(rows[k].size(), D),
                             d.fileOf(key), items[k].line);
        out.push_back(toVec<D>(rows[k]));
    }
    return out;
}

template <int D>
std::vector<std::string> axisNames() {
    return D == 2 ? std::vector<std::string>{"x", "y"} : std::vector<std::string>{"x", "y", "z"};
}

// Axis index of the word under key (x, y or z where D = 3).
template <int D>
int readAxis(const Dictionary& d, const std::string& key) {
    const std::string w = d.getWord(key, axisNames<D>());
    return w == "x" ? 0 : w == "y" ? 1 : 2;
}

// The `up` axis of a measurement: as given (>= 0), else the axis of the largest
// gravity component (the last axis when g is zero).
template <int D>
int upAxisOf(int given, const Vec<D>& g) {
    if (given >= 0) return given;
    int k = D - 1;
    if (g.norm() > 0) g.cwiseAbs().maxCoeff(&k);
    return k;
}

}  // namespace sph::fo
