// Picks a region's shape by name from the registered shapes; each shape checks
// its keywords, so a typo in a shape parameter is an error instead of a
// silently ignored line.
#include "sph/geometry/Shape.hpp"

#include "sph/dictionary/Dictionary.hpp"
#include "sph/geometry/SoilSpec.hpp"

namespace sph {

template class RunTimeSelection<Shape<2>, const Dictionary&, Real, bool, const std::string&>;
template class RunTimeSelection<Shape<3>, const Dictionary&, Real, bool, const std::string&>;

std::vector<std::string> shapeNames() { return ShapeSelection<2>::names(); }

const std::vector<std::string>& commonRegionKeys() {
    static const std::vector<std::string> keys = [] {
        std::vector<std::string> k{"shape", "phase", "mode", "keep", "velocity", "density", "hydrostatic", "poreWater", "maxPoreSpacing", "saturation", "jitter", "jitterSeed", "fields"};
        k.insert(k.end(), soilKeys().begin(), soilKeys().end());  // checked against the phase in FillSpec.cpp
        return k;
    }();
    return keys;
}

std::vector<std::string> regionKeysWith(const std::vector<std::string>& shapeKeys) {
    std::vector<std::string> k = commonRegionKeys();
    k.insert(k.end(), shapeKeys.begin(), shapeKeys.end());
    return k;
}

template <int D>
std::unique_ptr<Shape<D>> makeShape(const Dictionary& r, Real dp, bool wallMode, const std::string& caseDir) {
    return ShapeSelection<D>::make(r.getWord("shape", shapeNames()), r, dp, wallMode, caseDir);
}

template std::unique_ptr<Shape<2>> makeShape<2>(const Dictionary&, Real, bool, const std::string&);
template std::unique_ptr<Shape<3>> makeShape<3>(const Dictionary&, Real, bool, const std::string&);

}  // namespace sph
