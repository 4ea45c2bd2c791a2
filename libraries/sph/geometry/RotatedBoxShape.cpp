// rotatedBox: a box of edge lengths `size` centred on `centre`, turned by
// `angle` degrees (about z in 2D; about `axis` in 3D) - a mixer's paddle or
// blade at any angle, filled solid (mode fill) or lined (mode wallLayers: the
// band outside its faces, as a box's). Points are tested in the box's own frame.
#include "sph/geometry/Shape.hpp"
#include "sph/geometry/ShapeInput.hpp"

#include "sph/dictionary/Dictionary.hpp"

#include <Eigen/Geometry>

#include <cmath>

namespace sph {

namespace {

template <int D>
class RotatedBoxShape final : public Shape<D> {
public:
    using Mat = Eigen::Matrix<Real, D, D>;
    RotatedBoxShape(const Vec<D>& centre, const Vec<D>& size, const Mat& R, Real dp)
        : c_(centre), half_(size / 2), R_(R), eps_(latticeTolerance(dp)) {}

    Aabb<D> fillBounds() const override { return bounds(0); }
    bool inside(const Vec<D>& x) const override { return within(x, 0); }
    Aabb<D> wallBounds(Real t) const override { return bounds(t); }
    bool inWall(const Vec<D>& x, Real t) const override { return within(x, t) && !inside(x); }

private:
    // Half-open in the box's frame, [-half, half), as the axis-aligned box.
    bool within(const Vec<D>& x, Real grow) const {
        const Vec<D> r = R_.transpose() * (x - c_);
        for (int d = 0; d < D; ++d)
            if (r[d] < -half_[d] - grow - eps_ || r[d] >= half_[d] + grow - eps_) return false;
        return true;
    }
    Aabb<D> bounds(Real grow) const {
        // |R| (half + grow): the extent of the turned box along each axis, plus a dp of slack.
        const Vec<D> ext = R_.cwiseAbs() * (half_ + Vec<D>::Constant(grow));
        return {c_ - ext - Vec<D>::Constant(eps_), c_ + ext + Vec<D>::Constant(eps_)};
    }

    Vec<D> c_, half_;
    Mat R_;
    Real eps_;
};

template <int D>
std::unique_ptr<Shape<D>> rotatedBoxReader(const Dictionary& r, Real dp, bool, const std::string&) {
    r.checkKeys(regionKeysWith({"centre", "size", "angle", "axis"}));
    const Vec<D> c = readVector<D>(r, "centre"), size = readVector<D>(r, "size");
    for (int d = 0; d < D; ++d)
        if (!(size[d] > 0)) r.fail("size", "every edge length must be positive");
    const Real angle = r.getInRange("angle", -360, 360) * M_PI / 180;
    Eigen::Matrix<Real, D, D> R;
    if constexpr (D == 2) {
        if (r.found("axis")) r.fail("axis", "a 2D box turns about z: leave 'axis' out");
        R << std::cos(angle), -std::sin(angle), std::sin(angle), std::cos(angle);
    } else {
        const Vec<3> a = readVector<3>(r, "axis");
        if (!(a.norm() > 0)) r.fail("axis", "must be a non-zero vector");
        R = Eigen::AngleAxis<Real>(angle, a.normalized()).toRotationMatrix();
    }
    return std::make_unique<RotatedBoxShape<D>>(c, size, R, dp);
}

const bool registered = ShapeSelection<2>::add("rotatedBox", rotatedBoxReader<2>) &&
                        ShapeSelection<3>::add("rotatedBox", rotatedBoxReader<3>);

}  // namespace

}  // namespace sph
