#include "sph/functionObjects/types/WaterLevel.hpp"

#include "sph/functionObjects/FunctionObjectFactory.hpp"
#include "sph/functionObjects/types/DatFormat.hpp"

#include <algorithm>

namespace sph::fo {

template <int D>
WaterLevel<D>::WaterLevel(const std::string& name, const Dictionary& dict, const std::string& caseDir,
                          const std::string& startTimeName)
    : TubeMeasure<D>(name, dict, caseDir, startTimeName) {}

template <int D>
Real WaterLevel<D>::level(const SampleContext<D>& ctx) const {
    // Each particle counts with the share of its slab [x - dp/2, x + dp/2] along
    // `up` that lies in the box: a row of free water sinking through the box's
    // lower face (the top of a soil sample) lowers the level continuously, not
    // in one dp step, so short JIS windows are meaningful.
    const int up = this->upAxis(ctx);
    const auto& L = ctx.particles.liquid;
    const Real half = Real(0.5) * ctx.dp;
    Real v = 0;
    for (std::size_t j = 0; j < L.size(); ++j) {
        Vec<D> x = L.x[j];
        const Real y = x[up];
        x[up] = Real(0.5) * (this->box_.lo[up] + this->box_.hi[up]);  // the other axes decide inside or not
        if (!this->box_.contains(x)) continue;
        const Real share = (std::min(y + half, this->box_.hi[up]) - std::max(y - half, this->box_.lo[up])) / ctx.dp;
        if (share > 0) v += std::min(share, Real(1)) * L.m[j] / ctx.rho0;
    }
    return this->box_.lo[up] + v / this->box_.crossSection(up);
}

template <int D>
void WaterLevel<D>::execute(const SampleContext<D>& ctx, double t) {
    const char* ax = "xyz";
    std::ofstream& out = this->output("# waterLevel '" + this->name_ + "': " + ax[this->upAxis(ctx)] +
                                      " level = box min + sum_liquid m/rho0 in the box / cross-section\n"
                                      "# time[s] level[m]");
    out << Num{t} << ' ' << Num{level(ctx)} << '\n' << std::flush;
}

template class WaterLevel<2>;
template class WaterLevel<3>;

namespace {
const bool registered = addFunctionObject<WaterLevel>(WaterLevel<2>::typeName);
}  // namespace

}  // namespace sph::fo
