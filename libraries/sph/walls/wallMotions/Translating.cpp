// translating: at a constant `velocity` [m/s], or along `displacementTable
// ((t dx dy [dz]) ...)`, linear between rows (the velocity is the row's slope;
// the jumps between rows are not felt as accelerations).
#include "sph/dictionary/Dictionary.hpp"
#include "sph/walls/WallMotion.hpp"

#include <sstream>

namespace sph {

namespace {

template <int D>
class Translating final : public WallMotion<D> {
public:
    explicit Translating(const Dictionary& d) {
        d.checkKeys({"type", "body", "velocity", "displacementTable"});
        if (d.found("velocity") == d.found("displacementTable"))
            d.fail(d.found("velocity") ? "displacementTable" : "velocity",
                   "give exactly one of 'velocity' [m/s] and 'displacementTable ((t dx dy" + std::string(D == 3 ? " dz" : "") + ") ...)'");
        if (d.found("velocity")) {
            const auto u = d.get<std::vector<double>>("velocity");
            if (int(u.size()) != D) d.fail("velocity", "expected " + std::to_string(D) + " components");
            for (int k = 0; k < D; ++k) u_[k] = u[k];
            if (!u_.allFinite() || u_.norm() > 1e4) d.fail("velocity", "must be finite and at most 1e4 m/s");
        } else {
            table_ = TimeTable(d, "displacementTable", D);
            tabulated_ = true;
        }
    }
    RigidMotion<D> at(Real t) const override {
        if (!tabulated_) return RigidMotion<D>::translation(u_ * t, u_, Vec<D>::Zero());
        Vec<D> x, u;
        for (int k = 0; k < D; ++k) {
            x[k] = table_.value(t, k) - table_.value(0, k);
            u[k] = table_.slope(t, k);
        }
        return RigidMotion<D>::translation(x, u, Vec<D>::Zero());
    }
    std::string describe() const override {
        std::ostringstream o;
        if (tabulated_) o << "translating along a displacement table";
        else o << "translating at (" << u_.transpose() << ") m/s";
        return o.str();
    }

private:
    Vec<D> u_ = Vec<D>::Zero();
    TimeTable table_;
    bool tabulated_ = false;
};

const bool registered = addWallMotion<Translating>("translating");

}  // namespace

}  // namespace sph
