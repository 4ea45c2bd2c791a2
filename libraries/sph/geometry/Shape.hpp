#pragma once
// A region's geometry as the filler sees it: a volume to fill and a band of
// wall layers. Both are predicates over lattice points plus a bounding box to
// scan, so a new shape only answers "is this point in?".
#include "sph/core/RunTimeSelection.hpp"
#include "sph/geometry/Lattice.hpp"

#include <memory>
#include <string>
#include <vector>

namespace sph {

class Dictionary;

template <int D>
class Shape {
public:
    virtual ~Shape() = default;

    // The volume `mode fill` fills.
    virtual Aabb<D> fillBounds() const = 0;
    virtual bool inside(const Vec<D>& x) const = 0;

    // The band `mode wallLayers` fills, `thickness` = wallLayers * dp thick.
    // Box and cylinder: outside the surface (they contain the fluid);
    // stl: inside the closed surface (the fluid is around the body).
    virtual Aabb<D> wallBounds(Real thickness) const = 0;
    virtual bool inWall(const Vec<D>& x, Real thickness) const = 0;

    // True when the wall layers line a body rather than a container: then the
    // whole inside is solid, and a wallLayers region also clears earlier
    // particles deeper inside than its layers (no liquid trapped in a body).
    virtual bool solidInterior() const { return false; }
};

// Run-time selection of shapes: a shape's own file registers a reader for 2D
// and 3D, (region dictionary, dp, wall mode, case folder) -> shape, that checks
// the region's keywords with regionKeysWith(its own) and reads them.
template <int D>
using ShapeSelection = RunTimeSelection<Shape<D>, const Dictionary&, Real, bool, const std::string&>;
extern template class RunTimeSelection<Shape<2>, const Dictionary&, Real, bool, const std::string&>;
extern template class RunTimeSelection<Shape<3>, const Dictionary&, Real, bool, const std::string&>;

// Every registered shape (each registers both dimensions).
std::vector<std::string> shapeNames();

// Keywords every region may hold besides its shape's own (see FillSpec.cpp).
const std::vector<std::string>& commonRegionKeys();
// commonRegionKeys() and a shape's own keywords: what its reader checks.
std::vector<std::string> regionKeysWith(const std::vector<std::string>& shapeKeys);

// Builds the region's shape from its dictionary (`shape` picks the type; the
// shape checks the region's keywords). `caseDir` resolves relative file names.
template <int D>
std::unique_ptr<Shape<D>> makeShape(const Dictionary& region, Real dp, bool wallMode, const std::string& caseDir);

}  // namespace sph
