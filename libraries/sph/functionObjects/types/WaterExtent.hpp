#pragma once
// waterExtent: the upper and lower end of the water in a tube, along `up`, as
// the water-absorption test records them (check C5):
//     tube { type waterExtent; min (0 -0.01); max (0.02 0.2); up y; }
// upper = max over liquid particles in the box of (x.up + s/2), lower = min of
// (x.up - s/2), with s = (m/rho)^(1/D) the particle's size at its bulk density
// (so the ends are the edges of the water, not particle centres, in free water
// and in soil, where the liquid is spread over 1/n of the volume).
// up: default the axis gravity acts along. Columns: time upper lower.
#include "sph/functionObjects/types/TubeMeasure.hpp"

#include <utility>

namespace sph::fo {

template <int D>
class WaterExtent : public TubeMeasure<D> {
public:
    static constexpr const char* typeName = "waterExtent";
    WaterExtent(const std::string& name, const Dictionary& dict, const std::string& caseDir,
                const std::string& startTimeName);
    void execute(const SampleContext<D>& ctx, double t) override;

    // (upper, lower); both NaN when the box holds no liquid.
    std::pair<Real, Real> ends(const SampleContext<D>& ctx) const;
};

}  // namespace sph::fo
