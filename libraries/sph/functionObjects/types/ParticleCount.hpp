#pragma once
// particleCount: a cheap sanity record of a run (lost particles, energy decay):
//     count { type particleCount; }
// Columns: time nLiquid nSolid nWall kineticEnergy liquidMass, the energy
// 1/2 sum m|v|^2 and the mass over the liquid (per metre of depth in 2D).
#include "sph/functionObjects/FunctionObject.hpp"

namespace sph::fo {

template <int D>
class ParticleCount : public FunctionObject<D> {
public:
    static constexpr const char* typeName = "particleCount";
    ParticleCount(const std::string& name, const Dictionary& dict, const std::string& caseDir,
                  const std::string& startTimeName);
    void execute(const SampleContext<D>& ctx, double t) override;
};

}  // namespace sph::fo
