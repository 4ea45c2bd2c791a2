#pragma once
// What a solver's physics offers the time loop. One virtual call per step;
// the pair loops behind it are templates chosen once (see LiquidModel).
#include "sph/core/Timers.hpp"
#include "sph/neighbours/CellList.hpp"
#include "sph/particles/ParticleSet.hpp"

#include <functional>
#include <string>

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
        rep.lost.append(lost);
    }
    L.erase(drop);
}

template <int D>
class StepModel {
public:
    virtual ~StepModel() = default;
    virtual std::string describe() const = 0;
    // Computes what the saved state does not hold (wall state, cells); on a fresh
    // start from the pre-processor also density/pressure/acceleration.
    virtual void initialise(Particles<D>& p, bool freshStart) = 0;
    virtual StepLimit stableStep(const Particles<D>& p) const = 0;
    virtual void step(Particles<D>& p, Real dt, long index, StepReport<D>& report) = 0;

    virtual Real h() const = 0;
    virtual Real kernelRadius() const = 0;
    virtual std::function<Real(Real)> kernelValue() const = 0;
    virtual Real rho0() const = 0;
    virtual Vec<D> gravity() const = 0;
    virtual const Box<D>& domain() const = 0;

    Timers& timers() { return timers_; }

protected:
    Timers timers_;
};

}  // namespace sph
