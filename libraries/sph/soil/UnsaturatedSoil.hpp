#pragma once
// Partly saturated soil (MODEL.md §5-§6): the normalised water content, the
// phase (relative) permeability of modification 3 and the suction of
// modification 4. Pure laws; the pair loops that use them are in SoilLoops.hpp.
#include "sph/core/Types.hpp"

#include <string>

namespace sph {

class Dictionary;

// Theta = (theta - thetaR)/(thetaS - thetaR), clamped to [0, 1].
struct WaterRetention {
    Real thetaR = 0;
    Real thetaS = 1;
    Real normalised(Real theta) const;
};

// absolute: k = k_s. vanGenuchtenMualem: k = k_s Theta^xi [1 - (1 - Theta^(1/m))^m]^2,
// m = 1 - 1/psi. k_r is floored at minRelative only to keep the drag rate
// finite: the drag is integrated exactly, so any rate is stable.
struct PhasePermeability {
    enum class Type { absolute, vanGenuchtenMualem };
    Type type = Type::absolute;
    Real psi = 2.68;  // van Genuchten n
    Real xi = 0.5;    // Mualem pore connectivity l
    Real minRelative = 1e-9;
    Real relative(Real Theta) const;  // k/k_s
};

// none, or Hazen: S = rho_L g h_c (1 - Theta), h_c = (C/D10)(1 - n)/n.
struct Suction {
    enum class Type { none, Hazen };
    Type type = Type::none;
    Real C = 1.5e-5;    // m^2
    Real D10 = 3.84e-5; // m
    Real capillaryHeight(Real n) const;  // h_c [m]; 0 in free liquid (n = 1)
    Real suction(Real rhoL, Real g, Real n, Real Theta) const { return rhoL * g * capillaryHeight(n) * (1 - Theta); }
};

struct UnsaturatedSoil {
    WaterRetention retention;
    PhasePermeability permeability;
    Suction suction;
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
    bool modelsOn() const { return permeability.type != PhasePermeability::Type::absolute || suction.type != Suction::Type::none; }

    // Reads 'permeability', 'suction' and 'waterContent' of constant/soilProperties.
    static UnsaturatedSoil read(const Dictionary& soilProperties);
    std::string summary() const;
};

}  // namespace sph
