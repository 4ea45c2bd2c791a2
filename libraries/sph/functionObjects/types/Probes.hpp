#pragma once
// probes: liquid fields at fixed points, one row per sample time.
//     probes1 { type probes; fields (pressure velocity); probeLocations ((0.5 0.1) (1 0.2)); }
// File columns: time, then field-major: <field>_<probe> for each probe
// (vectors: <field>_<x|y|z>_<probe>). nan: no liquid particle within the kernel
// radius of the probe (dry point). Values: see SampledFields.hpp.
#include "sph/functionObjects/FunctionObject.hpp"
#include "sph/functionObjects/types/SampledFields.hpp"

namespace sph::fo {

template <int D>
class Probes : public FunctionObject<D> {
public:
    static constexpr const char* typeName = "probes";
    Probes(const std::string& name, const Dictionary& dict, const std::string& caseDir, const std::string& startTimeName);
    void execute(const SampleContext<D>& ctx, double t) override;

private:
    std::string header() const;
    SampledFields<D> fields_;
    std::vector<Vec<D>> points_;
};

}  // namespace sph::fo
