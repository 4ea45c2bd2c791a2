#pragma once
// surgeFront: how far the liquid (or a moving soil) has run along a direction
// (dam-break front, Martin & Moyce 1952; a granular collapse's runout):
//     front { type surgeFront; direction (1 0); origin (0 0); minNeighbours 3; phase liquid; }
// front = max over the phase's particles of (x - origin).direction/|direction|
// (the particle centre, no dp/2 added), counting only particles with at least
// minNeighbours neighbours of their phase within the kernel radius, so a lone
// splashed droplet (or grain) ahead of the front does not count. phase: liquid
// (default) or solid. Columns: time, front (nan: none qualifies).
#include "sph/functionObjects/FunctionObject.hpp"

namespace sph::fo {

template <int D>
class SurgeFront : public FunctionObject<D> {
public:
    static constexpr const char* typeName = "surgeFront";
    SurgeFront(const std::string& name, const Dictionary& dict, const std::string& caseDir, const std::string& startTimeName);
    void execute(const SampleContext<D>& ctx, double t) override;

    // The front itself (also used by the tests).
    Real front(const SampleContext<D>& ctx) const;

private:
    Vec<D> direction_, origin_;
    int minNeighbours_ = 3;
    Phase phase_ = Phase::liquid;
};

}  // namespace sph::fo
