#pragma once
// Generalised wall boundary of Adami, Hu & Adams (2012), MODEL.md §8: wall
// particles take the pressure extrapolated from the liquid plus the hydrostatic
// part (g - a_w).sum rho_f r_wf W, which gives the correct pressure at the wall
// (check C1), and a mirrored velocity 2 v_w - <v_f> for no-slip viscosity.
#include "sph/liquid/TaitEOS.hpp"
#include "sph/neighbours/NeighbourList.hpp"
#include "sph/particles/ParticleSet.hpp"

namespace sph {

template <int D, class K>
void adamiWallState(ParticleSet<D>& wall, const ParticleSet<D>& liq, const NeighbourList<D>& nearLiquid,
                    const std::vector<std::uint32_t>& nearWalls, const std::vector<Vec<D>>& nearWallX, const K& kernel, const TaitEOS& eos, const Vec<D>& g) {
    // Walls with no liquid in reach take the rest state; nearLiquid row k lists
    // the liquid near wall nearWalls[k], at nearWallX[k] (possibly just beyond
    // the support: W = 0 there).
    const long N = static_cast<long>(wall.size());
#pragma omp parallel for schedule(static)
    for (long w = 0; w < N; ++w) {
        wall.p[w] = 0;
        wall.rho[w] = eos.rho0;
        wall.vb[w] = wall.v[w];
    }
    const long M = static_cast<long>(nearWalls.size());
#pragma omp parallel for schedule(static)
    for (long k = 0; k < M; ++k) {
        const std::uint32_t w = nearWalls[k];
        Real sumW = 0, sumP = 0;
        Vec<D> sumRhoR = Vec<D>::Zero(), sumV = Vec<D>::Zero();
        nearLiquid.forEach(std::size_t(k), nearWallX, liq.x, [&](std::uint32_t f, const Vec<D>& xwf, Real r2) {
            const Real W = kernel.W(std::sqrt(r2));
            sumW += W;
            sumP += liq.p[f] * W;
            sumRhoR += (liq.rho[f] * W) * xwf;
            sumV += W * liq.v[f];
        });
        if (sumW > 0) {
            // Wall acceleration is a_w (zero for fixed walls; kept for moving blades later).
            wall.p[w] = (sumP + (g - wall.a[w]).dot(sumRhoR)) / sumW;
            wall.rho[w] = eos.density(wall.p[w]);
            wall.vb[w] = 2 * wall.v[w] - sumV / sumW;
        }
    }
}

}  // namespace sph
