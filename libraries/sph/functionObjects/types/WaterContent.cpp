#include "sph/functionObjects/types/WaterContent.hpp"

#include "sph/functionObjects/FunctionObjectFactory.hpp"
#include "sph/functionObjects/types/DatFormat.hpp"

namespace sph::fo {

namespace {
const Dictionary& checked(const Dictionary& d) {
    checkFunctionKeys(d, {"min", "max"});
    return d;
}
}  // namespace

template <int D>
WaterContent<D>::WaterContent(const std::string& name, const Dictionary& dict, const std::string& caseDir,
                              const std::string& startTimeName)
    : FunctionObject<D>(name, checked(dict), caseDir, startTimeName), box_(readSampleBox<D>(dict)) {}

template <int D>
Real WaterContent<D>::theta(const SampleContext<D>& ctx) const {
    return liquidVolumeIn<D>(box_, ctx.particles.liquid, ctx.rho0) / box_.volume();
}

template <int D>
Real WaterContent<D>::porosity(const SampleContext<D>& ctx) const {
    const ParticleSet<D>& s = ctx.particles.solid;
    const auto rhoS = s.extra.find("soilDensity");
    if (rhoS == s.extra.end()) return noValue;
    Real solid = 0;  // true solid volume m / rho_s
    for (std::size_t j = 0; j < s.size(); ++j)
        if (box_.contains(s.x[j])) solid += s.m[j] / rhoS->second[j];
    return 1 - solid / box_.volume();
}

template <int D>
void WaterContent<D>::execute(const SampleContext<D>& ctx, double t) {
    std::ofstream& out = this->output("# waterContent '" + this->name_ +
                                      "': theta = sum_liquid m/rho0 / V_box, porosity = 1 - sum_solid "
                                      "m/soilDensity / V_box (nan: no soil field)\n# time[s] theta porosity");
    out << Num{t} << ' ' << Num{theta(ctx)} << ' ' << Num{porosity(ctx)} << '\n' << std::flush;
}

template class WaterContent<2>;
template class WaterContent<3>;

namespace {
const bool registered = addFunctionObject<WaterContent>(WaterContent<2>::typeName);
}  // namespace

}  // namespace sph::fo
