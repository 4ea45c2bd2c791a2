#pragma once
// Base of the measurements along a tube (waterLevel, waterExtent): a sampling
// box `min (..); max (..);` and the axis `up` (default: the one gravity acts
// along), the only keywords they take.
#include "sph/functionObjects/FunctionObject.hpp"
#include "sph/functionObjects/types/SampleBox.hpp"

namespace sph::fo {

template <int D>
class TubeMeasure : public FunctionObject<D> {
protected:
    TubeMeasure(const std::string& name, const Dictionary& dict, const std::string& caseDir,
                const std::string& startTimeName)
        : FunctionObject<D>(name, checked(dict), caseDir, startTimeName),
          box_(readSampleBox<D>(dict)),
          up_(dict.found("up") ? readAxis<D>(dict, "up") : -1) {}

    int upAxis(const SampleContext<D>& ctx) const { return upAxisOf<D>(up_, ctx.g); }

    SampleBox<D> box_;

private:
    static const Dictionary& checked(const Dictionary& d) {
        checkFunctionKeys(d, {"min", "max", "up"});
        return d;
    }
    int up_ = -1;  // -1: from gravity
};

}  // namespace sph::fo
