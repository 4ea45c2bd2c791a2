#include "sph/geometry/CylinderShape.hpp"

#include "sph/geometry/ShapeInput.hpp"

#include <algorithm>
#include <cmath>

namespace sph {

template <int D>
CylinderShape<D>::CylinderShape(const Vec<D>& centre, const Vec<D>& axis, Real length, Real radius, bool openBase,
                                bool openTop, Real dp)
    : c_(centre), a_(axis.normalized()), length_(length), radius_(radius), openBase_(openBase), openTop_(openTop),
      dp_(dp), eps_(latticeTolerance(dp)) {}

template <int D>
bool CylinderShape<D>::within(const Vec<D>& x, Real s0, Real s1, Real R) const {
    const Vec<D> r = x - c_;
    if constexpr (D == 2) {
        return r.norm() < R - eps_;
    } else {
        const Real s = r.dot(a_);
        return s >= s0 - eps_ && s < s1 - eps_ && (r - s * a_).norm() < R - eps_;
    }
}

template <int D>
Aabb<D> CylinderShape<D>::bounds(Real s0, Real s1, Real R) const {
    // One dp of slack: the box only limits the scan, the predicate decides.
    Aabb<D> b;
    if constexpr (D == 2) {
        b.lo = c_.array() - (R + dp_);
        b.hi = c_.array() + (R + dp_);
    } else {
        const Vec<D> p0 = c_ + s0 * a_, p1 = c_ + s1 * a_;
        for (int d = 0; d < D; ++d) {
            const Real ext = R * std::sqrt(std::max(Real(0), 1 - a_[d] * a_[d])) + dp_;
            b.lo[d] = std::min(p0[d], p1[d]) - ext;
            b.hi[d] = std::max(p0[d], p1[d]) + ext;
        }
    }
    return b;
}

template <int D>
Aabb<D> CylinderShape<D>::wallBounds(Real t) const {
    return bounds(openBase_ ? 0 : -t, length_ + (openTop_ ? 0 : t), radius_ + t);
}

template <int D>
bool CylinderShape<D>::inWall(const Vec<D>& x, Real t) const {
    return within(x, openBase_ ? 0 : -t, length_ + (openTop_ ? 0 : t), radius_ + t) && !inside(x);
}

template <int D>
std::unique_ptr<Shape<D>> readCylinderShape(const Dictionary& r, Real dp, bool wallMode) {
    const Vec<D> c = readVector<D>(r, "centre");
    const Real radius = r.getPositive("radius");
    Vec<D> axis = Vec<D>::Zero();
    Real length = 0;
    bool openBase = false, openTop = false;
    if constexpr (D == 3) {
        axis = readVector<D>(r, "axis");
        if (!(axis.norm() > 0)) r.fail("axis", "must be a non-zero direction");
        length = r.getPositive("length");
        const auto open = readOpenFaces(r, {"base", "top"}, wallMode);
        openBase = contains(open, "base");
        openTop = contains(open, "top");
    }
    return std::make_unique<CylinderShape<D>>(c, axis, length, radius, openBase, openTop, dp);
}

template class CylinderShape<2>;
template class CylinderShape<3>;
template std::unique_ptr<Shape<2>> readCylinderShape<2>(const Dictionary&, Real, bool);
template std::unique_ptr<Shape<3>> readCylinderShape<3>(const Dictionary&, Real, bool);

namespace {
template <int D>
std::unique_ptr<Shape<D>> cylinderReader(const Dictionary& r, Real dp, bool wallMode, const std::string&) {
    r.checkKeys(D == 3 ? regionKeysWith({"centre", "radius", "axis", "length", "open"}) : regionKeysWith({"centre", "radius"}));
    return readCylinderShape<D>(r, dp, wallMode);
}
const bool registered = ShapeSelection<2>::add("cylinder", cylinderReader<2>) && ShapeSelection<3>::add("cylinder", cylinderReader<3>);
}  // namespace

}  // namespace sph
