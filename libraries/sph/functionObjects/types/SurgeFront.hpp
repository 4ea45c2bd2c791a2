#pragma once
// surgeFront: how far the liquid has run along a direction (dam-break front,
// Martin & Moyce 1952):
//     front { type surgeFront; direction (1 0); origin (0 0); minNeighbours 3; }
// front = max over liquid particles of (x - origin).direction/|direction| (the
// particle centre, no dp/2 added), counting only particles with at least
// minNeighbours liquid neighbours within the kernel radius, so a lone splashed
// droplet ahead of the front does not count. Columns: time, front (nan: none qualifies).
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
};

}  // namespace sph::fo
