#pragma once
// Liquid density, MODEL.md §2: continuity equation with optional delta-SPH
// diffusion, or summation density. One gather loop per particle (deterministic
// with any thread count, so a restart reproduces an uninterrupted run).
#include "sph/neighbours/CrossList.hpp"
#include "sph/liquid/PairFactors.hpp"
#include "sph/neighbours/VerletList.hpp"
#include "sph/particles/ParticleSet.hpp"
#include "sph/solver/Schemes.hpp"

namespace sph {

template <int D>
struct DensityParams {
    Real delta = 0.1;   // delta-SPH coefficient
    Real h = 0;
    Real c0 = 0;
    Real rho0 = 0;
    Vec<D> g = Vec<D>::Zero();
};

// drho_i/dt = rho_i sum_j V_j (v_i - v_j).grad W_ij + delta h c0 sum_j psi_ij.grad W_ij V_j.
// Molteni & Colagrossi (2009): psi_ij = 2(rho_j - rho_i) x_ji/r^2.
// Fourtakas et al. (2019): the hydrostatic part rho0 g.x_ji/c0^2 is removed from
// rho_j - rho_i, so a still tank is not diffused (check C1).
template <int D, class K, DensityDiffusion Diff>
void continuityRate(ParticleSet<D>& liq, const VerletList<D>& liqPairs, const ParticleSet<D>& wall,
                    const std::vector<Real>& wallVolume, const CrossList<D>& liquidWall, const K& kernel,
                    const DensityParams<D>& prm, PairFactors& f) {
    f.fill(liq, false);
    const std::vector<Real>& V = f.volume;
    const Real diffCoef = prm.delta * prm.h * prm.c0;
    const Real hydro = prm.rho0 / (prm.c0 * prm.c0);
    const long N = static_cast<long>(liq.rows());  // a parallel run's ghosts are neighbours only
#pragma omp parallel for schedule(static)
    for (long i = 0; i < N; ++i) {
        const Vec<D> vi = liq.v[i];
        const Real rhoi = liq.rho[i];
        Real div = 0, diff = 0;
        liqPairs.forEach(i, liq.x, [&](std::uint32_t j, const Vec<D>& xij, Real r2) {
            const Real F = kernel.F(std::sqrt(r2));
            const Real Vj = V[j];
            div += Vj * (vi - liq.v[j]).dot(xij) * F;
            if constexpr (Diff != DensityDiffusion::none) {
                Real drho = liq.rho[j] - rhoi;
                if constexpr (Diff == DensityDiffusion::Fourtakas) drho += hydro * prm.g.dot(xij);
                // psi.gradW / r^2 with x_ji.x_ij F = -r^2 F.
                diff -= 2 * drho * Vj * F;
            }
        });
        liquidWall.forEach(i, liq.x, wall.x, [&](std::uint32_t j, const Vec<D>& xij, Real r2) {
            const Real F = kernel.F(std::sqrt(r2));
            div += wallVolume[j] * (vi - wall.v[j]).dot(xij) * F;
        });
        liq.drho[i] = rhoi * div + diffCoef * diff;
    }
}

// rho_i = sum_j m_j W_ij over liquid and wall particles (Adami et al. 2012);
// a wall particle counts as liquid at rest density in its volume.
template <int D, class K>
void summationDensity(ParticleSet<D>& liq, const VerletList<D>& liqPairs, const ParticleSet<D>& wall,
                      const CrossList<D>& liquidWall, const K& kernel) {
    const long N = static_cast<long>(liq.rows());  // a parallel run's ghosts are neighbours only
#pragma omp parallel for schedule(static)
    for (long i = 0; i < N; ++i) {
        Real rho = liq.m[i] * kernel.W(0);
        liqPairs.forEach(i, liq.x, [&](std::uint32_t j, const Vec<D>&, Real r2) {
            rho += liq.m[j] * kernel.W(std::sqrt(r2));
        });
        liquidWall.forEach(i, liq.x, wall.x, [&](std::uint32_t j, const Vec<D>&, Real r2) {
            rho += wall.m[j] * kernel.W(std::sqrt(r2));
        });
        liq.rho[i] = rho;
    }
}

}  // namespace sph
