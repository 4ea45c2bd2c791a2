#pragma once
// An axis-aligned box [min, max). Its wall layers fill the box grown by the
// layer thickness, corners and edges included so the kernel support is
// covered, minus the box, minus the slabs beyond open faces.
#include "sph/geometry/Shape.hpp"

#include <array>

namespace sph {

template <int D>
class BoxShape final : public Shape<D> {
public:
    BoxShape(const Vec<D>& lo, const Vec<D>& hi, std::array<bool, D> openLo, std::array<bool, D> openHi, Real dp);

    Aabb<D> fillBounds() const override { return {lo_, hi_}; }
    bool inside(const Vec<D>& x) const override { return within(x, lo_, hi_); }
    Aabb<D> wallBounds(Real thickness) const override;
    bool inWall(const Vec<D>& x, Real thickness) const override;

private:
    bool within(const Vec<D>& x, const Vec<D>& lo, const Vec<D>& hi) const;

    Vec<D> lo_, hi_;
    std::array<bool, D> openLo_, openHi_;
    Real eps_;
};

template <int D>
std::unique_ptr<Shape<D>> readBoxShape(const Dictionary& region, Real dp, bool wallMode);

}  // namespace sph
