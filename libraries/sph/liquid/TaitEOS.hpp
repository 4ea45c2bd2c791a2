#pragma once
// Tait equation of state, MODEL.md §3: p = B[(rho/rho0)^gamma - 1], B = rho0 c0^2/gamma.
#include "sph/core/Types.hpp"
#include <cmath>

namespace sph {

struct TaitEOS {
    Real rho0 = 1000;
    Real c0 = 10;
    Real gamma = 7;
    Real B = 1000 * 100 / 7.0;

    Real pressure(Real rho) const {
        const Real r = rho / rho0;
        if (gamma == 7) { const Real r2 = r * r, r4 = r2 * r2; return B * (r4 * r2 * r - 1); }
        return B * (std::pow(r, gamma) - 1);
    }
    Real density(Real p) const {
        const Real s = p / B + 1;
        return rho0 * std::pow(s > Real(1e-6) ? s : Real(1e-6), 1 / gamma);
    }
};

}  // namespace sph
