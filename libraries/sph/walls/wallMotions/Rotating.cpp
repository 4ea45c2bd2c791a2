// rotating: about the axis through `origin` (z in 2D), at a constant `omega`
// [rad/s] or by `omegaTable ((t omega) ...)`, whose angle is the table's exact
// integral (a rotation, not an Euler step). Positive omega turns
// counter-clockwise about the axis.
#include "sph/dictionary/Dictionary.hpp"
#include "sph/walls/WallMotion.hpp"

#include <sstream>

namespace sph {

namespace {

template <int D>
class Rotating final : public WallMotion<D> {
public:
    explicit Rotating(const Dictionary& d) {
        d.checkKeys({"type", "body", "origin", "axis", "omega", "omegaTable"});
        const auto o = d.get<std::vector<double>>("origin");
        if (int(o.size()) != D) d.fail("origin", "expected " + std::to_string(D) + " components");
        for (int k = 0; k < D; ++k) origin_[k] = o[k];
        if (!origin_.allFinite()) d.fail("origin", "must be finite");
        axis_ = readAxis<D>(d);
        if (d.found("omega") == d.found("omegaTable"))
            d.fail(d.found("omega") ? "omegaTable" : "omega", "give exactly one of 'omega' [rad/s] and 'omegaTable ((t omega) ...)'");
        if (d.found("omega")) {
            omega_ = d.getInRange("omega", -1e4, 1e4);
        } else {
            table_ = TimeTable(d, "omegaTable", 1);
            tabulated_ = true;
        }
    }
    RigidMotion<D> at(Real t) const override {
        if (!tabulated_) return RigidMotion<D>::rotation(origin_, axis_, omega_ * t, omega_, 0);
        return RigidMotion<D>::rotation(origin_, axis_, table_.integral(t, 0), table_.value(t, 0), table_.slope(t, 0));
    }
    std::string describe() const override {
        std::ostringstream o;
        o << "rotating about (" << origin_.transpose() << ")";
        if (D == 3) o << " axis (" << axis_.transpose() << ")";
        if (tabulated_) o << ", omega from a table"; else o << ", omega " << omega_ << " rad/s";
        return o.str();
    }

private:
    Vec<D> origin_ = Vec<D>::Zero();
    Vec3 axis_ = Vec3(0, 0, 1);
    Real omega_ = 0;
    TimeTable table_;
    bool tabulated_ = false;
};

const bool registered = addWallMotion<Rotating>("rotating");

}  // namespace

}  // namespace sph
