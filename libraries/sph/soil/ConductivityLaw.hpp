#pragma once
// Hydraulic conductivity against porosity (issue 13): the soil's K where its
// porosity moves. A law is a registered type in its own file under
// conductivityLaws/ (or a plugin library), selected by
// `conductivity { type <name>; ... }` in constant/soilProperties; without it
// each soil particle keeps the hydraulicConductivity it was filled with.
//
// The solver calls a law once per loop over the soil particles (the drag's
// g/K, every step for a moving soil, once for a fixed one), never per pair.
#include "sph/core/RunTimeSelection.hpp"
#include "sph/core/Types.hpp"

#include <cstddef>
#include <string>

namespace sph {

class Dictionary;

class ConductivityLaw {
public:
    virtual ~ConductivityLaw() = default;
    // K[i] from the porosity n[i] and the filled conductivity Kfill[i], i < count.
    virtual void conductivities(const Real* n, const Real* Kfill, Real* K, std::size_t count) const = 0;
    virtual std::string describe() const = 0;
};

using ConductivityLawSelection = RunTimeSelection<ConductivityLaw, const Dictionary&>;
extern template class RunTimeSelection<ConductivityLaw, const Dictionary&>;

}  // namespace sph
