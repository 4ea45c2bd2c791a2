#pragma once
// Turns a FillSpec into particles: each region in order puts particles on the
// shared lattice; where it meets earlier particles it replaces them, or with
// `keep yes` leaves them and fills only the free points. Liquid and solid share
// space (mixture theory, MODEL.md §1): a region replaces earlier particles of its
// own phase, and wall replaces both (and is replaced by both), but liquid and
// solid at one lattice point coexist. A liquid particle on a point that holds
// soil of porosity n gets the bulk density n rho_free (rho0 or the hydrostatic
// value) and the free water's pressure, whatever the order of the regions.
#include "sph/geometry/FillSpec.hpp"
#include "sph/geometry/SoilSpec.hpp"
#include "sph/liquid/EquationOfState.hpp"
#include "sph/particles/ParticleSet.hpp"

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace sph {

template <int D>
struct FillEnvironment {
    std::string caseDir = ".";    // STL file names are relative to it
    std::shared_ptr<const EquationOfState> eos;  // constant/liquidProperties: needed by liquid and wall regions
    std::optional<Real> mu;       // constant/liquidProperties: needed by a soil given by intrinsicPermeability
    std::optional<Vec<D>> g;      // constant/g: needed by hydrostatic regions and by intrinsicPermeability
};

struct RegionReport {
    std::string name;
    std::string shape;
    Phase phase = Phase::liquid;
    FillMode mode = FillMode::fill;
    std::size_t placed = 0;    // particles the region put down
    std::size_t replaced = 0;  // earlier particles it removed
    std::size_t final = 0;     // of its particles, those no later region removed
    std::size_t inSoil = 0;    // liquid: of the final ones, those in soil
    Real jitter = 0;           // the region's jitter, a fraction of dp
    std::size_t spreadFrom = 0, spreadTo = 0;  // liquid with poreWater spread: lattice points -> particles
    std::optional<PermeabilityConversion> conversion = std::nullopt;  // solid given by intrinsicPermeability
};

template <int D>
struct FillResult {
    Particles<D> particles;            // ids 0..N-1: liquid, then solid, then wall
    std::vector<RegionReport> regions;  // in fillDict order
};

// Throws InputError (naming the fillDict line) for bad regions, including one
// that holds no lattice point.
template <int D>
FillResult<D> fillRegions(const FillSpec& spec, const FillEnvironment<D>& env);

}  // namespace sph
