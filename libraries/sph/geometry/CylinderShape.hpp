#pragma once
// A circle (2D) or a finite cylinder (3D) from the base-cap centre along
// `axis` for `length`. Wall layers lie outside the curved surface and, in 3D,
// beyond the caps that are not open.
#include "sph/geometry/Shape.hpp"

namespace sph {

template <int D>
class CylinderShape final : public Shape<D> {
public:
    // axis and length are ignored in 2D.
    CylinderShape(const Vec<D>& centre, const Vec<D>& axis, Real length, Real radius, bool openBase, bool openTop,
                  Real dp);

    Aabb<D> fillBounds() const override { return bounds(0, length_, radius_); }
    bool inside(const Vec<D>& x) const override { return within(x, 0, length_, radius_); }
    Aabb<D> wallBounds(Real t) const override;
    bool inWall(const Vec<D>& x, Real t) const override;

private:
    // Axial range [s0, s1) and radius R; the axial test is skipped in 2D.
    bool within(const Vec<D>& x, Real s0, Real s1, Real R) const;
    Aabb<D> bounds(Real s0, Real s1, Real R) const;

    Vec<D> c_, a_;
    Real length_, radius_;
    bool openBase_, openTop_;
    Real dp_, eps_;
};

template <int D>
std::unique_ptr<Shape<D>> readCylinderShape(const Dictionary& region, Real dp, bool wallMode);

}  // namespace sph
