#pragma once
// A closed triangulated surface read from STL (3D only). Inside/outside and
// depth come from VTK's signed distance, which needs outward-facing triangles
// (the STL convention). Wall layers lie inside the surface, within the layer
// thickness of it: the fluid flows around such a body.
#include "sph/geometry/Shape.hpp"

#include <memory>

namespace sph {

class StlShape final : public Shape<3> {
public:
    StlShape(const std::string& path, Real dp);  // throws std::runtime_error on unreadable/empty files
    ~StlShape() override;

    Aabb<3> fillBounds() const override { return box_; }
    bool inside(const Vec<3>& x) const override;
    Aabb<3> wallBounds(Real) const override { return box_; }
    bool inWall(const Vec<3>& x, Real t) const override;
    bool solidInterior() const override { return true; }

    // Negative inside.
    Real signedDistance(const Vec<3>& x) const;
    std::size_t triangles() const { return triangles_; }

private:
    struct Impl;  // keeps VTK out of this header
    std::unique_ptr<Impl> impl_;
    Aabb<3> box_;
    std::size_t triangles_ = 0;
    Real eps_;
};

// 2D cases get an error: a surface mesh has no 2D cut here.
template <int D>
std::unique_ptr<Shape<D>> readStlShape(const Dictionary& region, Real dp, const std::string& caseDir);

}  // namespace sph
