#include "sph/functionObjects/types/ParticleCount.hpp"

#include "sph/functionObjects/FunctionObjectFactory.hpp"
#include "sph/functionObjects/types/DatFormat.hpp"
#include "sph/functionObjects/types/FunctionObjectInput.hpp"

namespace sph::fo {

namespace {
const Dictionary& checked(const Dictionary& d) {
    checkFunctionKeys(d, {});
    return d;
}
}  // namespace

template <int D>
ParticleCount<D>::ParticleCount(const std::string& name, const Dictionary& dict, const std::string& caseDir,
                                const std::string& startTimeName)
    : FunctionObject<D>(name, checked(dict), caseDir, startTimeName) {}

template <int D>
void ParticleCount<D>::execute(const SampleContext<D>& ctx, double t) {
    const Particles<D>& p = ctx.particles;
    Real energy = 0, mass = 0;
    for (std::size_t i = 0; i < p.liquid.size(); ++i) {
        energy += Real(0.5) * p.liquid.m[i] * p.liquid.v[i].squaredNorm();
        mass += p.liquid.m[i];
    }
    const std::string perDepth = D == 2 ? "/m" : "";
    std::ofstream& out = this->output("# particleCount '" + this->name_ + "'" +
                                      (D == 2 ? " (2D: energy and mass per metre of depth)" : "") +
                                      "\n# time[s] nLiquid nSolid nWall kineticEnergy[J" + perDepth +
                                      "] liquidMass[kg" + perDepth + "]");
    out << Num{t} << ' ' << p.liquid.size() << ' ' << p.solid.size() << ' ' << p.wall.size() << ' ' << Num{energy}
        << ' ' << Num{mass} << '\n' << std::flush;
}

template class ParticleCount<2>;
template class ParticleCount<3>;

namespace {
const bool registered = addFunctionObject<ParticleCount>(ParticleCount<2>::typeName);
}  // namespace

}  // namespace sph::fo
