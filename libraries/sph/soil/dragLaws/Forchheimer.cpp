// forchheimer: Forchheimer's law i = q/K + b q^2 (i the hydraulic gradient,
// q = n |v_L - v_S| the Darcy flux), for seepage fast enough that inertia in
// the pores adds to the viscous drag (coarse sand, gravel, rockfill).
// The drag per unit liquid mass is g i along v, so the rate is
//   beta = n g/K + g b n^2 |v| = (n g/K) (1 + b K n |v|),   K = g/(g/K)_i,
// with the kernel-interpolated (g/K)_i of the Darcy rate (where the support
// holds no soil, (g/K)_i = 0 and the rate stays 0).
//
// b [s^2/m^2] is given directly, or from the mean grain diameter d [m] by
// Ergun's equation (S. Ergun, "Fluid flow through packed columns", Chemical
// Engineering Progress 48(2), 89-94, 1952): its inertial term
// 1.75 rho (1 - n) q^2/(n^3 d) per unit length, divided by rho g, gives
//   b = 1.75 (1 - n)/(g n^3 d),
// evaluated with each particle's porosity n (b = 0 in free liquid, n = 1).
#include "sph/dictionary/Dictionary.hpp"
#include "sph/soil/DragLaw.hpp"

#include <sstream>

namespace sph {

namespace {

class Forchheimer final : public DragLawOf<Forchheimer> {
public:
    explicit Forchheimer(const Dictionary& d) {
        d.checkKeys({"type", "b", "grainDiameter"});
        const bool b = d.found("b"), grain = d.found("grainDiameter");
        if (b && grain) d.fail("grainDiameter", "give either b [s^2/m^2] or grainDiameter [m] (Ergun's b), not both");
        if (!b && !grain) d.fail("b", "forchheimer needs b [s^2/m^2] or grainDiameter [m] (Ergun's b = 1.75 (1 - n)/(g n^3 d))");
        if (b) {
            b_ = d.get<double>("b");
            // b = 0 is Darcy; above 1e9 s^2/m^2 (Ergun's b of 1 um grains) the value is surely a slip.
            if (!(b_ > 0 && b_ <= 1e9))
                d.fail("b", "expected 0 < b <= 1e9 [s^2/m^2] (b 0 is type darcy), got " + d.valueText("b"));
        } else {
            // From silt (where inertia in the pores never matters) to boulders.
            grain_ = d.getInRange("grainDiameter", 1e-6, 1);
        }
    }
    Real factorOf(Real speed, Real n, Real gOverK, Real g) const {
        if (!(gOverK > 0)) return 1;  // no soil in the support: no drag to scale
        // b K n |v| with K = g/gOverK; with Ergun's b, g cancels.
        if (grain_ > 0) return 1 + Real(1.75) * (1 - n) * speed / (n * n * grain_ * gOverK);
        return 1 + b_ * g / gOverK * n * speed;
    }
    std::string describe() const override {
        std::ostringstream o;
        if (grain_ > 0) o << "Forchheimer (Ergun's b = 1.75 (1 - n)/(g n^3 d), d " << grain_ << " m)";
        else o << "Forchheimer (b " << b_ << " s^2/m^2)";
        return o.str();
    }

private:
    Real b_ = 0, grain_ = 0;
};

const DragLawSelection::Add<Forchheimer> registered("forchheimer");

}  // namespace

}  // namespace sph
