#include "sph/geometry/SoilSpec.hpp"

#include "sph/dictionary/Dictionary.hpp"

#include <sstream>

namespace sph {

const std::vector<std::string>& soilKeys() {
    static const std::vector<std::string> keys{"porosity", "soilDensity", "hydraulicConductivity",
                                               "intrinsicPermeability"};
    return keys;
}

SoilSpec readSoilSpec(const Dictionary& r) {
    SoilSpec s;
    // getInRange is inclusive; the ends are no soil (n = 1) or no pores (n = 0).
    s.porosity = r.getInRange("porosity", 0, 1);
    if (s.porosity == 0 || s.porosity == 1)
        r.fail("porosity", "must lie strictly between 0 and 1 (pore volume / bulk volume): n = 0 leaves no room "
                           "for water, n = 1 leaves no soil");
    s.soilDensity = r.getPositive("soilDensity");
    const bool hasK = r.found("hydraulicConductivity"), hasKappa = r.found("intrinsicPermeability");
    if (hasK == hasKappa)
        r.fail(hasK ? "intrinsicPermeability" : "porosity",
               "give exactly one of 'hydraulicConductivity' (K, m/s) or 'intrinsicPermeability' (kappa, m^2)");
    if (hasK) s.conductivity = r.getPositive("hydraulicConductivity");
    else s.permeability = r.getPositive("intrinsicPermeability");
    return s;
}

std::string describe(const PermeabilityConversion& c) {
    std::ostringstream o;
    o << "kappa = " << c.kappa << " m^2 -> K = " << c.conductivity() << " m/s (rho0 " << c.rho0 << " kg/m^3, g "
      << c.g << " m/s^2, mu " << c.mu << " Pa s)";
    return o.str();
}

}  // namespace sph
