#pragma once
// Wendland C2 kernel (Wendland 1995), support radius 2h, normalised in 2D and 3D.
#include "sph/core/Types.hpp"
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
    }
    Real h() const { return h_; }
    Real radius() const { return supportFactor * h_; }

    Real W(Real r) const {
        const Real q = r * invH_;
        if (q >= 2) return 0;
        const Real t = 1 - Real(0.5) * q;
        const Real t2 = t * t;
        return sigma_ * t2 * t2 * (2 * q + 1);
    }
    // (dW/dr)/r: dW/dq = -5 q sigma (1 - q/2)^3.
    Real F(Real r) const {
        const Real q = r * invH_;
        if (q >= 2) return 0;
        const Real t = 1 - Real(0.5) * q;
        return Real(-5) * sigma_ * t * t * t * invH_ * invH_;
    }

    // Same kernel for a pair smoothing length h (adaptive h, MODEL.md §9 target at low n).
    static Real W(Real r, Real h) { return WendlandC2(h).W(r); }
    static Real F(Real r, Real h) { return WendlandC2(h).F(r); }

private:
    Real h_, invH_, sigma_;
};

}  // namespace sph
