#include "sph/functionObjects/types/WaterExtent.hpp"

#include "sph/functionObjects/FunctionObjectFactory.hpp"
#include "sph/functionObjects/types/DatFormat.hpp"

#include <cmath>
#include <limits>

namespace sph::fo {

template <int D>
WaterExtent<D>::WaterExtent(const std::string& name, const Dictionary& dict, const std::string& caseDir,
                            const std::string& startTimeName)
    : TubeMeasure<D>(name, dict, caseDir, startTimeName) {}

template <int D>
std::pair<Real, Real> WaterExtent<D>::ends(const SampleContext<D>& ctx) const {
    const int up = this->upAxis(ctx);
    const auto& L = ctx.particles.liquid;
    Real upper = -std::numeric_limits<Real>::infinity(), lower = std::numeric_limits<Real>::infinity();
    for (std::size_t j = 0; j < L.size(); ++j) {
        if (!this->box_.contains(L.x[j])) continue;
        const Real half = Real(0.5) * std::pow(L.m[j] / L.rho[j], Real(1) / D);
        upper = std::max(upper, L.x[j][up] + half);
        lower = std::min(lower, L.x[j][up] - half);
    }
    if (lower > upper) return {std::nan(""), std::nan("")};
    return {upper, lower};
}

template <int D>
void WaterExtent<D>::execute(const SampleContext<D>& ctx, double t) {
    const char* ax = "xyz";
    std::ofstream& out = this->output("# waterExtent '" + this->name_ + "': upper and lower end of the liquid along " +
                                      ax[this->upAxis(ctx)] + " in the box (particle edges, size (m/rho)^(1/D))\n"
                                      "# time[s] upper[m] lower[m]");
    const auto [upper, lower] = ends(ctx);
    out << Num{t} << ' ' << Num{upper} << ' ' << Num{lower} << '\n' << std::flush;
}

template class WaterExtent<2>;
template class WaterExtent<3>;

namespace {
const bool registered = addFunctionObject<WaterExtent>(WaterExtent<2>::typeName);
}  // namespace

}  // namespace sph::fo
