#pragma once
// waterContent: volumetric water content and soil porosity in a box, as a
// laboratory measures them (MODEL.md §6 and check C2):
//     soilSample { type waterContent; min (0 0); max (0.02 0.02); }
// theta = sum over liquid particles in the box of m_j/rho0, over the box volume
// (the liquid's volume at rest density per bulk volume; saturated soil: theta = n).
// porosity = 1 - sum over solid particles in the box of m_j/soilDensity_j, over
// the box volume (nan when the solid has no soilDensity field, e.g. no soil).
// No kernel: the box should hold whole particles (faces on the fill lattice).
// Columns: time theta porosity.
#include "sph/functionObjects/FunctionObject.hpp"
#include "sph/functionObjects/types/SampleBox.hpp"

namespace sph::fo {

template <int D>
class WaterContent : public FunctionObject<D> {
public:
    static constexpr const char* typeName = "waterContent";
    WaterContent(const std::string& name, const Dictionary& dict, const std::string& caseDir,
                 const std::string& startTimeName);
    void execute(const SampleContext<D>& ctx, double t) override;

    // The two values (also used by the tests).
    Real theta(const SampleContext<D>& ctx) const;
    Real porosity(const SampleContext<D>& ctx) const;

private:
    SampleBox<D> box_;
};

}  // namespace sph::fo
