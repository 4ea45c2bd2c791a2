#pragma once
// Liquid momentum equation, MODEL.md §3: symmetric pressure gradient,
// Morris et al. (1997) laminar viscosity, optional Monaghan artificial
// viscosity, and gravity. Walls enter with their Adami pressure and ghost velocity.
#include "sph/neighbours/CrossList.hpp"
#include "sph/liquid/PairFactors.hpp"
#include "sph/neighbours/VerletList.hpp"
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
void liquidAcceleration(ParticleSet<D>& liq, const VerletList<D>& liqPairs, const ParticleSet<D>& wall,
                        const std::vector<Real>& wallVolume, const CrossList<D>& liquidWall, const K& kernel,
                        const MomentumParams<D>& prm, PairFactors& f) {
    constexpr bool laminar = Visc != Viscosity::artificial;
    constexpr bool artificial = Visc != Viscosity::laminar;
    const Real eta2 = Real(0.01) * prm.h * prm.h;
    const Real twoMu = 2 * prm.mu;
    const Real ah = prm.alpha * prm.h * prm.c0;
    const long N = static_cast<long>(liq.size());
    f.fill(liq, true);
    const std::vector<Real>&V = f.volume, &P = f.pOverRho2;

#pragma omp parallel for schedule(static)
    for (long i = 0; i < N; ++i) {
        const Vec<D> vi = liq.v[i];
        const Real rhoi = liq.rho[i];
        const Real pi = P[i];
        const Real viscI = twoMu / rhoi;
        Vec<D> acc = prm.g;
        // Vj = mj/rhoj and Pj = pj/rhoj^2, precomputed per particle.
        auto pair = [&](Real mj, Real Pj, Real Vj, Real rhoj, const Vec<D>& vj, const Vec<D>& xij, Real r2) {
            const Real F = kernel.F(std::sqrt(r2));
            // Momentum-conserving form: -m_j (p_i/rho_i^2 + p_j/rho_j^2) grad W.
            const Real s = -mj * (pi + Pj);
            const Vec<D> vij = vi - vj;
            acc += (s * F) * xij;
            if constexpr (laminar) acc += (viscI * Vj * r2 * F / (r2 + eta2)) * vij;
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
            pair(liq.m[j], P[j], V[j], liq.rho[j], liq.v[j], xij, r2);
        });
        liquidWall.forEach(i, liq.x, wall.x, [&](std::uint32_t j, const Vec<D>& xij, Real r2) {
            // A wall particle's fixed volume carries its extrapolated density
            // (m = rho_w V_w); a fixed mass would leave a volume gap at the wall
            // and a spurious force of order p/rho per unit length.
            const Real rhoj = wall.rho[j];
            pair(rhoj * wallVolume[j], wall.p[j] / (rhoj * rhoj), wallVolume[j], rhoj, wall.vb[j], xij, r2);
        });
        liq.a[i] = acc;
    }
}

}  // namespace sph
