#pragma once
// A solid (soil) region's physical inputs, MODEL.md §1 and §5: porosity n, soil
// particle density rho_s, and the permeability as hydraulic conductivity K [m/s]
// or intrinsic permeability kappa [m^2]. The filler turns them into the dry
// density rho_d = rho_s (1 - n) and the per-particle fields the soil models read.
#include "sph/core/Types.hpp"

#include <string>
#include <vector>

namespace sph {

class Dictionary;

// Names of the solid particles' extra fields; the solver reads them by name.
namespace soilField {
inline constexpr const char* porosity = "porosity";          // n [-]
inline constexpr const char* soilDensity = "soilDensity";    // rho_s [kg/m^3]
inline constexpr const char* conductivity = "conductivity";  // K [m/s]
}  // namespace soilField

struct SoilSpec {
    Real porosity = 0;      // n, in (0, 1)
    Real soilDensity = 0;   // rho_s
    Real conductivity = 0;  // K as given; 0 when kappa was given (converted by the filler)
    Real permeability = 0;  // kappa as given; 0 when K was given

    bool fromPermeability() const { return permeability > 0; }
    Real dryDensity() const { return soilDensity * (1 - porosity); }
};

// The keys a solid region takes (and others must not).
const std::vector<std::string>& soilKeys();

// porosity, soilDensity and exactly one of hydraulicConductivity / intrinsicPermeability.
SoilSpec readSoilSpec(const Dictionary& region);

// K = kappa rho0 |g| / mu, with the liquid's rho0 and mu and the case's gravity.
struct PermeabilityConversion {
    Real kappa = 0, rho0 = 0, g = 0, mu = 0;
    Real conductivity() const { return kappa * rho0 * g / mu; }
};

// "kappa = ... m^2 -> K = ... m/s (rho0 ..., g ..., mu ...)", for the sphFill log.
std::string describe(const PermeabilityConversion& c);

}  // namespace sph
