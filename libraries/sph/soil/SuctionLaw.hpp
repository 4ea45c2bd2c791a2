#pragma once
// Suction, modification 4: the tension S(n, Theta) of the water in partly
// saturated soil (the liquid's pressure is p_EOS - S), and S at Theta = 0, the
// dry soil's pull at a wetting front. A law is a registered type in its own
// file under suctionLaws/ (or a plugin library), selected by
// `suction { type <name>; ... }` in constant/soilProperties.
//
// Called once per loop over the particles (each thread passes its share, as
// for PermeabilityLaw), never per particle: a law derives from
// SuctionLawOf<Law>, whose loop inlines Law::suctionOf.
#include "sph/core/RunTimeSelection.hpp"
#include "sph/core/Types.hpp"

#include <cstddef>
#include <string>

namespace sph {

class Dictionary;

class SuctionLaw {
public:
    virtual ~SuctionLaw() = default;
    // S[i] = S(n[i], Theta[i]) and dryPull[i] = S(n[i], 0) for i < count (one
    // thread's share); rhoG = rho_L |g|. n is the soil's own porosity (1 in free
    // liquid, where S must be 0).
    virtual void suctions(Real rhoG, const Real* n, const Real* Theta, Real* S, Real* dryPull, std::size_t count) const = 0;
    virtual Real suction(Real rhoG, Real n, Real Theta) const = 0;  // one value (checks, reports)
    // false: S = 0 everywhere (the solver skips the loop and the dry-soil pull).
    virtual bool acts() const { return true; }
    virtual std::string describe() const = 0;
};

// Constructor argument: the `suction` sub-dictionary (the law checks its keywords).
using SuctionLawSelection = RunTimeSelection<SuctionLaw, const Dictionary&>;
extern template class RunTimeSelection<SuctionLaw, const Dictionary&>;

// Law provides `Real suctionOf(Real rhoG, Real n, Real Theta) const`.
template <class Law>
class SuctionLawOf : public SuctionLaw {
public:
    void suctions(Real rhoG, const Real* n, const Real* Theta, Real* S, Real* dryPull, std::size_t count) const final {
        const Law& law = static_cast<const Law&>(*this);
        for (std::size_t i = 0; i < count; ++i) {
            S[i] = law.suctionOf(rhoG, n[i], Theta[i]);
            dryPull[i] = law.suctionOf(rhoG, n[i], 0);
        }
    }
    Real suction(Real rhoG, Real n, Real Theta) const final { return static_cast<const Law&>(*this).suctionOf(rhoG, n, Theta); }
};

}  // namespace sph
