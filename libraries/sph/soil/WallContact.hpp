#pragma once
// The wall contact of a moving soil and of its pore water (mobileSoil
// wallContact): a particle closer than r0 to a wall particle is pushed back
// by (c^2/(dp r0)) (r0 - r) x_ik/r, an acceleration. With the phase's own wave
// speed c, an overlap delta pushes like the oedometric stress E_oed delta/r0
// on a particle of size dp (the soil's P-wave; the liquid's c0).
#include "sph/core/Types.hpp"

#include <cmath>

namespace sph::soil {

struct WallContact {
    Real range = 0, stiffness = 0;  // r0 [m] and c^2/(dp r0) [1/s^2]; range 0: off
    static WallContact of(Real range, Real c, Real dp) { return {range, range > 0 ? c * c / (dp * range) : 0}; }
    bool on() const { return range > 0; }
    // The push on a particle at x_ik from wall particle k (zero beyond the range).
    template <int D>
    Vec<D> push(const Vec<D>& xik, Real r2) const {
        if (!(r2 < range * range) || r2 <= 0) return Vec<D>::Zero();
        const Real r = std::sqrt(r2);
        return (stiffness * (range - r) / r) * xik;
    }
};

}  // namespace sph::soil
