#pragma once
// mixingIndex: how evenly a liquid agent is spread through the soil (or the
// liquid), over a grid of cells in a box (issue 14):
//     mixing { type mixingIndex; field agent; min (0 0); max (0.5 0.3); cells (10 6);
//              cellsWith soil; measure liquidFraction; writeInterval 0.1; }
// field: a liquid particle field, 1 for the agent and 0 for the rest (fillDict
// fields { agent 1; } and { agent 0; }); it moves with the particles.
// cellsWith soil (default when the case has soil) | liquid: the cells counted.
// measure liquidFraction (default: sum a m / sum m of the cell's liquid) |
// bulkVolume (the agent's volume at rho0 per cell volume): the value whose
// coefficient of variation is written. Lacey's index is always that of the
// agent fraction (MixingStatistics.hpp).
// Columns: time cells mean variance CV agentFraction laceyIndex.
#include "sph/functionObjects/FunctionObject.hpp"
#include "sph/functionObjects/types/SampleBox.hpp"

#include <array>

namespace sph::fo {

template <int D>
class MixingIndex : public FunctionObject<D> {
public:
    static constexpr const char* typeName = "mixingIndex";
    MixingIndex(const std::string& name, const Dictionary& dict, const std::string& caseDir, const std::string& startTimeName);
    void execute(const SampleContext<D>& ctx, double t) override;

private:
    std::string field_, where_;
    SampleBox<D> box_;
    std::array<int, D> cells_{};
    enum class CellsWith { automatic, soil, liquid } with_ = CellsWith::automatic;
    bool bulkVolume_ = false;
};

}  // namespace sph::fo
