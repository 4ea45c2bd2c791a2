#pragma once
// Pair loops of the two-phase (liquid + fixed porous solid) model, MODEL.md §4-§5.
// Smoothing lengths are per particle (h_ij = (h_i + h_j)/2) so the liquid keeps
// its neighbours where it is spread thin in low-porosity soil.
//
// Notation: rho is the liquid's bulk density (mass per mixture volume), nEff the
// porosity seen by modification 1 (the porosity field, or 1 for "previous"),
// rho/nEff the intrinsic density that enters the EOS.
#include "sph/core/ThreadShares.hpp"
#include "sph/liquid/EquationOfState.hpp"
#include "sph/neighbours/CellList.hpp"
#include "sph/neighbours/CrossList.hpp"
#include "sph/neighbours/VerletList.hpp"
#include "sph/particles/ParticleSet.hpp"
#include "sph/soil/ConductivityLaw.hpp"
#include "sph/solver/Schemes.hpp"
#include "sph/soil/WallContact.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace sph::soil {

// symmetric: -sum m_j (p_i/rho_i^2 + p_j/rho_j^2) grad W (standard SPH).
// difference: -(1/rho_i) sum V_j (p_j - p_i) grad W (Bui & Nguyen 2017); unstable at a free surface.
// volume: -(1/rho_i) sum V_j (p_i + p_j) grad W. Its error term p_i sum V_j grad W
// vanishes wherever the liquid's volumes tile space, also across the jump of
// the bulk density at the soil surface (where the symmetric form's weights
// rho_j/rho_i push liquid into the soil), and it keeps the symmetric form's
// outward push on a compressed free surface.
enum class PressureForm { symmetric, difference, volume };

// Fields of the liquid that the pair loops share (work arrays, per step).
template <int D>
struct LiquidWork {
    std::vector<Real> h;        // smoothing length
    std::vector<Real> nEff;     // porosity used by modification 1 (1: previous model)
    std::vector<Real> porosity; // porosity field n = 1 - sum_S V_s W
    std::vector<Real> wallOpen; // share of the support open to liquid: max(0.25, 1 - sum_W V_w W), and with modification 1 at least sum_S V_b W
    // Partly saturated soil only (suction or phase permeability):
    std::vector<Real> theta;    // volumetric water content sum_L (m/rho0) W / wallOpen
    std::vector<Real> dryPull;  // S at Theta = 0, rho g h_c(n): the tension of the dry soil beyond a wetting front
    std::vector<Real> soilPorosity; // the soil's own n in the support (bulk-volume mean; 1 without soil): h_c reads it
    // Nonlinear drag law only (DragLaw.hpp; empty for darcy, which then costs nothing):
    std::vector<Real> gOverK;   // (g/K)_i of the drag rate: the law's local K = g/(g/K)_i
    std::vector<Real> speed;    // |v_L - v_S| at the neighbourhood pass (the soil is fixed: |v_L|)
};

// Fixed-solid data computed once: true and bulk volumes and g/K per particle.
struct SolidConstants {
    std::vector<Real> trueVolume;  // m / rho_s
    std::vector<Real> bulkVolume;  // m / rho_d = trueVolume / (1 - n): eq. 8's compensation
    std::vector<Real> dragVolume;  // bulkVolume |g|/K: the drag's weight per unit W
};

// The solid's constants from its fields (porosity, soilDensity, conductivity as
// filled), with K from the conductivity law (null: K as filled) into `conductivity`.
template <int D>
void solidConstants(const ParticleSet<D>& S, const ConductivityLaw* law, Real g, SolidConstants& sc, std::vector<Real>& conductivity) {
    sc.trueVolume.resize(S.size());
    sc.bulkVolume.resize(S.size());
    sc.dragVolume.resize(S.size());
    conductivity.resize(S.size());
    if (S.empty()) return;
    for (const char* f : {"porosity", "soilDensity", "conductivity"})
        if (!S.extra.count(f))
            throw std::runtime_error(std::string("solid particles lack the field '") + f +
                                     "' (fill the soil with sphFill: porosity, soilDensity, hydraulicConductivity)");
    const auto& n = S.extra.at("porosity");
    const auto& rs = S.extra.at("soilDensity");
    const auto& Kc = S.extra.at("conductivity");
    if (law) law->conductivities(n.data(), Kc.data(), conductivity.data(), S.size());  // K(n)
    else conductivity.assign(Kc.begin(), Kc.end());
    const long N = static_cast<long>(S.size());
#pragma omp parallel for schedule(static)  // a moving soil calls this every step
    for (long j = 0; j < N; ++j) {
        sc.trueVolume[j] = S.m[j] / rs[j];
        sc.bulkVolume[j] = sc.trueVolume[j] / (1 - n[j]);
        const Real gOverK = g / conductivity[j];
        sc.dragVolume[j] = sc.bulkVolume[j] * gOverK;
    }
}

// Porosity field and drag rate at the liquid particles.
// n_i = 1 - sum_S V_s,j W(r_ij, h_s) (§4); drag per unit liquid mass = n_i (g/K)_i (v_L - v_S)
// with (g/K)_i = sum_S V_b,j (g/K)_j W(r_ij, h_s) (§5, Bui & Nguyen 2017).
// That is Darcy's rate; a nonlinear drag law (DragLaw.hpp) scales it afterwards,
// from the (g/K)_i kept in w.gOverK when that array is sized.
// With modification 1, h_s = h_i, the liquid particle's own h: the width over
// which its water content is averaged (the pore water is spread to
// h_i = h0 n^(-1/2)), so that theta/n, the EOS's input, is 1 in saturated soil
// also where n changes. With the pair mean (h_i + h0)/2 the porosity was
// averaged over 2.1 h0 and the water content over 3.2 h0 at n = 0.1: at the
// sample's faces theta/n strayed from 1, with pressure spikes of kPa, and the
// falling-head K came out 6-47 % high. The 'previous' model's EOS does not read
// n; it keeps the pair mean (with h_i it blew up at n <= 0.2 in waterContent).
// The bulk volume V_b = V_s/(1-n) is eq. 8: the same drag whether or not eq. 6 is on.
// Both sums are divided by max(1 - sum_W V_w W, sum_S V_b W): next to a wall the
// support is partly wall, which holds no soil, so soil packed against a wall
// keeps its own n instead of a value rising towards 1; inside the soil the
// lattice sum of V_b W (1.005 at h = 1.5 dp) would otherwise bias n by
// 0.5 % (1 - n), which is 2 % of n at n = 0.2 and shows in the pore pressure.
// With Keep (a moving soil), the pass also keeps, for the drag exchange and
// the pore force (CouplingLoops.hpp), W(r_ij, h_s) of every entry of liqSolid
// (0 beyond the support) and per liquid particle sum V_b (g/K) W and sum m W:
// the positions do not change from here to the next step's first half kick.
struct SoilPairWeights {
    std::vector<Real> W, drag, mass;
};

template <int D, class K, bool Keep = false>
void porosityAndDrag(const ParticleSet<D>& liq, LiquidWork<D>& w, const ParticleSet<D>& solid,
                     const CrossList<D>& liqSolid, const SolidConstants& sc, const ParticleSet<D>& wall,
                     const std::vector<Real>& wallVolume, const CrossList<D>& liqWall, Real hSolid,
                     Real minPorosity, bool correction, std::vector<Real>& dragRate, SoilPairWeights* keep = nullptr) {
    const long N = static_cast<long>(liq.size());
    if constexpr (Keep) {
        keep->W.resize(liqSolid.entries());
        keep->drag.resize(liq.size());
        keep->mass.resize(liq.size());
    }
    // Chunks: the liquid is stored in cell order, so one thread's half of it would hold
    // all of the soil pairs (the pore water) and the other's none (the free water).
#pragma omp parallel for schedule(static, 64)
    for (long i = 0; i < N; ++i) {
        const Real hi = w.h[i];
        const Real hs = correction ? hi : Real(0.5) * (hi + hSolid);
        const K kernel(hs);  // one h for all of i's solid and wall pairs: no per-pair normalisation
        Real phi = 0, gk = 0, bulk = 0, mass = 0;
        const Real r2max = K::supportFactor * K::supportFactor * hs * hs;
        std::size_t k = liqSolid.begin(std::size_t(i));
        liqSolid.forEach(i, liq.x, solid.x, [&](std::uint32_t j, const Vec<D>&, Real r2) {
            const std::size_t e = k++;
            if (r2 >= r2max) {  // listed for the skin, beyond the support
                if constexpr (Keep) keep->W[e] = 0;
                return;
            }
            const Real W = kernel.W(std::sqrt(r2));
            phi += sc.trueVolume[j] * W;
            bulk += sc.bulkVolume[j] * W;
            gk += sc.dragVolume[j] * W;
            if constexpr (Keep) {
                keep->W[e] = W;
                mass += solid.m[j] * W;
            }
        });
        if constexpr (Keep) {
            keep->drag[i] = gk;
            keep->mass[i] = mass;
        }
        // sum V_b n W / sum V_b W = 1 - sum V_s W / sum V_b W, since V_b n = V_b - V_s.
        if (!w.soilPorosity.empty()) w.soilPorosity[i] = bulk > 0 ? 1 - phi / bulk : Real(1);
        Real cover = 0;
        liqWall.forEach(i, liq.x, wall.x, [&](std::uint32_t j, const Vec<D>&, Real r2) {
            if (r2 >= r2max) return;
            cover += wallVolume[j] * kernel.W(std::sqrt(r2));
        });
        const Real wallOpen = std::max(Real(0.25), 1 - cover);
        const Real open = std::max(wallOpen, bulk);
        // Modification 1: theta and n as shares of the same open volume, so
        // theta + (1 - n) sums to 1 in saturated soil against a wall too
        // (over wallOpen alone, waterContent gave theta = 0.132 at n = 0.1).
        w.wallOpen[i] = correction ? open : wallOpen;
        phi /= open;
        gk /= open;
        const Real n = std::clamp(1 - phi, minPorosity, Real(1));
        w.porosity[i] = n;
        w.nEff[i] = correction ? n : Real(1);
        if (!w.gOverK.empty()) w.gOverK[i] = gk;
        dragRate[i] = n * gk;
    }
}

// Volumetric water content theta_i = sum_L (m_j/rho0) W_ij (MODEL.md §6), over the
// part of the support that walls leave open (theta = n in saturated soil next to a wall too).
template <int D, class K>
void waterContent(const ParticleSet<D>& liq, LiquidWork<D>& w, const VerletList<D>& liqList, Real rho0) {
    const long N = static_cast<long>(liq.size());
#pragma omp parallel for schedule(static)
    for (long i = 0; i < N; ++i) {
        const Real hi = w.h[i];
        Real sum = liq.m[i] * K::W(0, hi);
        liqList.forEach(i, liq.x, [&](std::uint32_t j, const Vec<D>&, Real r2) {
            const Real hij = Real(0.5) * (hi + w.h[j]);
            if (r2 >= K::supportFactor * K::supportFactor * hij * hij) return;
            sum += liq.m[j] * K::W(std::sqrt(r2), hij);
        });
        w.theta[i] = sum / (rho0 * w.wallOpen[i]);
    }
}

template <int D>
struct SoilDensityParams {
    Real delta = 0.1;
    Real c0 = 0;
    Real rho0 = 0;
    Vec<D> g = Vec<D>::Zero();
};

// Continuity equation for the bulk density with delta-SPH diffusion of the
// intrinsic density rho/nEff (diffusing the bulk density would smear the jump
// of n at the soil surface). Fourtakas hydrostatic correction when Diff says so.
template <int D, class K, DensityDiffusion Diff>
void soilContinuity(ParticleSet<D>& liq, const LiquidWork<D>& w, const VerletList<D>& liqList,
                    const ParticleSet<D>& wall, const std::vector<Real>& wallVolume, const CrossList<D>& liqWall,
                    Real hWall, const SoilDensityParams<D>& prm) {
    const Real hydro = prm.rho0 / (prm.c0 * prm.c0);
    const long N = static_cast<long>(liq.rows());  // a parallel run's ghosts are neighbours only
#pragma omp parallel for schedule(static)
    for (long i = 0; i < N; ++i) {
        const Vec<D> vi = liq.v[i];
        const Real hi = w.h[i], rhoi = liq.rho[i], ri = rhoi / w.nEff[i];
        Real div = 0, diff = 0;
        liqList.forEach(i, liq.x, [&](std::uint32_t j, const Vec<D>& xij, Real r2) {
            const Real hij = Real(0.5) * (hi + w.h[j]);
            if (r2 >= K::supportFactor * K::supportFactor * hij * hij) return;
            const Real F = K::F(std::sqrt(r2), hij);
            const Real Vj = liq.m[j] / liq.rho[j];
            div += Vj * (vi - liq.v[j]).dot(xij) * F;
            if constexpr (Diff != DensityDiffusion::none) {
                Real d = liq.rho[j] / w.nEff[j] - ri;
                if constexpr (Diff == DensityDiffusion::Fourtakas) d += hydro * prm.g.dot(xij);
                diff -= 2 * d * F * Vj * hij;
            }
        });
        const Real hiw = Real(0.5) * (hi + hWall), r2w = K::supportFactor * K::supportFactor * hiw * hiw;
        liqWall.forEach(i, liq.x, wall.x, [&](std::uint32_t j, const Vec<D>& xij, Real r2) {
            if (r2 >= r2w) return;
            const Real F = K::F(std::sqrt(r2), hiw);
            div += wallVolume[j] * (vi - wall.v[j]).dot(xij) * F;
        });
        liq.drho[i] = rhoi * div + w.nEff[i] * prm.delta * prm.c0 * diff;
    }
}

// Adami walls seen by the two-phase liquid: extrapolated from the intrinsic
// density and pressure; a wall particle's bulk density is nWall times its
// intrinsic one, so that it stands in for liquid in the pores next to it.
template <int D, class K>
void soilWallState(ParticleSet<D>& wall, const std::vector<Real>& wallNEff, const ParticleSet<D>& liq,
                   const LiquidWork<D>& w, const CellList<D>& liqCells, Real hMax, Real hWall,
                   const EquationOfState& eos, const Vec<D>& g) {
    forThreadShares(static_cast<long>(wall.size()), [&](long b, long e) {
        for (long k = b; k < e; ++k) {
            Real sumW = 0, sumP = 0;
            Vec<D> sumRhoR = Vec<D>::Zero(), sumV = Vec<D>::Zero();
            liqCells.forNeighbours(wall.x[k], liq.x, K::supportFactor * Real(0.5) * (hWall + hMax), [&](std::uint32_t f, const Vec<D>& xwf, Real r2) {
                const Real h = Real(0.5) * (hWall + w.h[f]);
                if (r2 >= K::supportFactor * K::supportFactor * h * h) return;
                const Real W = K::W(std::sqrt(r2), h);
                sumW += W;
                sumP += liq.p[f] * W;
                sumRhoR += (liq.rho[f] / w.nEff[f] * W) * xwf;
                sumV += W * liq.v[f];
            });
            if (sumW > 0) {
                wall.p[k] = (sumP + (g - wall.a[k]).dot(sumRhoR)) / sumW;
                wall.vb[k] = 2 * wall.v[k] - sumV / sumW;
            } else {
                wall.p[k] = 0;  // rho0
                wall.vb[k] = wall.v[k];
            }
        }
        eos.densities(wall.p.data() + b, wallNEff.data() + b, wall.rho.data() + b, std::size_t(e - b));
    });
}

template <int D>
struct SoilMomentumParams {
    Real mu = 1e-3;
    Real alpha = 0;
    Real c0 = 0;
    Vec<D> g = Vec<D>::Zero();
};

// Non-drag acceleration of the liquid (its pressure part alone into pressureAcc when given): nEff_i times the SPH pressure term over
// bulk densities (mixture theory: -(1/rho0) grad p per unit liquid mass, §4),
// Morris viscosity, optional Monaghan viscosity, gravity. The drag is applied
// exactly by the integrator.
// With suction (Pull), the volume form's free-surface condition p = 0 becomes
// p = -o_i, o_i = dryPull_i: missing neighbours are dry soil, whose water is at
// tension rho g h_c, so a wetting front feels the Green-Ampt suction head
// (docs/theory.md). Pairs use P = max(p + o_i, 0): in full support the shift
// o_i multiplies sum V_j grad W and vanishes; the floor says that water in the
// soil is never in more tension than the dry soil's suction (beyond it air
// enters the pores), which keeps liquid particles from attracting (clumping).
// The pair term of liquid particle i's momentum due to neighbour j (liquid, or
// a wall with its Adami state): its pressure part (before the factor nEff_i)
// and its viscous part, added into pres and visc.
template <int D, class K, PressureForm Form, Viscosity Visc, bool Pull>
struct SoilMomentumPair {
    static_assert(!Pull || Form == PressureForm::volume, "the dry-soil pull is a boundary condition of the volume form");
    static constexpr bool laminar = Visc != Viscosity::artificial;
    static constexpr bool artificial = Visc != Viscosity::laminar;
    const SoilMomentumParams<D>& prm;
    Vec<D> vi;
    Real pi, rhoi, oi, twoMu;

    SoilMomentumPair(const SoilMomentumParams<D>& prm, const ParticleSet<D>& liq, const LiquidWork<D>& w, std::size_t i)
        : prm(prm), vi(liq.v[i]), pi(liq.p[i]), rhoi(liq.rho[i]), oi(Pull ? w.dryPull[i] : Real(0)), twoMu(2 * prm.mu) {
        if constexpr (Pull) pi = std::max(pi + oi, Real(0));
    }
    void operator()(Real mj, Real pj, Real rhoj, const Vec<D>& vj, const Vec<D>& xij, Real r2, Real hij, Vec<D>& pres, Vec<D>& visc) const {
        const Real F = K::F(std::sqrt(r2), hij);
        if constexpr (Form == PressureForm::symmetric)
            pres -= (mj * (pi / (rhoi * rhoi) + pj / (rhoj * rhoj)) * F) * xij;
        else if constexpr (Form == PressureForm::difference)
            pres -= (mj * (pj - pi) / (rhoi * rhoj) * F) * xij;
        else if constexpr (Pull)
            pres -= (mj * (pi + std::max(pj + oi, Real(0))) / (rhoi * rhoj) * F) * xij;
        else
            pres -= (mj * (pi + pj) / (rhoi * rhoj) * F) * xij;
        const Real eta2 = Real(0.01) * hij * hij;
        const Vec<D> vij = vi - vj;
        if constexpr (laminar) visc += (mj * twoMu / (rhoi * rhoj) * r2 * F / (r2 + eta2)) * vij;
        if constexpr (artificial) {  // approaching pairs only, as a select: in a stirred flow the sign defeats the branch predictor
            const Real vx = std::min(vij.dot(xij), Real(0));
            visc += (mj * prm.alpha * hij * prm.c0 * vx / (r2 + eta2) / (Real(0.5) * (rhoi + rhoj)) * F) * xij;
        }
    }
};

// With a moving skeleton the soil's wall contact holds its pore water too
// (contact on; WallContact.hpp, with the liquid's c0). Why: the Adami walls
// extrapolate the liquid's pressure; where a dilating soil puts its pore
// water in tension (-1.2 kPa under a paddle that lifts the bed), a wall
// particle takes the tension and the pair pulls the liquid towards it, the
// closer the harder: particles went through the floor of the paddle mixer
// with 1.5 cm clearance. A particle on a wall sits dp from the wall's first
// row, so the range (0.75 dp by default) is only reached by one already on
// its way in; a fixed skeleton leaves it off (its checks keep their numbers).
template <int D, class K, PressureForm Form, Viscosity Visc, bool Pull = false>
void soilAcceleration(ParticleSet<D>& liq, const LiquidWork<D>& w, const VerletList<D>& liqList,
                      const ParticleSet<D>& wall, const std::vector<Real>& wallVolume, const CrossList<D>& liqWall,
                      Real hWall, const SoilMomentumParams<D>& prm, Vec<D>* pressureAcc, const WallContact& contact) {
    const bool touch = contact.on();
    const long N = static_cast<long>(liq.rows());  // a parallel run's ghosts are neighbours only
#pragma omp parallel for schedule(static)
    for (long i = 0; i < N; ++i) {
        const SoilMomentumPair<D, K, Form, Visc, Pull> pair(prm, liq, w, std::size_t(i));
        const Real hi = w.h[i];
        Vec<D> pres = Vec<D>::Zero(), visc = Vec<D>::Zero(), push = Vec<D>::Zero();
        liqList.forEach(i, liq.x, [&](std::uint32_t j, const Vec<D>& xij, Real r2) {
            const Real hij = Real(0.5) * (hi + w.h[j]);
            if (r2 >= K::supportFactor * K::supportFactor * hij * hij) return;
            pair(liq.m[j], liq.p[j], liq.rho[j], liq.v[j], xij, r2, hij, pres, visc);
        });
        const Real hiw = Real(0.5) * (hi + hWall), r2w = K::supportFactor * K::supportFactor * hiw * hiw;
        liqWall.forEach(i, liq.x, wall.x, [&](std::uint32_t j, const Vec<D>& xij, Real r2) {
            if (touch) push += contact.push(xij, r2);
            if (r2 >= r2w) return;
            pair(wall.rho[j] * wallVolume[j], wall.p[j], wall.rho[j], wall.vb[j], xij, r2, hiw, pres, visc);
        });
        liq.a[i] = w.nEff[i] * pres + visc + prm.g;
        if (touch) liq.a[i] += push;
        if (pressureAcc) pressureAcc[i] = w.nEff[i] * pres;  // a moving soil's pore force reads it (CouplingLoops.hpp)
    }
}

// The pore water's force on each wall particle: minus m_i times the wall
// pairs' terms above, summed over its liquid neighbours (a wall's load). The
// pressure part is taken whole: the liquid's momentum takes nEff_i of it, and a
// moving soil the rest, through its pore force, which interpolates the whole
// gradient (CouplingLoops.hpp); so the walls carry the pore pressure over
// their full area, as the total stress sigma' - p I says.
// Serial over the liquid (the list is per liquid particle), run only when sampled.
template <int D, class K, PressureForm Form, Viscosity Visc, bool Pull = false>
std::vector<Vec<D>> soilWallForces(const ParticleSet<D>& liq, const LiquidWork<D>& w, const ParticleSet<D>& wall,
                                   const std::vector<Real>& wallVolume, const CrossList<D>& liqWall, Real hWall,
                                   const SoilMomentumParams<D>& prm, const WallContact& contact) {
    std::vector<Vec<D>> f(wall.size(), Vec<D>::Zero());
    for (std::size_t i = 0; i < liq.size(); ++i) {
        const SoilMomentumPair<D, K, Form, Visc, Pull> pair(prm, liq, w, i);
        const Real hiw = Real(0.5) * (w.h[i] + hWall), r2w = K::supportFactor * K::supportFactor * hiw * hiw;
        liqWall.forEach(i, liq.x, wall.x, [&](std::uint32_t j, const Vec<D>& xij, Real r2) {
            f[j] -= liq.m[i] * contact.push(xij, r2);
            if (r2 >= r2w) return;
            Vec<D> pres = Vec<D>::Zero(), visc = Vec<D>::Zero();
            pair(wall.rho[j] * wallVolume[j], wall.p[j], wall.rho[j], wall.vb[j], xij, r2, hiw, pres, visc);
            f[j] -= liq.m[i] * (pres + visc);
        });
    }
    return f;
}

}  // namespace sph::soil
