#pragma once
// waterLevel: the water level in a standpipe or tube, from the volume of water
// in it, as read off a graduated standpipe (falling-head test, check C3):
//     standpipe { type waterLevel; min (0 0.1); max (0.01 0.5); up y; }
// level = min.up + (sum over liquid particles of s_j m_j/rho0) / A, with A the
// box's cross-section normal to `up` (2D: its width) and s_j the share of the
// particle's slab (x +- dp/2 along up) inside the box. Volume-based, so it
// moves smoothly as water drains, not in dp steps as the top particle does, nor
// as a row of particles crosses the box's lower face. The
// box should cover the water column only (not the soil below it) and reach above
// the highest level. up: default the axis gravity acts along (y in 2D, z in 3D
// when g is zero); the level is measured along +up.
// Columns: time level.
#include "sph/functionObjects/types/TubeMeasure.hpp"

namespace sph::fo {

template <int D>
class WaterLevel : public TubeMeasure<D> {
public:
    static constexpr const char* typeName = "waterLevel";
    WaterLevel(const std::string& name, const Dictionary& dict, const std::string& caseDir,
               const std::string& startTimeName);
    void execute(const SampleContext<D>& ctx, double t) override;

    // The level (also used by the tests).
    Real level(const SampleContext<D>& ctx) const;
};

}  // namespace sph::fo
