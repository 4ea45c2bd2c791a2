#pragma once
// A rigid motion at one instant: x = R x_ref + s maps a wall body's reference
// positions (its positions at t = 0) to the current ones, and the velocity and
// acceleration fields are those of a rigid body,
//   v(x) = v0 + omega x x,   a(x) = a0 + alpha x x + omega x (omega x x),
// with v0, a0 those of the point currently at the coordinate origin. In 2D
// omega and alpha are along z. Motions compose (outer after inner) exactly.
#include "sph/core/Types.hpp"

#include <Eigen/Geometry>

namespace sph {

using Vec3 = Eigen::Matrix<Real, 3, 1>;

template <int D>
Vec<D> crossWith(const Vec3& w, const Vec<D>& r) {
    if constexpr (D == 2) return Vec<D>(-w.z() * r.y(), w.z() * r.x());
    else return w.cross(r);
}

template <int D>
struct RigidMotion {
    using Mat = Eigen::Matrix<Real, D, D>;
    Mat R = Mat::Identity();
    Vec<D> s = Vec<D>::Zero();
    Vec3 omega = Vec3::Zero(), alpha = Vec3::Zero();
    Vec<D> v0 = Vec<D>::Zero(), a0 = Vec<D>::Zero();
    Vec<D> pivot = Vec<D>::Zero();  // the body's reference point now (torques are taken about it)

    Vec<D> position(const Vec<D>& xRef) const { return R * xRef + s; }
    Vec<D> reference(const Vec<D>& x) const { return R.transpose() * (x - s); }
    Vec<D> velocity(const Vec<D>& x) const { return v0 + crossWith<D>(omega, x); }
    Vec<D> acceleration(const Vec<D>& x) const {
        return a0 + crossWith<D>(alpha, x) + crossWith<D>(omega, crossWith<D>(omega, x));
    }

    // A rotation by angle theta (axis: z in 2D) about centre c, at rate w and w'.
    static RigidMotion rotation(const Vec<D>& c, const Vec3& axis, Real theta, Real w, Real wDot) {
        RigidMotion m;
        if constexpr (D == 2) {
            const Real ct = std::cos(theta), st = std::sin(theta);
            m.R << ct, -st, st, ct;
        } else {
            m.R = Eigen::AngleAxis<Real>(theta, axis).toRotationMatrix();
        }
        m.s = c - m.R * c;
        m.omega = w * axis;
        m.alpha = wDot * axis;
        m.v0 = crossWith<D>(m.omega, Vec<D>(-c));
        m.a0 = crossWith<D>(m.alpha, Vec<D>(-c)) + crossWith<D>(m.omega, crossWith<D>(m.omega, Vec<D>(-c)));
        m.pivot = c;
        return m;
    }
    static RigidMotion translation(const Vec<D>& d, const Vec<D>& u, const Vec<D>& uDot) {
        RigidMotion m;
        m.s = d;
        m.v0 = u;
        m.a0 = uDot;
        m.pivot = d;
        return m;
    }

    // `outer` applied after `inner`: x = Ro (Ri x_ref + si) + so.
    static RigidMotion compose(const RigidMotion& outer, const RigidMotion& inner) {
        RigidMotion m;
        m.R = outer.R * inner.R;
        m.s = outer.R * inner.s + outer.s;
        const Vec3 wi = rotate3(outer.R, inner.omega), ai = rotate3(outer.R, inner.alpha);
        m.omega = outer.omega + wi;
        m.alpha = outer.alpha + ai + outer.omega.cross(wi);
        // The material point now at the origin: its inner-frame position, velocity and acceleration.
        const Vec<D> xi = outer.reference(Vec<D>::Zero());
        const Vec<D> vi = outer.R * inner.velocity(xi), aiP = outer.R * inner.acceleration(xi);
        m.v0 = vi + outer.velocity(Vec<D>::Zero());
        m.a0 = aiP + 2 * crossWith<D>(outer.omega, vi) + outer.acceleration(Vec<D>::Zero());
        m.pivot = outer.position(inner.pivot);
        return m;
    }

private:
    static Vec3 rotate3(const Mat& R, const Vec3& w) {
        if constexpr (D == 2) return w;  // rotations in the plane leave z alone
        else return R * w;
    }
};

}  // namespace sph
