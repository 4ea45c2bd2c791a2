// vanGenuchtenMualem: k_r = Theta^xi [1 - (1 - Theta^(1/m))^m]^2, m = 1 - 1/psi.
// k_r is floored at minRelative only to keep the drag rate finite: the drag is
// integrated exactly, so any rate is stable.
#include "sph/dictionary/Dictionary.hpp"
#include "sph/soil/PermeabilityLaw.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace sph {

namespace {

class VanGenuchtenMualem final : public PermeabilityLawOf<VanGenuchtenMualem> {
public:
    explicit VanGenuchtenMualem(const Dictionary& d) {
        d.checkKeys({"type", "psi", "xi", "minRelative"});
        psi_ = d.getInRange("psi", 1.0001, 20);  // van Genuchten n
        xi_ = d.getInRange("xi", -5, 5);         // Mualem pore connectivity l
        if (d.found("minRelative")) minRelative_ = d.getInRange("minRelative", 1e-15, 0.1);
        m_ = 1 - 1 / psi_;
    }
    Real relativeOf(Real Theta) const {
        const Real inner = 1 - std::pow(1 - std::pow(Theta, 1 / m_), m_);
        return std::max(minRelative_, std::pow(Theta, xi_) * inner * inner);
    }
    std::string describe() const override {
        std::ostringstream o;
        o << "van Genuchten-Mualem (psi " << psi_ << ", xi " << xi_ << ", floor " << minRelative_ << ")";
        return o.str();
    }

private:
    Real psi_ = 2.68, xi_ = 0.5, minRelative_ = 1e-9, m_ = 0;
};

const PermeabilityLawSelection::Add<VanGenuchtenMualem> registered("vanGenuchtenMualem");

}  // namespace

}  // namespace sph
