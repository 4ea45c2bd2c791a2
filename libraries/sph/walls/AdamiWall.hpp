#pragma once
// Generalised wall boundary of Adami, Hu & Adams (2012), MODEL.md §8: wall
// particles take the pressure extrapolated from the liquid plus the hydrostatic
// part (g - a_w).sum rho_f r_wf W, which gives the correct pressure at the wall
// (check C1), and a mirrored velocity 2 v_w - <v_f> for no-slip viscosity.
#include "sph/core/ThreadShares.hpp"
#include "sph/liquid/EquationOfState.hpp"
#include "sph/neighbours/CrossList.hpp"
#include "sph/particles/ParticleSet.hpp"

namespace sph {

template <int D, class K>
void adamiWallState(ParticleSet<D>& wall, const ParticleSet<D>& liq, const CrossList<D>& wallLiquid,
                    const K& kernel, const EquationOfState& eos, const Vec<D>& g) {
    forThreadShares(static_cast<long>(wall.size()), [&](long b, long e) {
        for (long w = b; w < e; ++w) {
            Real sumW = 0, sumP = 0;
            Vec<D> sumRhoR = Vec<D>::Zero(), sumV = Vec<D>::Zero();
            // Listed liquid may lie just beyond the support (a Verlet skin): W is zero there.
            wallLiquid.forEach(w, wall.x, liq.x, [&](std::uint32_t f, const Vec<D>& xwf, Real r2) {
                const Real W = kernel.W(std::sqrt(r2));
                sumW += W;
                sumP += liq.p[f] * W;
                sumRhoR += (liq.rho[f] * W) * xwf;
                sumV += W * liq.v[f];
            });
            if (sumW > 0) {
                // a_w is the wall's own acceleration (zero for a fixed wall).
                wall.p[w] = (sumP + (g - wall.a[w]).dot(sumRhoR)) / sumW;
                wall.vb[w] = 2 * wall.v[w] - sumV / sumW;
            } else {
                wall.p[w] = 0;  // rho0
                wall.vb[w] = wall.v[w];
            }
        }
        eos.densities(wall.p.data() + b, nullptr, wall.rho.data() + b, std::size_t(e - b));
    });
}

}  // namespace sph
