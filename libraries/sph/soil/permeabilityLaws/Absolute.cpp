// absolute: k = k_s, the soil's saturated permeability at any water content.
#include "sph/dictionary/Dictionary.hpp"
#include "sph/soil/PermeabilityLaw.hpp"

namespace sph {

namespace {

class Absolute final : public PermeabilityLawOf<Absolute> {
public:
    // A law's coefficients may stay in the file when the type is switched to absolute.
    explicit Absolute(const Dictionary& d) { d.checkKeys({"type", "psi", "xi", "minRelative"}); }
    Real relativeOf(Real) const { return 1; }
    bool reducesFlow() const override { return false; }
    std::string describe() const override { return "absolute"; }
};

const PermeabilityLawSelection::Add<Absolute> registered("absolute");

}  // namespace

}  // namespace sph
