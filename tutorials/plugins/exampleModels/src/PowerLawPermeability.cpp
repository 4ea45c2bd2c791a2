// powerLaw: a phase permeability k_r = Theta^exponent (Irmay 1954 has 3; the
// Brooks-Corey form is the same with exponent (2 + 3 lambda)/lambda), floored
// at minRelative so that the drag rate stays finite in dry soil:
//     permeability { type powerLaw; exponent 3; minRelative 1e-9; }
// A per-particle law: PermeabilityLawOf runs the loop over the particles and
// inlines relativeOf, so the solver makes one call per step, not one per particle.
#include "sph/dictionary/Dictionary.hpp"
#include "sph/soil/PermeabilityLaw.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace example {

class PowerLawPermeability final : public sph::PermeabilityLawOf<PowerLawPermeability> {
public:
    explicit PowerLawPermeability(const sph::Dictionary& d) {
        d.checkKeys({"type", "exponent", "minRelative"});
        exponent_ = d.getInRange("exponent", 0, 20);
        if (d.found("minRelative")) minRelative_ = d.getInRange("minRelative", 1e-15, 0.1);
    }
    sph::Real relativeOf(sph::Real Theta) const { return std::max(minRelative_, std::pow(Theta, exponent_)); }
    std::string describe() const override {
        std::ostringstream o;
        o << "power law k_r = Theta^" << exponent_ << " (floor " << minRelative_ << ", plugin exampleModels)";
        return o.str();
    }

private:
    sph::Real exponent_ = 3, minRelative_ = 1e-9;
};

namespace {
const sph::PermeabilityLawSelection::Add<PowerLawPermeability> registered("powerLaw");
}  // namespace

}  // namespace example
