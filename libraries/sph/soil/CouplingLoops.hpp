#pragma once
// The liquid and a moving soil skeleton, two ways (issue 13, docs/theory.md
// "Water in a moving soil"):
//  - drag: each liquid particle i relaxes towards the soil's local velocity
//    v_S,i = sum_j w_ij v_j / sum_j w_ij, w_ij = V_b,j (g/K)_j W(r_ij, h_s,i),
//    the weights of its drag rate (SoilLoops.hpp, porosityAndDrag); the soil
//    particle j receives -J_i w_ij / sum_k w_ik of i's drag impulse J_i, so the
//    drag conserves momentum pair by pair, to round-off;
//  - the relaxation is that of the pair of phases: the relative velocity
//    u = v_L - v_S decays at beta (1 + mu), mu = rho_L/rho_S the bulk
//    densities' ratio at i, and the exact solution of du/dt = -beta (1 + mu) u
//    + (a_L - a_S) over the half kick sets the impulse: stable at any beta dt,
//    also where the water outweighs the soil (mu > 1, where giving the soil
//    the reaction of the fixed-soil relaxation diverges);
//  - pore pressure on the soil: -(1 - n) grad p per unit volume, which is
//    -grad p/rho_s per unit soil mass, grad p interpolated from the liquid's
//    own pressure acceleration (porePressureAcceleration).
#include "sph/neighbours/CrossList.hpp"
#include "sph/particles/ParticleSet.hpp"
#include "sph/soil/SoilLoops.hpp"

#include <cmath>
#include <vector>

namespace sph::soil {

// Per liquid particle: the drag impulse of the last half kick, the inverse of
// the sum of its weights, its soil width h_s; the weights the porosity pass kept (SoilLoops.hpp),
// and for each entry of the soil's liquid list (solidLiq) its entry in the
// liquid's soil list (liqSolid), whose W it reads: each kernel value of the
// coupling is evaluated once per step, not five times (two half kicks, two
// reactions, the pore force).
template <int D>
struct DragExchange {
    std::vector<Vec<D>> J;
    std::vector<Real> invWeight;  // 1 / the sum of its weights (0: no drag impulse)
    std::vector<Real> hs;
    SoilPairWeights kept;
    std::vector<std::size_t> soilEntry;
    std::vector<Real> poreV;      // porePressureAcceleration: V_i and (m_i / n_i) a_p,i per liquid particle
    std::vector<Vec<D>> poreG;
    std::vector<Real> poreNorm;   // max(S_L, S_S) per soil particle (0: no liquid near)
    void resize(std::size_t n) { J.resize(n); invWeight.resize(n); hs.resize(n); }
    // After the lists are built or renumbered: entry k of solidLiq row j is
    // entry soilEntry[k] of liqSolid (CrossList::none: not listed there).
    // liqSolid is transposed by a counting sort, which leaves each soil
    // particle's liquid neighbours in index order as solidLiq's rows are, and
    // the two are merged: linear in the entries (a search per entry was 3 % of
    // the paddle mixer's run, at every build and renumbering). A pair is the
    // same pair only through opposite images: where the lists' radius passes
    // half a period, a row holds two images of one particle (a search by index
    // alone linked both to the first, so one image's drag and pore force went
    // to the soil twice, the other's not at all).
    void link(const CrossList<D>& solidLiq, const CrossList<D>& liqSolid, std::size_t nSolid) {
        soilEntry.resize(solidLiq.entries());
        start_.assign(nSolid + 1, 0);
        const std::size_t nLiquid = liqSolid.rows();
        for (std::size_t i = 0; i < nLiquid; ++i)
            liqSolid.forEachEntry(i, [&](std::size_t, std::uint32_t j) { ++start_[j + 1]; });
        for (std::size_t j = 0; j < nSolid; ++j) start_[j + 1] += start_[j];
        byLiquid_.resize(liqSolid.entries());
        fill_.assign(start_.begin(), start_.end() - 1);
        for (std::size_t i = 0; i < nLiquid; ++i)
            liqSolid.forEachEntry(i, [&](std::size_t k, std::uint32_t j) {
                byLiquid_[fill_[j]++] = {std::uint32_t(i), PeriodicImages<D>::opposite(liqSolid.image(k)), k};
            });
        const long N = static_cast<long>(nSolid);
#pragma omp parallel for schedule(static)
        for (long j = 0; j < N; ++j) {
            std::size_t b = start_[j];
            const std::size_t e = start_[j + 1];
            solidLiq.forEachEntry(std::size_t(j), [&](std::size_t k, std::uint32_t i) {
                while (b < e && byLiquid_[b].i < i) ++b;
                soilEntry[k] = CrossList<D>::none;
                for (std::size_t c = b; c < e && byLiquid_[c].i == i; ++c)
                    if (byLiquid_[c].image == solidLiq.image(k)) soilEntry[k] = byLiquid_[c].k;
            });
        }
    }
    // After each porosity pass: the kept W of each solidLiq entry, in the
    // soil's order, so that the passes over the soil (the two reactions, the
    // pore force) read it in sequence. Read through soilEntry, at random,
    // it was 56 % of the pore force's loop and did not speed up on two threads.
    void gatherSoilSide() {
        soilW_.assign(soilEntry.size(), 0);
        if (kept.W.empty()) return;  // no liquid particle lists soil: nothing to read
        const long K = static_cast<long>(soilEntry.size());
#pragma omp parallel for schedule(static)
        for (long k = 0; k < K; ++k) {
            // A select, not a branch: entries outside i's own list are common where h_s varies.
            const std::size_t e = soilEntry[k];
            const bool listed = e != CrossList<D>::none;
            const Real W = kept.W[listed ? e : 0];
            soilW_[k] = listed ? W : Real(0);
        }
    }
    // W(r_ij, h_s,i) of entry k of solidLiq (0 beyond i's support).
    Real soilSideW(std::size_t k) const { return soilW_[k]; }

private:
    struct LiquidEntry {
        std::uint32_t i;      // the liquid particle
        std::uint8_t image;   // the image of i that soil particle j sees
        std::size_t k;        // its entry in liqSolid
    };
    std::vector<std::size_t> start_, fill_;  // link(): the transposed rows
    std::vector<LiquidEntry> byLiquid_;
    std::vector<Real> soilW_;  // gatherSoilSide()
};

// Half kick of the liquid, tau, with the drag towards the moving soil (beta: the drag rate per liquid particle).
// skip(i): particles that something else moves (the outflow buffer).
template <int D, class Skip>
void dragKick(ParticleSet<D>& L, const LiquidWork<D>& w, const std::vector<Real>& beta, const ParticleSet<D>& S,
              const CrossList<D>& liqSolid, const SolidConstants& sc, Real tau, DragExchange<D>& ex, Skip&& skip) {
    const long N = static_cast<long>(L.size());
    const auto& Wk = ex.kept.W;
#pragma omp parallel for schedule(static, 64)  // chunks: the soil pairs are in one part of the liquid (porosityAndDrag)
    for (long i = 0; i < N; ++i) {
        ex.J[i].setZero();
        ex.invWeight[i] = 0;
        if (skip(i)) continue;
        const Real ws = ex.kept.drag[i], ms = ex.kept.mass[i];
        if (!(ws > 0) || !(beta[i] > 0) || !(ms > 0)) {
            L.v[i] += tau * L.a[i];
            continue;
        }
        Vec<D> vS = Vec<D>::Zero(), aS = Vec<D>::Zero();
        // No branch on W = 0 (entries beyond i's support add nothing): where the
        // widths h_s vary (a mixer's loosened bed) it was mispredicted.
        liqSolid.forEachEntry(std::size_t(i), [&](std::size_t k, std::uint32_t j) {
            const Real wij = sc.dragVolume[j] * Wk[k];
            vS += wij * S.v[j];
            aS += wij * S.a[j];
        });
        vS /= ws;
        aS /= ws;
        const Real mu = L.rho[i] * w.wallOpen[i] / ms;  // rho_L / rho_S, both over the same open volume
        const Real lam = beta[i] * (1 + mu), lt = lam * tau;
        const Vec<D> u = L.v[i] - vS, da = L.a[i] - aS;
        const Real e = std::exp(-lt), f = lt < Real(1e-12) ? tau : -std::expm1(-lt) / lam;
        const Vec<D> delta = (e * u + f * da - u - tau * da) / (1 + mu);
        L.v[i] += tau * L.a[i] + delta;
        ex.J[i] = L.m[i] * delta;
        ex.invWeight[i] = 1 / ws;
    }
}

// The soil's half kick, tau, and its share of the liquid's drag impulses
// (minus them, by the same weights): v_j += tau a_j + dv_j, in one pass.
template <int D>
void dragReaction(ParticleSet<D>& S, const CrossList<D>& solidLiq, const SolidConstants& sc, const DragExchange<D>& ex, Real tau) {
    const long N = static_cast<long>(S.size());
#pragma omp parallel for schedule(static)
    for (long j = 0; j < N; ++j) {
        S.v[j] += tau * S.a[j];
        Vec<D> J = Vec<D>::Zero();
        const Real vg = sc.dragVolume[j];
        // Branch-free: W = 0 or no impulse (invWeight 0, J 0) adds nothing. The
        // test per entry, mispredicted where h_s varies, made this pass 2.5x
        // slower per entry in the paddle mixer than in a uniform layer.
        solidLiq.forEachEntry(std::size_t(j), [&](std::size_t k, std::uint32_t i) {
            J += (vg * ex.soilSideW(k) * ex.invWeight[i]) * ex.J[i];
        });
        S.v[j] -= J / S.m[j];
    }
}

// The pore pressure's force on the soil, as grad p/rho_s per soil particle
// (the acceleration it takes away). The liquid's pressure acceleration a_p is
// -grad p/rho in the mixture (rho its intrinsic density), so grad p at soil
// particle j is the interpolation of -rho a_p over the liquid around it:
//   grad p_j = -sum_i V_i W(r_ij, h_s,i) rho_i a_p,i / max(S_L, S_S),
// S_L = sum_i V_i W the liquid's share of the support, S_S = sum_k V_k W the
// soil's own (bulk volumes, GranularModel::soilShares). In saturated soil S_L is the larger, and the soil
// feels the pressure gradient that holds the liquid, operator for operator: at
// rest exactly Archimedes' buoyancy, also at the soil surface, where the
// liquid's volumes do not tile space. Above the water table S_L < S_S and the
// force falls with the liquid's share.
// (A least-squares fit of grad p from the pressures read the liquid's pressure
// bump at the soil surface, which its own SPH gradient does not see: the
// effective stress was 10 Pa too high at every depth, at dp 2 and 1 mm. Each
// liquid particle handing (1 - n)/n of its pressure force to the soil left 1-5
// Pa: sum (1 - n_i) V_i is not the solid volume where the volumes do not tile.)
template <int D>
void porePressureAcceleration(const ParticleSet<D>& S, const ParticleSet<D>& L, const LiquidWork<D>& w,
                              const std::vector<Vec<D>>& pressureAcc, const CrossList<D>& solidLiq,
                              const std::vector<Real>& soilShare, DragExchange<D>& ex, std::vector<Vec<D>>& acc) {
    acc.resize(S.size());
    const auto& rs = S.extra.at("soilDensity");
    // Per liquid particle first (V_i rho_i a_p,i / n_i = (m_i / n_i) a_p,i):
    // two divisions per entry, and a branch on W = 0, were most of the pass.
    const long NL = static_cast<long>(L.size());
    ex.poreV.resize(L.size());
    ex.poreG.resize(L.size());
    ex.poreNorm.resize(S.size());
#pragma omp parallel for schedule(static)
    for (long i = 0; i < NL; ++i) {
        ex.poreV[i] = L.m[i] / L.rho[i];
        ex.poreG[i] = (L.m[i] / w.nEff[i]) * pressureAcc[i];
    }
    const long N = static_cast<long>(S.size());
#pragma omp parallel for schedule(static)
    for (long j = 0; j < N; ++j) {
        Real SL = 0;
        Vec<D> f = Vec<D>::Zero();
        solidLiq.forEachEntry(std::size_t(j), [&](std::size_t k, std::uint32_t i) {
            const Real W = ex.soilSideW(k);
            SL += W * ex.poreV[i];
            f += W * ex.poreG[i];
        });
        const Real norm = std::max(SL, soilShare[j]);
        ex.poreNorm[j] = norm;
        acc[j] = norm > 0 ? Vec<D>(-f / (norm * rs[j])) : Vec<D>::Zero();
    }
}

// mobileSoil poreForce conservative: liquid particle i keeps nEff_i of its
// pressure force m_i p_i (p_i its pressure term before nEff_i), as with the
// interpolated default, and the soil takes the rest, 1 - nEff_i: its
// interpolated share s_i = sum_j V_s,j W_ij / max(S_L, S_S)_j
// (porePressureAcceleration) and the remainder (1 - nEff_i - s_i), spread over
// i's soil neighbours by V_s,j W_ij. So each pair term's pressure force reaches
// the two phases whole, and their pressure forces sum to the walls' reaction.
// The remainder is non-zero where the two normalisations disagree: across the
// soil's surface and next to a wall (+-0.04 from row to row at a vertical wall).
// It goes to the soil because the skeleton can carry it at rest; the liquid
// cannot. When the liquid kept 1 - s_i instead, the liquid's rows next to the
// side wall of saturatedSlope's coarse column rose and sank by 1.3-1.5 mm/s
// over soil at rest (a net 0.9 m/s^2 up and down, K 1e-2 m/s), and a particle
// carried up the wall into the corner at the soil's top went into the wall;
// the run blew up at 2.61 s (docs/validation.md). Measured where it matters,
// an undrained load carried by the pore water: the floor carried 0.998 of it
// (testCoupledSoil), and 0.989-0.991 with the interpolated default.
// Call after porePressureAcceleration (its norms); acc as there.
template <int D>
void addUntakenPressure(const ParticleSet<D>& S, const ParticleSet<D>& L, const LiquidWork<D>& w,
                        const CrossList<D>& liqSolid, const CrossList<D>& solidLiq,
                        const SolidConstants& sc, DragExchange<D>& ex, std::vector<Vec<D>>& acc) {
    const long NL = static_cast<long>(L.size());
    // Per liquid particle: (1 - nEff_i - s_i) m_i p_i / sum_j V_s,j W_ij, into poreG (read no further this step).
#pragma omp parallel for schedule(static, 64)
    for (long i = 0; i < NL; ++i) {
        Real s = 0, phi = 0;
        liqSolid.forEachEntry(std::size_t(i), [&](std::size_t k, std::uint32_t j) {
            const Real vw = ex.kept.W[k] * sc.trueVolume[j];
            phi += vw;
            const Real norm = ex.poreNorm[j];
            if (norm > 0) s += vw / norm;
        });
        ex.poreG[i] = phi > 0 ? Vec<D>(((1 - w.nEff[i] - s) / phi) * ex.poreG[i]) : Vec<D>::Zero();
    }
    const auto& rs = S.extra.at("soilDensity");
    const long N = static_cast<long>(S.size());
#pragma omp parallel for schedule(static)
    for (long j = 0; j < N; ++j) {
        Vec<D> f = Vec<D>::Zero();
        solidLiq.forEachEntry(std::size_t(j), [&](std::size_t k, std::uint32_t i) { f += ex.soilSideW(k) * ex.poreG[i]; });
        acc[j] -= f / rs[j];  // V_s,j f is the force; V_s,j / m_j = 1 / rho_s,j
    }
}

}  // namespace sph::soil
