#pragma once
// What a solver's physics offers the time loop. One virtual call per step;
// the pair loops behind it are templates chosen once (see LiquidModel).
#include "sph/core/Timers.hpp"
#include "sph/neighbours/CellList.hpp"
#include "sph/parallel/Decomposition.hpp"
#include "sph/particles/ParticleSet.hpp"
#include "sph/walls/BodyLoad.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

namespace sph {

struct StepLimit {
    Real dt = 0;
    const char* limiter = "";  // which limit set the step: acoustic | viscous | force
};

template <int D>
struct StepReport {
    bool nonFinite = false;         // NaN/Inf position or velocity: blow-up
    Label badId = -1;               // first offending particle
    Vec<D> badPosition = Vec<D>::Zero();
    ParticleSet<D> lost{Phase::liquid};  // particles that left the domain this step
    std::size_t outflow = 0;             // particles removed through an outflow face
};

// Drift bookkeeping shared by the models: flags NaN (blow-up), removes
// particles that left the domain (outflow faces: counted; elsewhere: lost).
template <int D>
void collectLeaving(ParticleSet<D>& L, const Box<D>& box, long bad, long outside, StepReport<D>& rep) {
    const long N = static_cast<long>(L.size());
    if (bad) {
        for (long i = 0; i < N; ++i)
            if (!L.x[i].allFinite() || !L.v[i].allFinite()) { rep.nonFinite = true; rep.badId = L.id[i]; rep.badPosition = L.x[i]; return; }
    }
    if (!outside) return;
    std::vector<char> drop(N, 0);
    std::vector<std::uint32_t> lostIdx;
    for (long i = 0; i < N; ++i) {
        if (box.contains(L.x[i])) continue;
        drop[i] = 1;
        if (box.leavesThroughOutflow(L.x[i])) ++rep.outflow;
        else lostIdx.push_back(std::uint32_t(i));
    }
    if (!lostIdx.empty()) {
        ParticleSet<D> lost = L;
        lost.permute(lostIdx);
        lost.resize(lostIdx.size());
        rep.lost.phase = L.phase;
        rep.lost.append(lost);
    }
    L.erase(drop);
}

// The first half of kick-drift-kick for a moving set: v += dt/2 a, x += dt v
// (wrapped across periodic faces), then the leaving particles are collected.
// kick = false: the drift alone (a coupled model kicks its phases together first).
// only: when given, the particles with only[i] == 0 stay (seepageSph's pore water).
template <int D>
void kickDrift(ParticleSet<D>& S, const Box<D>& box, Real dt, StepReport<D>& rep, bool kick = true,
               const std::vector<Real>* only = nullptr) {
    const long N = static_cast<long>(S.size());
    const Real hdt = Real(0.5) * dt;
    long outside = 0, bad = 0;
#pragma omp parallel for schedule(static) reduction(+ : outside, bad)
    for (long i = 0; i < N; ++i) {
        if (only && (*only)[i] == 0) continue;
        if (kick) S.v[i] += hdt * S.a[i];
        S.x[i] += dt * S.v[i];
        box.wrap(S.x[i]);
        if (!S.x[i].allFinite() || !S.v[i].allFinite()) ++bad;
        else if (!box.contains(S.x[i])) ++outside;
    }
    collectLeaving(S, box, bad, outside, rep);
}

// Whether any point has moved more than `distance` from where it was (moving walls against their list's build).
template <int D>
bool movedMoreThan(const std::vector<Vec<D>>& x, const std::vector<Vec<D>>& x0, Real distance) {
    const Real d2 = distance * distance;
    const long N = static_cast<long>(x.size());
    int moved = 0;
#pragma omp parallel for schedule(static) reduction(| : moved)
    for (long k = 0; k < N; ++k) moved |= (x[k] - x0[k]).squaredNorm() > d2;
    return moved != 0;
}

// The liquid's adaptive step (MODEL.md §8): min of the acoustic CFL limit
// maxCo h/(c0 + |v|max), the viscous limit viscousFactor h^2/nu and the force
// limit forceFactor sqrt(h/|a|max), naming the one that set it.
template <int D>
StepLimit liquidStepLimit(const ParticleSet<D>& L, Real h, Real c0, Real maxCo, Real nu, Real viscousFactor,
                          Real forceFactor) {
    Real v2 = 0, a2 = 0;
    const long N = static_cast<long>(L.size());
#pragma omp parallel for reduction(max : v2, a2)
    for (long i = 0; i < N; ++i) {
        v2 = std::max(v2, L.v[i].squaredNorm());
        a2 = std::max(a2, L.a[i].squaredNorm());
    }
    StepLimit lim{maxCo * h / (c0 + std::sqrt(v2)), "acoustic"};
    if (nu > 0) {
        const Real dv = viscousFactor * h * h / nu;
        if (dv < lim.dt) lim = {dv, "viscous"};
    }
    if (a2 > 0) {
        const Real da = forceFactor * std::sqrt(h / std::sqrt(a2));
        if (da < lim.dt) lim = {da, "force"};
    }
    return lim;
}

template <int D>
class StepModel {
public:
    virtual ~StepModel() = default;
    virtual std::string describe() const = 0;
    // Computes what the saved state does not hold (wall state, cells); on a fresh
    // start from the pre-processor also density/pressure/acceleration.
    // t is the start time (moving walls are placed by it).
    virtual void initialise(Particles<D>& p, Real t, bool freshStart) = 0;
    virtual StepLimit stableStep(const Particles<D>& p) const = 0;
    // Advances by dt to time t.
    virtual void step(Particles<D>& p, Real t, Real dt, long index, StepReport<D>& report) = 0;
    // The liquid's load on each wall body now (wallForces); empty when the model has none.
    virtual std::vector<BodyLoad<D>> wallLoads(const Particles<D>&, Real) const { return {}; }

    virtual Real h() const = 0;
    virtual Real kernelRadius() const = 0;
    virtual std::function<Real(Real)> kernelValue() const = 0;
    virtual Real rho0() const = 0;
    virtual Vec<D> gravity() const = 0;
    virtual const Box<D>& domain() const = 0;
    // Lines for the end-of-run report (e.g. how often the neighbour list was built).
    virtual std::string statistics() const { return {}; }
    // A line for each logged step (an implicit model's linear solve); empty for none.
    virtual std::string stepLog() const { return {}; }
    // How many particles the model integrates (the particle-steps it reports): the liquid's unless it moves others.
    virtual std::size_t integrated(const Particles<D>& p) const { return p.liquid.size(); }

    // A parallel run's decomposition (nullptr: the model runs serially).
    virtual const Decomposition<D>* decomposition() const { return nullptr; }
    // A restart of a parallel run: the decomposition saved with its start folder (before initialise).
    virtual void resumeDecomposition(const Decomposition<D>&) {}
    // The phase a parallel run decomposes; every process keeps the others whole (walls, a fixed soil).
    virtual Phase decomposedPhase() const { return Phase::liquid; }

    Timers& timers() { return timers_; }
    const Timers& timers() const { return timers_; }

protected:
    Timers timers_;
};

}  // namespace sph
