// fixed: a named wall body that does not move; `origin` (default the
// coordinate origin) is the point that wallForces takes its torque about
// (the centre of a mixer's trough, or of a Couette cell's outer cylinder).
#include "sph/dictionary/Dictionary.hpp"
#include "sph/walls/WallMotion.hpp"

namespace sph {

namespace {

template <int D>
class Fixed final : public WallMotion<D> {
public:
    explicit Fixed(const Dictionary& d) {
        d.checkKeys({"type", "body", "origin"});
        if (d.found("origin")) {
            const auto o = d.get<std::vector<double>>("origin");
            if (int(o.size()) != D) d.fail("origin", "expected " + std::to_string(D) + " components");
            for (int k = 0; k < D; ++k) origin_[k] = o[k];
            if (!origin_.allFinite()) d.fail("origin", "must be finite");
        }
    }
    RigidMotion<D> at(Real) const override {
        RigidMotion<D> m;
        m.pivot = origin_;
        return m;
    }
    bool moves() const override { return false; }
    std::string describe() const override { return "fixed"; }

private:
    Vec<D> origin_ = Vec<D>::Zero();
};

const bool registered = addWallMotion<Fixed>("fixed");

}  // namespace

}  // namespace sph
