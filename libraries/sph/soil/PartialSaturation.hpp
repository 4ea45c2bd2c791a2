#pragma once
// The per-step laws of a fixed soil's liquid (SoilWaterModel): a nonlinear
// drag law's scaling of the drag rate, and in partly saturated soil the
// water content, phase permeability and suction (modifications 3 and 4).
// Each law is one call per thread's share of the particles (PermeabilityLaw.hpp).
#include "sph/core/ThreadShares.hpp"
#include "sph/neighbours/VerletList.hpp"
#include "sph/particles/ParticleSet.hpp"
#include "sph/soil/SoilLoops.hpp"
#include "sph/soil/SoilProperties.hpp"

#include <vector>

namespace sph::soil {

// A nonlinear drag law on one thread's share [b, e): the speeds inline
// (the soil is fixed, so |v_L - v_S| = |v_L|), then one call (DragLaw.hpp).
// It sees Darcy's rate n (g/K), before any division by k_r.
template <int D>
void scaleDrag(const ParticleSet<D>& L, LiquidWork<D>& w, const DragLaw& drag, Real g, Real* beta, long b, long e) {
    for (long i = b; i < e; ++i) w.speed[i] = L.v[i].norm();
    drag.scaleRates(w.speed.data() + b, w.porosity.data() + b, w.gOverK.data() + b, g, beta + b, e - b);
}

// Modifications 3 and 4 at the current positions: Theta from the water
// content, the drag rate (scaled by a nonlinear drag law, then) divided by
// k_r(Theta), the suction S(n, Theta).
// h_c is the soil's (its pores'), not the smoothed field's: at the soil
// surface the field rises towards 1 over 2h and h_c(n) towards 0, which
// held the first few dp of a suction front 20 % behind Green-Ampt; so the
// suction law reads soilPorosity.
template <int D, class K>
void partialSaturation(ParticleSet<D>& L, LiquidWork<D>& w, const VerletList<D>& liqList, const SoilProperties& sp, Real rho0,
                       Real g, std::vector<Real>& Theta, std::vector<Real>& suction) {
    waterContent<D, K>(L, w, liqList, rho0);
    const auto& u = sp.unsaturated;
    const bool reduce = u.reducesFlow(), pull = u.suctionActs(), nonlinear = sp.nonlinearDrag();
    const Real rhoG = rho0 * g;
    Real* beta = L.field("dragRate").data();
    // Each thread hands the laws its own share: one call per law and thread.
    forThreadShares(static_cast<long>(L.size()), [&](long b, long e) {
        for (long i = b; i < e; ++i) Theta[i] = u.retention.normalised(w.theta[i]);
        if (nonlinear) scaleDrag(L, w, *sp.drag, g, beta, b, e);
        if (reduce) u.permeability->divideRates(Theta.data() + b, beta + b, e - b);
        if (pull) u.suction->suctions(rhoG, w.soilPorosity.data() + b, Theta.data() + b, suction.data() + b, w.dryPull.data() + b, e - b);
    });
    L.field("waterContent") = w.theta;
    L.field("suction") = suction;
}

}  // namespace sph::soil
