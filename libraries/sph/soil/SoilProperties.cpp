#include "sph/soil/SoilProperties.hpp"

#include "sph/dictionary/Dictionary.hpp"
#include "sph/soil/ReadLaw.hpp"

#include <sstream>

namespace sph {

SoilProperties SoilProperties::read(const Dictionary& d) {
    d.checkKeys({"model", "adaptiveSmoothing", "maxSmoothingRatio", "minPorosity", "permeability", "suction", "waterContent", "liquidDensity", "drag", "conductivity",
                 "skeleton", "constitutiveLaw", "mobileSoil"});  // the last three: SkeletonProperties
    SoilProperties s;
    s.porosityCorrection = d.getWordOrDefault("model", {"improved", "previous"}, "improved") == "improved";
    s.adaptiveSmoothing = d.getOrDefault<bool>("adaptiveSmoothing", true);
    if (d.found("maxSmoothingRatio")) s.maxSmoothingRatio = d.getInRange("maxSmoothingRatio", 1, 10);
    if (d.found("minPorosity")) s.minPorosity = d.getInRange("minPorosity", 1e-4, 0.5);
    s.unsaturated = UnsaturatedSoil::read(d);
    s.drag = readLaw<DragLaw>(d, "drag", "darcy");
    s.conductivity = readLaw<ConductivityLaw>(d, "conductivity", "constant");
    return s;
}

std::string SoilProperties::summary() const {
    std::ostringstream o;
    o << "soil model " << (porosityCorrection ? "improved (porosity-corrected density, eq. 6)" : "previous (no eq. 6)")
      << ", seepage drag " << (drag ? drag->describe() : "Darcy")
      << " with bulk solid volume (eq. 8 compensation), exact implicit integration"
      << ", conductivity " << (conductivity ? conductivity->describe() : "constant (as filled)")
      << ", smoothing length " << (adaptiveSmoothing ? "adaptive" : "fixed")
      << "\n         " << unsaturated.summary();
    return o.str();
}

}  // namespace sph
