// Hazen: S = rho_L g h_c (1 - Theta), with the capillary height
// h_c = (C/D10)(1 - n)/n (MODEL.md §6); 0 in free liquid (n = 1).
#include "sph/dictionary/Dictionary.hpp"
#include "sph/soil/SuctionLaw.hpp"

#include <sstream>

namespace sph {

namespace {

class Hazen final : public SuctionLawOf<Hazen> {
public:
    explicit Hazen(const Dictionary& d) {
        d.checkKeys({"type", "C", "D10"});
        // Hazen's C is 1e-5 to 5e-5 m^2; D10 beyond 0.1 m is a cobble. The upper
        // bounds only catch a slip (a unit, an exponent).
        C_ = d.getPositive("C");      // m^2
        if (C_ > 1e-3) d.fail("C", "Hazen's C (m^2, typically 1e-5 to 5e-5) must be at most 1e-3");
        D10_ = d.getPositive("D10");  // m
        if (D10_ > 0.1) d.fail("D10", "the grain size D10 (m) must be at most 0.1");
    }
    Real suctionOf(Real rhoG, Real n, Real Theta) const {
        const Real hc = n >= 1 ? Real(0) : C_ / D10_ * (1 - n) / n;
        return rhoG * hc * (1 - Theta);
    }
    std::string describe() const override {
        std::ostringstream o;
        o << "Hazen (C " << C_ << " m^2, D10 " << D10_ << " m)";
        return o.str();
    }

private:
    Real C_ = 0, D10_ = 0;
};

const SuctionLawSelection::Add<Hazen> registered("Hazen");

}  // namespace

}  // namespace sph
