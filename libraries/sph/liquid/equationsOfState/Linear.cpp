// linear: p = c0^2 (rho - rho0), the stiffened form of Morris, Fox & Zhu (1997)
// for low-Reynolds-number flows, where the density varies by well under 1 %
// and Tait's curvature buys nothing.
#include "sph/dictionary/Dictionary.hpp"
#include "sph/liquid/EquationOfState.hpp"

#include <algorithm>
#include <sstream>

namespace sph {

namespace {

class Linear final : public EquationOfStateOf<Linear> {
public:
    Linear(const Dictionary& d, Real rho0, Real c0) : EquationOfStateOf<Linear>(rho0, c0), c2_(c0 * c0) {
        d.checkKeys({"type"});
    }
    Real pressureOf(Real rho) const { return c2_ * (rho - rho0); }
    // Tension beyond -rho0 c0^2 has no density: floored at 1e-6 rho0, as Tait's.
    Real densityOf(Real p) const { return std::max(rho0 + p / c2_, Real(1e-6) * rho0); }
    std::string describe() const override {
        std::ostringstream o;
        o << "linear (c0^2 = " << c2_ << " m^2/s^2)";
        return o.str();
    }

private:
    Real c2_;
};

const EquationOfStateSelection::Add<Linear> registered("linear");

}  // namespace

}  // namespace sph
