#pragma once
// Turns a FillSpec into particles: each region in order puts particles on the
// shared lattice; where it meets earlier particles it replaces them, or with
// `keep yes` leaves them and fills only the free points.
#include "sph/geometry/FillSpec.hpp"
#include "sph/liquid/TaitEOS.hpp"
#include "sph/particles/ParticleSet.hpp"

#include <optional>
#include <string>
#include <vector>

namespace sph {

template <int D>
struct FillEnvironment {
    std::string caseDir = ".";    // STL file names are relative to it
    std::optional<TaitEOS> eos;   // constant/liquidProperties: needed by liquid and wall regions
    std::optional<Vec<D>> g;      // constant/g: needed by hydrostatic regions
};

struct RegionReport {
    std::string name;
    std::string shape;
    Phase phase = Phase::liquid;
    FillMode mode = FillMode::fill;
    std::size_t placed = 0;    // particles the region put down
    std::size_t replaced = 0;  // earlier particles it removed
    std::size_t final = 0;     // of its particles, those no later region removed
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
