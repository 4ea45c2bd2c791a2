#include "sph/geometry/BoxShape.hpp"

#include "sph/geometry/ShapeInput.hpp"

namespace sph {

template <int D>
BoxShape<D>::BoxShape(const Vec<D>& lo, const Vec<D>& hi, std::array<bool, D> openLo, std::array<bool, D> openHi,
                      Real dp)
    : lo_(lo), hi_(hi), openLo_(openLo), openHi_(openHi), eps_(latticeTolerance(dp)) {}

template <int D>
bool BoxShape<D>::within(const Vec<D>& x, const Vec<D>& lo, const Vec<D>& hi) const {
    for (int d = 0; d < D; ++d)
        if (x[d] < lo[d] - eps_ || x[d] >= hi[d] - eps_) return false;
    return true;
}

template <int D>
Aabb<D> BoxShape<D>::wallBounds(Real t) const {
    Aabb<D> b{lo_, hi_};
    for (int d = 0; d < D; ++d) {
        if (!openLo_[d]) b.lo[d] -= t;
        if (!openHi_[d]) b.hi[d] += t;
    }
    return b;
}

template <int D>
bool BoxShape<D>::inWall(const Vec<D>& x, Real t) const {
    const Aabb<D> g = wallBounds(t);
    return within(x, g.lo, g.hi) && !inside(x);
}

template <int D>
std::unique_ptr<Shape<D>> readBoxShape(const Dictionary& r, Real dp, bool wallMode) {
    const Vec<D> lo = readVector<D>(r, "min"), hi = readVector<D>(r, "max");
    for (int d = 0; d < D; ++d)
        if (!(hi[d] > lo[d])) r.fail("max", "must exceed min in every component");
    static const std::vector<std::string> faces2{"xmin", "xmax", "ymin", "ymax"};
    static const std::vector<std::string> faces3{"xmin", "xmax", "ymin", "ymax", "zmin", "zmax"};
    const auto open = readOpenFaces(r, D == 2 ? faces2 : faces3, wallMode);
    std::array<bool, D> openLo{}, openHi{};
    for (int d = 0; d < D; ++d) {
        const std::string axis(1, "xyz"[d]);
        openLo[d] = contains(open, axis + "min");
        openHi[d] = contains(open, axis + "max");
    }
    return std::make_unique<BoxShape<D>>(lo, hi, openLo, openHi, dp);
}

template class BoxShape<2>;
template class BoxShape<3>;
template std::unique_ptr<Shape<2>> readBoxShape<2>(const Dictionary&, Real, bool);
template std::unique_ptr<Shape<3>> readBoxShape<3>(const Dictionary&, Real, bool);

namespace {
template <int D>
std::unique_ptr<Shape<D>> boxReader(const Dictionary& r, Real dp, bool wallMode, const std::string&) {
    r.checkKeys(regionKeysWith({"min", "max", "open"}));
    return readBoxShape<D>(r, dp, wallMode);
}
const bool registered = ShapeSelection<2>::add("box", boxReader<2>) && ShapeSelection<3>::add("box", boxReader<3>);
}  // namespace

}  // namespace sph
