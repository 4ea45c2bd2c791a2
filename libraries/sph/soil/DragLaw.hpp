#pragma once
// Seepage drag law: how the drag rate beta of the liquid in the soil depends
// on the seepage speed. Darcy's law (the default) is linear, beta = n g/K;
// a nonlinear law (Forchheimer) scales it with the speed |v_L - v_S|. A law is
// a registered type in its own file under dragLaws/ (or a plugin library),
// selected by `drag { type <name>; ... }` in constant/soilProperties.
//
// The rate stays a rate: the kick integrates dv/dt = a - beta v exactly for
// the beta of the last neighbourhood pass (the nonlinear rate is lagged by
// half a step), so a stiff drag still sets no time-step limit.
//
// As for PermeabilityLaw, the solver calls a law once per thread's share of
// the particles inside a parallel region it already has, never per particle
// (no OpenMP in the law); a law derives from DragLawOf<Law>, whose loop
// inlines Law::factorOf, so a plugin law costs what a built-in does. A linear
// law is not called at all: Darcy pays nothing.
#include "sph/core/RunTimeSelection.hpp"
#include "sph/core/Types.hpp"

#include <cstddef>
#include <string>

namespace sph {

class Dictionary;

class DragLaw {
public:
    virtual ~DragLaw() = default;
    // On entry rate[i] is Darcy's n_i (g/K)_i; on return the law's rate, for
    // i < count (one thread's share). speed: |v_L - v_S| (the soil is fixed, so
    // |v_L|); porosity: the field n_i; gOverK: (g/K)_i, the kernel-interpolated
    // g/K (0 where the support holds no soil); g = |g|.
    virtual void scaleRates(const Real* speed, const Real* porosity, const Real* gOverK, Real g, Real* rate,
                            std::size_t count) const = 0;
    // beta / (n g/K) at one particle (checks, reports).
    virtual Real factor(Real speed, Real porosity, Real gOverK, Real g) const = 0;
    // true: beta = n g/K at any speed (the solver skips the call and the work arrays).
    virtual bool linear() const { return false; }
    virtual std::string describe() const = 0;
};

// Constructor argument: the `drag` sub-dictionary (the law checks its keywords).
using DragLawSelection = RunTimeSelection<DragLaw, const Dictionary&>;
extern template class RunTimeSelection<DragLaw, const Dictionary&>;

// Law provides `Real factorOf(Real speed, Real n, Real gOverK, Real g) const`,
// beta / (n g/K); keep it finite and > 0 (gOverK may be 0: free liquid).
template <class Law>
class DragLawOf : public DragLaw {
public:
    void scaleRates(const Real* speed, const Real* porosity, const Real* gOverK, Real g, Real* rate,
                    std::size_t count) const final {
        const Law& law = static_cast<const Law&>(*this);
        for (std::size_t i = 0; i < count; ++i) rate[i] *= law.factorOf(speed[i], porosity[i], gOverK[i], g);
    }
    Real factor(Real speed, Real porosity, Real gOverK, Real g) const final {
        return static_cast<const Law&>(*this).factorOf(speed, porosity, gOverK, g);
    }
};

}  // namespace sph
