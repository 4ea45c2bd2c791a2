#pragma once
// Phase (relative) permeability, modification 3: k_r(Theta) = k/k_s divides the
// seepage drag rate of partly saturated soil. A law is a registered type in its
// own file under permeabilityLaws/ (or a plugin library), selected by
// `permeability { type <name>; ... }` in constant/soilProperties.
//
// The solver calls a law once per loop over the particles, never per particle:
// inside its own parallel region each thread passes its share of the particles
// to divideRates (no OpenMP in the law, and no extra parallel region, whose
// start costs ~3 us a step: +7 % on a 150-particle case). A law derives from
// PermeabilityLawOf<Law>, whose loop inlines Law::relativeOf, so a plugin law
// costs what a built-in does.
#include "sph/core/RunTimeSelection.hpp"
#include "sph/core/Types.hpp"

#include <cstddef>
#include <string>

namespace sph {

class Dictionary;

class PermeabilityLaw {
public:
    virtual ~PermeabilityLaw() = default;
    // rate[i] /= k_r(Theta[i]) for i < n (one thread's share of the particles).
    virtual void divideRates(const Real* Theta, Real* rate, std::size_t n) const = 0;
    virtual Real relative(Real Theta) const = 0;  // k_r of one Theta (checks, reports)
    // false: k_r = 1 everywhere (the solver skips the loop).
    virtual bool reducesFlow() const { return true; }
    virtual std::string describe() const = 0;
};

// Constructor argument: the `permeability` sub-dictionary (the law checks its keywords).
using PermeabilityLawSelection = RunTimeSelection<PermeabilityLaw, const Dictionary&>;
extern template class RunTimeSelection<PermeabilityLaw, const Dictionary&>;

// Law provides `Real relativeOf(Real Theta) const`; keep it > 0 (the drag rate
// is divided by it).
template <class Law>
class PermeabilityLawOf : public PermeabilityLaw {
public:
    void divideRates(const Real* Theta, Real* rate, std::size_t n) const final {
        const Law& law = static_cast<const Law&>(*this);
        for (std::size_t i = 0; i < n; ++i) rate[i] /= law.relativeOf(Theta[i]);
    }
    Real relative(Real Theta) const final { return static_cast<const Law&>(*this).relativeOf(Theta); }
};

}  // namespace sph
