#pragma once
// Partly saturated soil (MODEL.md §5-§6): the normalised water content, and
// the laws of phase (relative) permeability (modification 3) and suction
// (modification 4), selected by name (PermeabilityLaw.hpp, SuctionLaw.hpp).
#include "sph/core/Types.hpp"
#include "sph/soil/PermeabilityLaw.hpp"
#include "sph/soil/SuctionLaw.hpp"

#include <memory>
#include <string>

namespace sph {

class Dictionary;

// Theta = (theta - thetaR)/(thetaS - thetaR), clamped to [0, 1].
struct WaterRetention {
    Real thetaR = 0;
    Real thetaS = 1;
    Real normalised(Real theta) const;
};

struct UnsaturatedSoil {
    WaterRetention retention;
    // Never null after read(): absolute and none unless the case names a law.
    std::shared_ptr<const PermeabilityLaw> permeability;
    std::shared_ptr<const SuctionLaw> suction;
    // Partly saturated soil is modelled (water content per particle, the EOS in
    // the soil from it) when the case gives waterContent { thetaR; thetaS; }:
    // required by phase permeability and suction, and also allowed without them
    // so that the four variants of an absorption test share one model.
    bool active() const { return retentionGiven; }
    bool retentionGiven = false;
    // liquidDensity summation: the liquid's bulk density in the soil is rho0 theta
    // (saturated seepage, e.g. the falling-head test); continuity (default) keeps
    // the continuity density for the volumes (wetting fronts in dry soil).
    bool summationDensity = false;
    bool reducesFlow() const { return permeability && permeability->reducesFlow(); }
    bool suctionActs() const { return suction && suction->acts(); }
    bool modelsOn() const { return reducesFlow() || suctionActs(); }

    // Reads 'permeability', 'suction' and 'waterContent' of constant/soilProperties.
    static UnsaturatedSoil read(const Dictionary& soilProperties);
    std::string summary() const;
};

}  // namespace sph
