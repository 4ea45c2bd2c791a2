#pragma once
// A moving soil's pore water against walls (issue 14): a liquid particle
// closer than r0 = wallContact dp to a wall particle is pushed back as the
// soil is (SkeletonLoops.hpp, wallContact), with the liquid's own stiffness:
// a = (c0^2/(dp r0)) (r0 - r) x_ik/r.
// Why: the Adami walls extrapolate the liquid's pressure. Where a dilating
// soil puts its pore water in tension (-1.2 kPa under a paddle that lifts the
// bed), a wall particle takes that tension and the pair pulls the liquid
// towards it, the closer the harder: particles went through the floor of the
// paddle mixer with 1.5 cm clearance. A particle on a wall sits dp from the
// wall's first row, so the range (0.75 dp by default) is only reached by one
// already on its way in; a fixed skeleton does not use it (its checks keep
// their numbers).
#include "sph/neighbours/CrossList.hpp"
#include "sph/particles/ParticleSet.hpp"

#include <cmath>
#include <vector>

namespace sph::soil {

struct PoreWaterContact {
    Real range = 0, stiffness = 0;  // r0 [m] and c0^2/(dp r0) [1/s^2]; range 0: off
    bool on() const { return range > 0; }
    template <int D>
    Vec<D> push(const Vec<D>& xik, Real r2) const {
        if (!(r2 < range * range) || r2 <= 0) return Vec<D>::Zero();
        const Real r = std::sqrt(r2);
        return (stiffness * (range - r) / r) * xik;
    }
};

// Adds the contact to each liquid particle's acceleration.
template <int D>
void addPoreWaterContact(ParticleSet<D>& L, const ParticleSet<D>& W, const CrossList<D>& liqWall, const PoreWaterContact& c) {
    if (!c.on()) return;
    const long N = static_cast<long>(L.size());
#pragma omp parallel for schedule(static)
    for (long i = 0; i < N; ++i) {
        Vec<D> a = Vec<D>::Zero();
        liqWall.forEach(std::size_t(i), L.x, W.x, [&](std::uint32_t, const Vec<D>& xik, Real r2) { a += c.push<D>(xik, r2); });
        L.a[i] += a;
    }
}

// Its reaction on each wall particle, for the walls' loads (serial; run only when sampled).
template <int D>
void addPoreWaterContactLoads(const ParticleSet<D>& L, const ParticleSet<D>& W, const CrossList<D>& liqWall, const PoreWaterContact& c,
                              std::vector<Vec<D>>& f) {
    if (!c.on()) return;
    for (std::size_t i = 0; i < L.size(); ++i)
        liqWall.forEach(i, L.x, W.x, [&](std::uint32_t k, const Vec<D>& xik, Real r2) { f[k] -= L.m[i] * c.push<D>(xik, r2); });
}

}  // namespace sph::soil
