#include "sph/soil/UnsaturatedSoil.hpp"

#include "sph/dictionary/Dictionary.hpp"
#include "sph/soil/ReadLaw.hpp"

#include <algorithm>
#include <sstream>

namespace sph {

Real WaterRetention::normalised(Real theta) const {
    return std::clamp((theta - thetaR) / (thetaS - thetaR), Real(0), Real(1));
}

UnsaturatedSoil UnsaturatedSoil::read(const Dictionary& d) {
    UnsaturatedSoil u;
    u.permeability = readLaw<PermeabilityLaw>(d, "permeability", "absolute");
    u.suction = readLaw<SuctionLaw>(d, "suction", "none");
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
    o << "permeability " << (permeability ? permeability->describe() : "absolute")
      << ", suction " << (suction ? suction->describe() : "none");
    if (active()) o << ", partly saturated soil (EOS from the water content" << (summationDensity ? ", bulk density by summation" : "") << "), Theta = (theta - " << retention.thetaR << ")/(" << retention.thetaS << " - " << retention.thetaR << ")";
    return o.str();
}

}  // namespace sph
