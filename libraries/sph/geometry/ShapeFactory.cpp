// Picks a region's shape by name and checks its keywords, so a typo in a
// shape parameter is an error instead of a silently ignored line.
#include "sph/geometry/BoxShape.hpp"
#include "sph/geometry/CylinderShape.hpp"
#include "sph/geometry/SoilSpec.hpp"
#include "sph/geometry/StlShape.hpp"
#include "sph/dictionary/Dictionary.hpp"

namespace sph {

const std::vector<std::string>& commonRegionKeys() {
    static const std::vector<std::string> keys = [] {
        std::vector<std::string> k{"shape", "phase", "mode", "keep", "velocity", "density", "hydrostatic", "poreWater", "jitter", "jitterSeed", "fields"};
        k.insert(k.end(), soilKeys().begin(), soilKeys().end());  // checked against the phase in FillSpec.cpp
        return k;
    }();
    return keys;
}

namespace {

std::vector<std::string> shapeKeys(const std::string& shape, int dim) {
    if (shape == "box") return {"min", "max", "open"};
    if (shape == "cylinder") return dim == 3 ? std::vector<std::string>{"centre", "radius", "axis", "length", "open"}
                                             : std::vector<std::string>{"centre", "radius"};
    return {"file"};
}

}  // namespace

template <int D>
std::unique_ptr<Shape<D>> makeShape(const Dictionary& r, Real dp, bool wallMode, const std::string& caseDir) {
    const std::string shape = r.getWord("shape", shapeNames());
    std::vector<std::string> allowed = commonRegionKeys();
    for (const auto& k : shapeKeys(shape, D)) allowed.push_back(k);
    r.checkKeys(allowed);
    if (shape == "box") return readBoxShape<D>(r, dp, wallMode);
    if (shape == "cylinder") return readCylinderShape<D>(r, dp, wallMode);
    return readStlShape<D>(r, dp, caseDir);
}

template std::unique_ptr<Shape<2>> makeShape<2>(const Dictionary&, Real, bool, const std::string&);
template std::unique_ptr<Shape<3>> makeShape<3>(const Dictionary&, Real, bool, const std::string&);

}  // namespace sph
