#include "sph/soil/SkeletonProperties.hpp"

#include "sph/dictionary/Dictionary.hpp"
#include "sph/soil/ReadLaw.hpp"

#include <sstream>

namespace sph {

SkeletonProperties SkeletonProperties::read(const Dictionary& d) {
    SkeletonProperties s;
    s.mobile = d.getWordOrDefault("skeleton", {"fixed", "elastoplastic"}, "fixed") == "elastoplastic";
    if (!s.mobile) {
        for (const char* k : {"constitutiveLaw", "mobileSoil"})
            if (d.found(k)) d.fail(k, "applies to a moving soil only: add 'skeleton elastoplastic;' or remove the entry");
        return s;
    }
    if (!d.found("constitutiveLaw"))
        d.fail("skeleton", "skeleton elastoplastic needs constitutiveLaw { type DruckerPrager; E ...; nu ...; phi ...; c ...; }");
    s.law = readLaw<ConstitutiveLaw>(d, "constitutiveLaw", "DruckerPrager");
    if (const Dictionary* m = d.subDictPtr("mobileSoil")) {
        m->checkKeys({"alpha", "beta", "artificialStress", "stressExponent", "damping", "maxDilation", "wall", "delta",
                      "wallContact", "initialStress", "K0", "surcharge", "surchargeRamp", "poreForce"});
        if (m->found("alpha")) s.alpha = m->getInRange("alpha", 0, 10);
        if (m->found("beta")) s.beta = m->getInRange("beta", 0, 10);
        if (m->found("artificialStress")) s.artificialStress = m->getInRange("artificialStress", 0, 1);
        if (m->found("stressExponent")) s.stressExponent = m->getInRange("stressExponent", 1, 10);
        if (m->found("damping")) s.damping = m->getInRange("damping", 0, 1e6);
        if (m->found("maxDilation")) s.maxDilation = m->getInRange("maxDilation", 1.01, 100);
        const std::string wall = m->getWordOrDefault("wall", {"noSlip", "freeSlip", "Coulomb"}, "noSlip");
        s.wallSlip = wall == "noSlip" ? SoilWallSlip::noSlip : wall == "freeSlip" ? SoilWallSlip::freeSlip : SoilWallSlip::Coulomb;
        if (s.wallSlip == SoilWallSlip::Coulomb) {
            if (!m->found("delta")) m->fail("wall", "wall Coulomb needs the wall friction angle: delta 20; (degrees, 0 to 89)");
            s.wallFriction = m->getInRange("delta", 0, 89);
        } else if (m->found("delta")) {
            m->fail("delta", "delta is the friction angle of 'wall Coulomb;' (wall is " + wall + ")");
        }
        if (m->found("wallContact")) s.wallContact = m->getInRange("wallContact", 0, 0.95);
        const std::string start = m->getWordOrDefault("initialStress", {"geostatic", "zero", "undrained"}, "geostatic");
        s.geostatic = start != "zero";
        s.undrained = start == "undrained";
        if (m->found("K0")) {
            if (!s.geostatic) m->fail("K0", "K0 sets the geostatic start: it needs initialStress geostatic (or undrained)");
            s.K0 = m->getInRange("K0", 0, 3);
        }
        s.conservativePoreForce = m->getWordOrDefault("poreForce", {"interpolated", "conservative"}, "interpolated") == "conservative";
        if (m->found("surcharge")) s.surcharge = m->getInRange("surcharge", 0, 1e9);
        if (m->found("surchargeRamp")) {
            if (!(s.surcharge > 0)) m->fail("surchargeRamp", "surchargeRamp is the rise time of 'surcharge q;' (q in Pa), which is not set");
            s.surchargeRamp = m->getInRange("surchargeRamp", 0, 1e6);
        }
    } else if (d.found("mobileSoil")) {
        d.fail("mobileSoil", "expected a sub-dictionary { alpha 0.1; artificialStress 0.5; wall noSlip; }");
    }
    return s;
}

std::string SkeletonProperties::summary() const {
    if (!mobile) return "skeleton fixed (not integrated)";
    std::ostringstream o;
    o << "skeleton elastoplastic: " << law->describe() << "; artificial viscosity alpha " << alpha << ", beta " << beta
      << "; artificial stress " << artificialStress << " (exponent " << stressExponent << ")";
    if (damping > 0) o << "; damping " << damping << " 1/s";
    o << "; spray beyond " << maxDilation << " times the filled volume";
    o << "; walls " << (wallSlip == SoilWallSlip::noSlip ? "noSlip" : wallSlip == SoilWallSlip::freeSlip ? "freeSlip" : "Coulomb");
    if (wallSlip == SoilWallSlip::Coulomb) o << " (delta " << wallFriction << " deg)";
    if (wallContact > 0) o << ", contact within " << wallContact << " dp";
    else o << ", no contact push";
    o << "; initial stress " << (undrained ? "undrained (the skeleton's share 1 - B of the geostatic)" : geostatic ? "geostatic" : "zero");
    if (geostatic) o << " (K0 " << (K0 >= 0 ? K0 : law->restLateralRatio()) << ")";
    o << "; pore force " << (conservativePoreForce ? "conservative" : "interpolated");
    if (surcharge > 0) {
        o << "; surcharge " << surcharge << " Pa on the surface";
        if (surchargeRamp > 0) o << " (ramped up over " << surchargeRamp << " s)";
    }
    return o.str();
}

}  // namespace sph
