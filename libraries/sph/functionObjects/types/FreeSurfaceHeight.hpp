#pragma once
// freeSurfaceHeight: liquid surface elevation at stations along a horizontal axis:
//     gauges { type freeSurfaceHeight; positions (0 0.5 1.2); axis x; up y; band 0.01; minNeighbours 0; }
// h(x_k) = max up-coordinate of the liquid particles with |x.axis - x_k| < band,
// plus dp/2 (particle centre to free surface). In 3D the band is a slab across
// the other horizontal axis. Defaults: axis x; up = the axis gravity acts along
// (y in 2D, z in 3D when g is zero); band = dp; minNeighbours 0 (every particle
// counts; > 0 ignores splashed droplets, as in surgeFront).
// Columns: time, h(x_1) ... (nan: no liquid in that band).
#include "sph/functionObjects/FunctionObject.hpp"

namespace sph::fo {

template <int D>
class FreeSurfaceHeight : public FunctionObject<D> {
public:
    static constexpr const char* typeName = "freeSurfaceHeight";
    FreeSurfaceHeight(const std::string& name, const Dictionary& dict, const std::string& caseDir,
                      const std::string& startTimeName);
    void execute(const SampleContext<D>& ctx, double t) override;

    // Heights at the positions (also used by the tests).
    std::vector<Real> heights(const SampleContext<D>& ctx) const;

private:
    int upAxis(const SampleContext<D>& ctx) const;

    std::vector<Real> positions_;
    int axis_ = 0;
    int up_ = -1;          // -1: from gravity
    Real band_ = 0;        // 0: dp
    int minNeighbours_ = 0;
    std::string file_;     // the dictionary, for an error found only when sampling
    int line_ = 0;
};

}  // namespace sph::fo
