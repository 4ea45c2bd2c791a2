#pragma once
// constant/soilProperties: how the soil skeleton moves (issue 13).
//   skeleton  fixed;          the paper's still skeleton (default): nothing integrated
//   skeleton  elastoplastic;  a moving soil with its own momentum and stress
// The moving soil needs `constitutiveLaw { type DruckerPrager; ... }` and takes
// its numerics from an optional `mobileSoil { }` (SkeletonProperties::read).
#include "sph/core/Types.hpp"
#include "sph/soil/ConstitutiveLaw.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>

namespace sph {

class Dictionary;

// How the soil meets a wall (SoilWallState.hpp, SkeletonLoops.hpp): rough
// (noSlip), smooth (freeSlip), or Coulomb friction at the angle delta.
enum class SoilWallSlip { noSlip, freeSlip, Coulomb };

struct SkeletonProperties {
    bool mobile = false;  // skeleton elastoplastic
    std::shared_ptr<const ConstitutiveLaw> law;

    // Monaghan's artificial viscosity on the soil's P-wave speed (Bui et al. 2008: alpha 0.1, beta 0).
    Real alpha = 0.1, beta = 0;
    // Gray, Monaghan & Swift (2001) artificial stress against the tensile
    // instability: epsilon times each tensile principal stress, weighted by
    // (W(r)/W(dp))^exponent.
    Real artificialStress = 0.5, stressExponent = 2.55;
    // Viscous damping dv/dt = ... - damping v [1/s] (Bui & Nguyen 2017) for a
    // quasi-static state; 0 (default) for a dynamic run.
    Real damping = 0;
    // A particle spread beyond this many times its filled volume (m/dp^D) is a
    // spray: it keeps that density and carries no stress (GranularModel).
    Real maxDilation = 2;
    SoilWallSlip wallSlip = SoilWallSlip::noSlip;
    Real wallFriction = 0;  // delta [degrees] of a Coulomb wall
    // Closer than wallContact dp to a wall particle, the soil is pushed back
    // with its own P-wave stiffness over the overlap (0: off). The rest spacing
    // is 1 dp, so a still layer is not touched.
    Real wallContact = 0.75;
    // Start from the geostatic state sigma_v = -rho g depth, sigma_h = K0 sigma_v
    // (K0 of the law unless given), returned onto the yield surface.
    bool geostatic = true;
    // ... or, under water, the undrained share of it (UndrainedStart.hpp):
    // the skeleton (1 - B) of the geostatic effective stress, the pore water
    // the rest as an excess pressure.
    bool undrained = false;
    Real K0 = -1;  // < 0: the law's own (nu/(1 - nu) for an elastic soil)
    // The pore pressure's force on the soil (CouplingLoops.hpp): interpolated
    // (default: the liquid keeps n_i of its pressure force; about 1 % of an
    // undrained load is lost), or conservative (the liquid keeps n_i and the
    // soil takes all the rest, so the two phases' pressure forces add to the
    // whole; the soil's buoyancy is off by +-3 % in the rows at a wall).
    bool conservativePoreForce = false;
    // A uniform load q [Pa] on the soil's surface as it is at the start
    // (Surcharge.hpp; 0: none), on at once or raised over the first
    // surchargeRamp seconds (from t = 0, so a restart needs no record).
    Real surcharge = 0, surchargeRamp = 0;
    // The share of q acting at time t: half a cosine over the ramp, so the
    // load's rate starts and ends at zero (a linear ramp's kinks left the
    // consolidation layer ringing by up to 17 % of q, by how many of its
    // periods the ramp spanned).
    Real surchargeFactor(Real t) const {
        if (!(surchargeRamp > 0)) return 1;
        const Real s = std::clamp(t / surchargeRamp, Real(0), Real(1));
        return Real(0.5) * (1 - std::cos(Real(M_PI) * s));
    }

    static SkeletonProperties read(const Dictionary& soilProperties);
    std::string summary() const;
};

}  // namespace sph
