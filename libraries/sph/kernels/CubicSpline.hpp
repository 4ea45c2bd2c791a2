#pragma once
// Monaghan's M4 cubic spline, support radius 2h, normalised in 2D and 3D.
#include "sph/core/Types.hpp"
#include <algorithm>
#include <cmath>

namespace sph {

template <int D>
class CubicSpline {
public:
    static constexpr const char* typeName = "cubicSpline";
    static constexpr Real supportFactor = 2;

    explicit CubicSpline(Real h) : h_(h), invH_(1 / h) {
        const Real pi = Real(M_PI);
        sigma_ = (D == 2) ? Real(10) / (7 * pi * h * h) : Real(1) / (pi * h * h * h);
    }
    Real h() const { return h_; }
    Real radius() const { return supportFactor * h_; }

    Real W(Real r) const {
        const Real q = r * invH_;
        if (q < 1) return sigma_ * (1 - Real(1.5) * q * q + Real(0.75) * q * q * q);
        const Real t = std::max(2 - q, Real(0));  // zero beyond 2h without a second branch
        return sigma_ * Real(0.25) * t * t * t;
    }
    // (dW/dr)/r, so that grad_i W_ij = x_ij * F(r); finite as r -> 0.
    Real F(Real r) const {
        const Real q = r * invH_;
        const Real s = sigma_ * invH_ * invH_;
        if (q < 1) return s * (Real(-3) + Real(2.25) * q);
        const Real t = std::max(2 - q, Real(0));
        return -s * Real(0.75) * t * t / q;
    }

    // Same kernel for a pair smoothing length h (adaptive h, MODEL.md §9 target at low n).
    static Real W(Real r, Real h) { return CubicSpline(h).W(r); }
    static Real F(Real r, Real h) { return CubicSpline(h).F(r); }

private:
    Real h_, invH_, sigma_;
};

}  // namespace sph
