#pragma once
// system/fillDict, read and checked: the lattice spacing, the wall thickness
// and the ordered regions. Shape parameters stay in each region's dictionary
// (read by makeShape once the dimension is known).
#include "sph/core/Types.hpp"
#include "sph/dictionary/Dictionary.hpp"
#include "sph/geometry/SoilSpec.hpp"
#include "sph/solver/Schemes.hpp"

#include <string>
#include <utility>
#include <vector>

namespace sph {

enum class FillMode { fill, wallLayers };

struct RegionSpec {
    std::string name;
    Dictionary dict;                 // the region's entries, for shapes and file:line errors
    std::string shape;
    Phase phase = Phase::liquid;
    FillMode mode = FillMode::fill;
    bool keep = false;               // yield to earlier regions instead of replacing their particles
    bool hydrostatic = false;        // liquid only: start at rest under gravity
    // liquid only, where it shares points with soil: lattice (light particles on
    // the soil's points, mass n rho dp^D) or spread (particles of the free water's
    // mass rho dp^D on a lattice stretched by n^(-1/D), as water that seeped in)
    bool spreadPoreWater = false;
    // spread only: the stretched lattice's spacing is capped at this many dp, and
    // below n = maxPoreSpacing^-D its particles are lighter (mass n rho spacing^D).
    // A coarser pore lattice lets the free water sink into its gaps (issue 12).
    // Default 2 in 2D, 1.5 in 3D (docs/theory.md: the gaps of a square lattice
    // of pores are deeper than those of a row).
    Real maxPoreSpacing = 2;
    // liquid only, where it shares points with soil: the share of the pores it
    // fills (1: saturated). Below 1 the soil is moist: the pore water is
    // saturation n rho of the region's volume and starts at p = 0, held by suction.
    Real saturation = 1;
    // a random displacement of up to jitter*dp per component (liquid and solid),
    // so that a lattice's perfect symmetry does not persist as an artificial state
    Real jitter = 0;
    unsigned jitterSeed = 1;
    std::vector<double> velocity;    // `dimension` components
    SoilSpec soil;                   // solid only: sets density, mass and the soil fields
    std::vector<std::pair<std::string, Real>> fields;  // extra per-particle scalars (`fields { }`)
};

struct FillSpec {
    int dimension = 2;
    Real dp = 0;
    int wallLayers = 3;
    std::vector<RegionSpec> regions;

    bool needsLiquidProperties() const;  // any liquid or wall region, or a soil given by kappa
    bool needsGravity() const;           // any hydrostatic region, or a soil given by kappa
};

// Enough layers for the kernel support 2h, h = smoothingLength * dp.
int defaultWallLayers(Real smoothingLength);

// `smoothingLength` (system/sphSchemes, h/dp) sets the default wallLayers.
FillSpec readFillSpec(const Dictionary& fillDict, Real smoothingLength = Schemes{}.hCoeff);

}  // namespace sph
