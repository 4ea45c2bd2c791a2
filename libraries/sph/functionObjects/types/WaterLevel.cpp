#include "sph/functionObjects/types/WaterLevel.hpp"

#include "sph/functionObjects/types/DatFormat.hpp"

namespace sph::fo {

namespace {
const Dictionary& checked(const Dictionary& d) {
    checkFunctionKeys(d, {"min", "max", "up"});
    return d;
}
}  // namespace

template <int D>
WaterLevel<D>::WaterLevel(const std::string& name, const Dictionary& dict, const std::string& caseDir,
                          const std::string& startTimeName)
    : FunctionObject<D>(name, checked(dict), caseDir, startTimeName),
      box_(readSampleBox<D>(dict)),
      up_(dict.found("up") ? readAxis<D>(dict, "up") : -1) {}

// As freeSurfaceHeight: the axis of the largest gravity component.
template <int D>
int WaterLevel<D>::upAxis(const SampleContext<D>& ctx) const {
    if (up_ >= 0) return up_;
    int k = D - 1;
    if (ctx.g.norm() > 0) ctx.g.cwiseAbs().maxCoeff(&k);
    return k;
}

template <int D>
Real WaterLevel<D>::level(const SampleContext<D>& ctx) const {
    const int up = upAxis(ctx);
    return box_.lo[up] + liquidVolumeIn<D>(box_, ctx.particles.liquid, ctx.rho0) / box_.crossSection(up);
}

template <int D>
void WaterLevel<D>::execute(const SampleContext<D>& ctx, double t) {
    const char* ax = "xyz";
    std::ofstream& out = this->output("# waterLevel '" + this->name_ + "': " + ax[upAxis(ctx)] +
                                      " level = box min + sum_liquid m/rho0 in the box / cross-section\n"
                                      "# time[s] level[m]");
    out << Num{t} << ' ' << Num{level(ctx)} << '\n' << std::flush;
}

template class WaterLevel<2>;
template class WaterLevel<3>;

}  // namespace sph::fo
