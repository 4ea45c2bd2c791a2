#pragma once
// Liquid momentum equation, MODEL.md §3: symmetric pressure gradient,
// Morris et al. (1997) laminar viscosity, optional Monaghan artificial
// viscosity, and gravity. Walls enter with their Adami pressure and ghost velocity.
#include "sph/neighbours/CellList.hpp"
#include "sph/neighbours/NeighbourList.hpp"
#include "sph/particles/ParticleSet.hpp"
#include "sph/solver/Schemes.hpp"

namespace sph {

template <int D>
struct MomentumParams {
    Real mu = 1e-3;
    Real alpha = 0;     // artificial viscosity
    Real c0 = 0;
    Real h = 0;
    Vec<D> g = Vec<D>::Zero();
};

template <int D, class K, Viscosity Visc>
void liquidAcceleration(ParticleSet<D>& liq, const NeighbourList<D>& liqPairs, const ParticleSet<D>& wall,
                        const std::vector<Real>& wallVolume, const CellList<D>& wallCells, const K& kernel,
                        const MomentumParams<D>& prm) {
    constexpr bool laminar = Visc != Viscosity::artificial;
    constexpr bool artificial = Visc != Viscosity::laminar;
    const Real R = kernel.radius();
    const Real eta2 = Real(0.01) * prm.h * prm.h;
    const Real twoMu = 2 * prm.mu;
    const Real ah = prm.alpha * prm.h * prm.c0;
    const long N = static_cast<long>(liq.size());

#pragma omp parallel for schedule(static)
    for (long i = 0; i < N; ++i) {
        const Vec<D> xi = liq.x[i], vi = liq.v[i];
        const Real rhoi = liq.rho[i];
        const Real pi = liq.p[i] / (rhoi * rhoi);
        Vec<D> acc = prm.g;
        auto pair = [&](Real mj, Real pj, Real rhoj, const Vec<D>& vj, const Vec<D>& xij, Real r2) {
            const Real F = kernel.F(std::sqrt(r2));
            // Momentum-conserving form: -m_j (p_i/rho_i^2 + p_j/rho_j^2) grad W.
            const Real s = -mj * (pi + pj / (rhoj * rhoj));
            const Vec<D> vij = vi - vj;
            acc += (s * F) * xij;
            if constexpr (laminar) acc += (mj * twoMu / (rhoi * rhoj) * r2 * F / (r2 + eta2)) * vij;
            if constexpr (artificial) {
                const Real vx = vij.dot(xij);
                if (vx < 0) {
                    const Real muij = vx / (r2 + eta2);
                    // Pi_ij = -alpha c0 h mu_ij / rho_bar.
                    acc += (mj * ah * muij / (Real(0.5) * (rhoi + rhoj)) * F) * xij;
                }
            }
        };
        liqPairs.forEach(i, liq.x, [&](std::uint32_t j, const Vec<D>& xij, Real r2) {
            pair(liq.m[j], liq.p[j], liq.rho[j], liq.v[j], xij, r2);
        });
        wallCells.forNeighbours(xi, wall.x, R, [&](std::uint32_t j, const Vec<D>& xij, Real r2) {
            // A wall particle's fixed volume carries its extrapolated density
            // (m = rho_w V_w); a fixed mass would leave a volume gap at the wall
            // and a spurious force of order p/rho per unit length.
            pair(wall.rho[j] * wallVolume[j], wall.p[j], wall.rho[j], wall.vb[j], xij, r2);
        });
        liq.a[i] = acc;
    }
}

}  // namespace sph
