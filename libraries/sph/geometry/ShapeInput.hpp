#pragma once
// Reading shape parameters with errors that name the fillDict line.
#include "sph/core/Types.hpp"
#include "sph/dictionary/Dictionary.hpp"

#include <algorithm>
#include <string>
#include <vector>

namespace sph {

// A point or direction with exactly D components.
template <int D>
Vec<D> readVector(const Dictionary& d, const std::string& key) {
    const auto v = d.get<std::vector<double>>(key);
    if (int(v.size()) != D)
        d.fail(key, "expected " + std::to_string(D) + " components (the case is " + std::to_string(D) +
                        "D), got " + std::to_string(v.size()));
    Vec<D> out;
    for (int k = 0; k < D; ++k) out[k] = v[k];
    return out;
}

// The `open` list of a wallLayers region: which faces get no layers.
inline std::vector<std::string> readOpenFaces(const Dictionary& d, const std::vector<std::string>& valid,
                                              bool wallMode) {
    if (!d.found("open")) return {};
    if (!wallMode) d.fail("open", "is only used with mode wallLayers");
    const auto faces = d.get<std::vector<std::string>>("open");
    for (const auto& f : faces)
        if (std::find(valid.begin(), valid.end(), f) == valid.end()) {
            std::string list;
            for (const auto& v : valid) list += (list.empty() ? "" : ", ") + v;
            d.fail("open", "unknown face '" + f + "'; valid choices are: " + list);
        }
    return faces;
}

inline bool contains(const std::vector<std::string>& v, const std::string& w) {
    return std::find(v.begin(), v.end(), w) != v.end();
}

}  // namespace sph
