#pragma once
// The liquid's pressure in a soil: the EOS, and in partly saturated soil the
// water content's density, the EOS floor and the suction (docs/theory.md,
// "EOS pressure and suction"). One call per step, after the densities.
#include "sph/core/ThreadShares.hpp"
#include "sph/liquid/EquationOfState.hpp"
#include "sph/particles/ParticleSet.hpp"
#include "sph/soil/SoilLoops.hpp"

#include <algorithm>
#include <vector>

namespace sph::soil {

// Porosity below which a liquid particle is in the soil (above: free liquid).
constexpr Real soilPorosityLimit = 0.95;

// Whether liquid particle i's pores are only partly filled (theta < thetaS
// in the soil): its water carries no EOS pressure, only the suction.
template <int D>
bool partlyFilled(const LiquidWork<D>& w, std::size_t i, Real thetaS) {
    return w.porosity[i] < soilPorosityLimit && w.theta[i] < thetaS;
}

// Saturated (no retention law): p = EOS(rho/nEff).
template <int D>
void saturatedPressures(ParticleSet<D>& L, const LiquidWork<D>& w, const EquationOfState& eos) {
    forThreadShares(static_cast<long>(L.size()), [&](long b, long e) {
        eos.pressures(L.rho.data() + b, w.nEff.data() + b, L.p.data() + b, std::size_t(e - b));
    });
}

// Partly saturated soil:
// - in the soil the EOS reads the intrinsic density from the water content,
//   rho0 theta/nEff: the continuity density, with its diffusion, does not
//   follow liquid spreading slowly into dry pores (theta 0.33 behind a front
//   at n = 0.485 when it was used);
// - where the pores are partly empty (partlyFilled): the water there carries
//   no EOS tension (no clumping at a front), only the suction;
// - the liquid's pressure is then p_EOS - S.
// - summation (liquidDensity summation, saturated seepage): the bulk density
//   itself is rho0 theta in the soil, so the volumes m/rho of the pressure and
//   continuity sums tile space (the continuity density let theta drift to
//   0.45-0.50 at n = 0.4 in a falling-head test, and the flux with it).
// intrinsic: work space for the EOS's input density, one per liquid particle.
template <int D>
void partlySaturatedPressures(ParticleSet<D>& L, const LiquidWork<D>& w, const EquationOfState& eos, Real rho0,
                              Real thetaS, bool summation, const std::vector<Real>& suction, std::vector<Real>& intrinsic) {
    Real* rhoI = intrinsic.data();
    forThreadShares(static_cast<long>(L.size()), [&](long b, long e) {
        for (long i = b; i < e; ++i) {
            const bool inSoil = w.porosity[i] < soilPorosityLimit;
            if (inSoil && summation) L.rho[i] = rho0 * w.theta[i];
            rhoI[i] = (inSoil ? rho0 * w.theta[i] : L.rho[i]) / w.nEff[i];
        }
        eos.pressures(rhoI + b, nullptr, L.p.data() + b, std::size_t(e - b));
        for (long i = b; i < e; ++i) {
            if (partlyFilled(w, std::size_t(i), thetaS)) L.p[i] = std::max(L.p[i], Real(0));
            L.p[i] -= suction[i];
        }
    });
}

}  // namespace sph::soil
