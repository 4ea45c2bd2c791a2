#pragma once
// Basic types shared by the whole library.
#include <Eigen/Core>
#include <cstdint>
#include <string>

namespace sph {

// One alias so a later precision study (issue 5) changes one line.
using Real = double;

template <int D>
using Vec = Eigen::Matrix<Real, D, 1>;

using Label = std::int64_t;

// Phases are data: a particle set carries its phase, models pick sets by phase.
enum class Phase : std::uint8_t { liquid = 0, solid = 1, wall = 2 };

inline const char* phaseName(Phase p) {
    switch (p) {
        case Phase::liquid: return "liquid";
        case Phase::solid: return "solid";
        case Phase::wall: return "wall";
    }
    return "unknown";
}

}  // namespace sph
