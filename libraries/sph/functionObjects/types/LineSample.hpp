#pragma once
// lineSample: liquid fields at nPoints evenly spaced points from start to end
// (both included), all sample times in one file, nPoints rows per time:
//     line1 { type lineSample; start (0 0.1); end (2 0.1); nPoints 50; fields (pressure velocity); }
// Columns: time, s (distance from start), x y [z], then the fields
// (vectors: <field>_<x|y|z>). nan: no liquid particle within the kernel radius.
#include "sph/functionObjects/FunctionObject.hpp"
#include "sph/functionObjects/types/SampledFields.hpp"

namespace sph::fo {

template <int D>
class LineSample : public FunctionObject<D> {
public:
    static constexpr const char* typeName = "lineSample";
    LineSample(const std::string& name, const Dictionary& dict, const std::string& caseDir, const std::string& startTimeName);
    void execute(const SampleContext<D>& ctx, double t) override;

private:
    std::string header() const;
    SampledFields<D> fields_;
    Vec<D> start_, end_;
    int nPoints_ = 0;
};

}  // namespace sph::fo
