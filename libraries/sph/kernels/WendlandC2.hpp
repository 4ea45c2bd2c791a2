#pragma once
// Wendland C2 kernel (Wendland 1995), support radius 2h, normalised in 2D and 3D.
#include "sph/core/Types.hpp"
#include <algorithm>
#include <cmath>

namespace sph {

template <int D>
class WendlandC2 {
public:
    static constexpr const char* typeName = "WendlandC2";
    static constexpr Real supportFactor = 2;

    explicit WendlandC2(Real h) : h_(h), invH_(1 / h) {
        const Real pi = Real(M_PI);
        sigma_ = (D == 2) ? Real(7) / (4 * pi * h * h) : Real(21) / (16 * pi * h * h * h);
        fScale_ = Real(-5) * sigma_ * invH_ * invH_;
        halfInvH_ = Real(0.5) * invH_;
        twoSigmaInvH_ = 2 * sigma_ * invH_;
    }
    Real h() const { return h_; }
    Real radius() const { return supportFactor * h_; }

    Real W(Real r) const {
        // Branch-free (zero beyond 2h): Verlet lists carry pairs just outside the
        // support, and a data-dependent branch there costs more than the arithmetic.
        // (1 - q/2)^4 and sigma (2q + 1) in parallel chains, then one product.
        const Real t = std::max(1 - halfInvH_ * r, Real(0));
        const Real t2 = t * t;
        return (t2 * t2) * (twoSigmaInvH_ * r + sigma_);
    }
    // (dW/dr)/r: dW/dq = -5 q sigma (1 - q/2)^3.
    Real F(Real r) const {
        // One constant: a short chain of dependent multiplies per pair.
        const Real t = std::max(1 - halfInvH_ * r, Real(0));
        return (fScale_ * t) * (t * t);
    }

    // Same kernel for a pair smoothing length h (adaptive h, MODEL.md §9 target at low n).
    static Real W(Real r, Real h) { return WendlandC2(h).W(r); }
    static Real F(Real r, Real h) { return WendlandC2(h).F(r); }

private:
    Real h_, invH_, sigma_, fScale_, halfInvH_, twoSigmaInvH_;
};

}  // namespace sph
