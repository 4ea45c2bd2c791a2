// tait: p = B [(rho/rho0)^gamma - 1], B = rho0 c0^2/gamma (MODEL.md §3; Monaghan
// 1994). gamma 7 (the default) is water's; its power is multiplied out.
#include "sph/dictionary/Dictionary.hpp"
#include "sph/liquid/EquationOfState.hpp"

#include <cmath>
#include <sstream>

namespace sph {

namespace {

class Tait final : public EquationOfStateOf<Tait> {
public:
    Tait(const Dictionary& d, Real rho0, Real c0) : EquationOfStateOf<Tait>(rho0, c0) {
        d.checkKeys({"type", "gamma"});
        if (d.found("gamma")) gamma_ = d.getInRange("gamma", 1, 20);
        B_ = rho0 * c0 * c0 / gamma_;
        seven_ = gamma_ == 7;
    }
    Real pressureOf(Real rho) const {
        const Real r = rho / rho0;
        if (seven_) { const Real r2 = r * r, r4 = r2 * r2; return B_ * (r4 * r2 * r - 1); }
        return B_ * (std::pow(r, gamma_) - 1);
    }
    // Tension beyond -B has no density: floored just above it.
    Real densityOf(Real p) const {
        const Real s = p / B_ + 1;
        return rho0 * std::pow(s > Real(1e-6) ? s : Real(1e-6), 1 / gamma_);
    }
    std::string describe() const override {
        std::ostringstream o;
        o << "Tait (gamma " << gamma_ << ", B " << B_ << " Pa)";
        return o.str();
    }

private:
    Real gamma_ = 7, B_ = 0;
    bool seven_ = true;
};

const EquationOfStateSelection::Add<Tait> registered("tait");

}  // namespace

}  // namespace sph
