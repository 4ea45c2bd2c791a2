#pragma once
// system/sphSolution (optional, like OpenFOAM's fvSolution): the linear solver
// of the pressure-implicit seepage path (seepageSph) and its free-water limits.
#include "sph/core/Types.hpp"

#include <string>

namespace sph {

class Dictionary;

struct SeepageControls {
    // head { preconditioner ...; tolerance ...; maxIter ...; }: conjugate gradient on the head.
    std::string preconditioner = "incompleteCholesky";  // incompleteCholesky | diagonal
    Real tolerance = 1e-10;  // |b - A H| / |b| at convergence
    int maxIter = 5000;
    // freeWater { conductivityRatio ...; surfaceThreshold ...; }
    // Free water (no soil in the support) is Darcy flow with this many times
    // the largest soil conductivity: a head loss across it of 1/ratio of the
    // soil's (docs/theory.md, "Seepage without sound waves").
    Real conductivityRatio = 1e4;
    // A liquid particle whose kernel sum of bulk volumes (walls counted as
    // filled) falls below this is on the free surface: p = 0 there. On a
    // lattice (Wendland C2, h 1.5 dp) the top row sums to 0.75, the next to 0.99.
    Real surfaceThreshold = 0.85;
    // The ponds are reservoirs held at their level (JIS A 1218's constant-head
    // test): their water stays put, and the flow is steady from the start.
    bool constantLevel = false;

    static SeepageControls read(const Dictionary& d);
    // Defaults when the case has no system/sphSolution.
    static SeepageControls readCase(const std::string& caseDir);
    std::string summary() const;
};

}  // namespace sph
