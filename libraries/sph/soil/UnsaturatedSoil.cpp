#include "sph/soil/UnsaturatedSoil.hpp"

#include "sph/dictionary/Dictionary.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace sph {

Real WaterRetention::normalised(Real theta) const {
    return std::clamp((theta - thetaR) / (thetaS - thetaR), Real(0), Real(1));
}

Real PhasePermeability::relative(Real Theta) const {
    if (type == Type::absolute) return 1;
    const Real m = 1 - 1 / psi;
    const Real inner = 1 - std::pow(1 - std::pow(Theta, 1 / m), m);
    return std::max(minRelative, std::pow(Theta, xi) * inner * inner);
}

Real Suction::capillaryHeight(Real n) const {
    if (type == Type::none || n >= 1) return 0;
    return C / D10 * (1 - n) / n;
}

UnsaturatedSoil UnsaturatedSoil::read(const Dictionary& d) {
    UnsaturatedSoil u;
    if (const Dictionary* p = d.subDictPtr("permeability")) {
        // The coefficients may stay in the file when the type is switched off.
        p->checkKeys({"type", "psi", "xi", "minRelative"});
        const std::string type = p->getWord("type", {"absolute", "vanGenuchtenMualem"});
        if (type == "vanGenuchtenMualem") {
            u.permeability.type = PhasePermeability::Type::vanGenuchtenMualem;
            u.permeability.psi = p->getInRange("psi", 1.0001, 20);
            u.permeability.xi = p->getInRange("xi", -5, 5);
            if (p->found("minRelative")) u.permeability.minRelative = p->getInRange("minRelative", 1e-15, 0.1);
        }
    } else if (d.found("permeability")) {
        d.fail("permeability", "expected a sub-dictionary { type absolute|vanGenuchtenMualem; psi 2.68; xi 0.5; }");
    }
    if (const Dictionary* s = d.subDictPtr("suction")) {
        s->checkKeys({"type", "C", "D10"});
        const std::string type = s->getWord("type", {"none", "Hazen"});
        if (type == "Hazen") {
            u.suction.type = Suction::Type::Hazen;
            u.suction.C = s->getPositive("C");
            u.suction.D10 = s->getPositive("D10");
        }
    } else if (d.found("suction")) {
        d.fail("suction", "expected a sub-dictionary { type none|Hazen; C 1.5e-5; D10 3.84e-5; }");
    }
    if (d.found("liquidDensity")) {
        u.summationDensity = d.getWord("liquidDensity", {"continuity", "summation"}) == "summation";
        if (u.summationDensity && !d.found("waterContent"))
            d.fail("liquidDensity", "liquidDensity summation uses the water content: add waterContent { thetaR 0; thetaS <n>; }");
    }
    // Theta needs the residual and saturated water contents, which belong to the soil: no default.
    if (const Dictionary* w = d.subDictPtr("waterContent")) {
        w->checkKeys({"thetaR", "thetaS"});
        u.retentionGiven = true;
        u.retention.thetaR = w->getInRange("thetaR", 0, 0.99);
        u.retention.thetaS = w->getInRange("thetaS", 0.01, 1);
        if (u.retention.thetaS <= u.retention.thetaR)
            w->fail("thetaS", "thetaS must be larger than thetaR (" + std::to_string(u.retention.thetaR) + ")");
    } else if (d.found("waterContent")) {
        d.fail("waterContent", "expected a sub-dictionary { thetaR 0.045; thetaS 0.43; }");
    } else if (u.modelsOn()) {
        d.fail(d.found("suction") ? "suction" : "permeability",
               "phase permeability and suction need the normalised water content: add waterContent { thetaR 0.045; thetaS 0.43; }");
    }
    return u;
}

std::string UnsaturatedSoil::summary() const {
    std::ostringstream o;
    o << "permeability " << (permeability.type == PhasePermeability::Type::absolute ? "absolute" : "van Genuchten-Mualem (psi " + std::to_string(permeability.psi) + ", xi " + std::to_string(permeability.xi) + ")")
      << ", suction " << (suction.type == Suction::Type::none ? "none" : "Hazen (C " + std::to_string(suction.C) + " m^2, D10 " + std::to_string(suction.D10) + " m)");
    if (active()) o << ", partly saturated soil (EOS from the water content" << (summationDensity ? ", bulk density by summation" : "") << "), Theta = (theta - " << retention.thetaR << ")/(" << retention.thetaS << " - " << retention.thetaR << ")";
    return o.str();
}

}  // namespace sph
