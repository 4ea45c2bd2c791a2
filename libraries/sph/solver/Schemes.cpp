#include "sph/solver/Schemes.hpp"

#include "sph/dictionary/Dictionary.hpp"

#include <sstream>

namespace sph {

Schemes Schemes::read(const Dictionary& d, const std::vector<std::string>& kernelNames) {
    d.checkKeys({"kernel", "smoothingLength", "densityMethod", "densityDiffusion", "viscosity", "wallModel",
                 "integrator", "timeStep", "reorderInterval", "neighbourSkin", "pressureGradient"});
    Schemes s;
    s.kernel = d.getWord("kernel", kernelNames);
    s.hCoeff = d.found("smoothingLength") ? d.getInRange("smoothingLength", 0.5, 4.0) : 1.5;
    s.density = d.getWordOrDefault("densityMethod", {"continuity", "summation"}, "continuity") == "summation"
                    ? DensityMethod::summation : DensityMethod::continuity;
    if (const Dictionary* dd = d.subDictPtr("densityDiffusion")) {
        dd->checkKeys({"type", "delta"});
        const auto t = dd->getWord("type", {"none", "Molteni", "Fourtakas"});
        s.diffusion = t == "none" ? DensityDiffusion::none : t == "Molteni" ? DensityDiffusion::Molteni : DensityDiffusion::Fourtakas;
        s.delta = dd->found("delta") ? dd->getInRange("delta", 0, 1) : 0.1;
    } else if (d.found("densityDiffusion")) {
        d.fail("densityDiffusion", "expected a sub-dictionary { type none|Molteni|Fourtakas; delta 0.1; }");
    }
    if (const Dictionary* vd = d.subDictPtr("viscosity")) {
        vd->checkKeys({"type", "alpha"});
        const auto t = vd->getWord("type", {"laminar", "artificial", "laminarArtificial", "laminarMonaghan"});
        s.viscosity = t == "laminar" ? Viscosity::laminar : t == "artificial" ? Viscosity::artificial
                    : t == "laminarMonaghan" ? Viscosity::laminarMonaghan : Viscosity::laminarArtificial;
        const bool withAlpha = s.viscosity == Viscosity::artificial || s.viscosity == Viscosity::laminarArtificial;
        if (withAlpha) s.alpha = vd->getInRange("alpha", 0, 10);
        else if (vd->found("alpha")) vd->fail("alpha", "is only used with type artificial or laminarArtificial");
    } else if (d.found("viscosity")) {
        d.fail("viscosity", "expected a sub-dictionary { type laminar|artificial|laminarArtificial|laminarMonaghan; alpha 0.02; }");
    }
    s.pressureGradient = d.getWordOrDefault("pressureGradient", {"symmetric", "difference", "volume"}, "default");
    s.wallModel = d.getWordOrDefault("wallModel", {"Adami"}, "Adami");
    s.integrator = d.getWordOrDefault("integrator", {"kickDriftKick"}, "kickDriftKick");
    if (const Dictionary* td = d.subDictPtr("timeStep")) {
        td->checkKeys({"viscousFactor", "forceFactor"});
        if (td->found("viscousFactor")) s.viscousFactor = td->getInRange("viscousFactor", 1e-6, 1);
        if (td->found("forceFactor")) s.forceFactor = td->getInRange("forceFactor", 1e-6, 2);
    }
    s.reorderInterval = d.getOrDefault<int>("reorderInterval", 20);
    if (s.reorderInterval < 0) d.fail("reorderInterval", "must be >= 0 (0 never reorders)");
    // The list is kept while no particle has moved half the skin; 0 rebuilds every step.
    if (d.found("neighbourSkin")) s.neighbourSkin = d.getInRange("neighbourSkin", 0, 1);
    return s;
}

std::string Schemes::summary() const {
    std::ostringstream o;
    const char* dm = density == DensityMethod::summation ? "summation" : "continuity";
    const char* dd = diffusion == DensityDiffusion::none ? "none" : diffusion == DensityDiffusion::Molteni ? "Molteni" : "Fourtakas";
    const char* vi = viscosity == Viscosity::laminar ? "laminar (Morris)" : viscosity == Viscosity::artificial ? "artificial (Monaghan)"
                   : viscosity == Viscosity::laminarMonaghan ? "laminar (Monaghan, central)" : "laminar + artificial";
    o << "kernel " << kernel << ", h = " << hCoeff << " dp, density " << dm;
    if (density == DensityMethod::continuity) o << " + diffusion " << dd << " (delta " << delta << ")";
    o << ", viscosity " << vi;
    if (viscosity == Viscosity::artificial || viscosity == Viscosity::laminarArtificial) o << " alpha " << alpha;
    o << ", walls " << wallModel << ", integrator " << integrator << ", neighbour skin " << neighbourSkin;
    return o.str();
}

}  // namespace sph
