// polygon (2D): the area inside a closed polygon of `vertices ((x y) ...)`,
// in order either way round - a slope, an embankment, a trough's section.
// mode fill fills the inside; mode wallLayers the band outside the edges, as
// a box's layers line its faces. A 3D case names the shape and is told to use
// an STL surface instead.
#include "sph/geometry/Shape.hpp"
#include "sph/geometry/ShapeInput.hpp"

#include "sph/dictionary/Dictionary.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace sph {

namespace {

class PolygonShape final : public Shape<2> {
public:
    PolygonShape(std::vector<Vec<2>> v, Real dp) : v_(std::move(v)), eps_(latticeTolerance(dp)) {
        box_.lo = box_.hi = v_[0];
        for (const auto& p : v_) {
            box_.lo = box_.lo.cwiseMin(p);
            box_.hi = box_.hi.cwiseMax(p);
        }
    }

    Aabb<2> fillBounds() const override { return grown(0); }
    // An edge through lattice points (a 45-degree slope from a lattice line)
    // must not leave its points to rounding: the point is tested a tolerance
    // off in a direction no edge of a lattice-aligned polygon runs along, so
    // that an axis-aligned polygon takes exactly a box's half-open [lo, hi).
    bool inside(const Vec<2>& x) const override { return crosses(x + eps_ * Vec<2>(1, 0.618)); }
    Aabb<2> wallBounds(Real t) const override { return grown(t); }
    bool inWall(const Vec<2>& x, Real t) const override { return !inside(x) && distance(x) < t - eps_; }

private:
    // Even-odd rule: a ray towards +x crosses the boundary an odd number of times.
    bool crosses(const Vec<2>& p) const {
        bool in = false;
        for (std::size_t i = 0, j = v_.size() - 1; i < v_.size(); j = i++) {
            const Vec<2>&a = v_[i], &b = v_[j];
            if ((a[1] > p[1]) != (b[1] > p[1]) && p[0] < a[0] + (p[1] - a[1]) * (b[0] - a[0]) / (b[1] - a[1]))
                in = !in;
        }
        return in;
    }
    Real distance(const Vec<2>& p) const {
        Real d = std::numeric_limits<Real>::infinity();
        for (std::size_t i = 0, j = v_.size() - 1; i < v_.size(); j = i++) {
            const Vec<2> e = v_[i] - v_[j];
            const Real s = std::clamp((p - v_[j]).dot(e) / e.squaredNorm(), Real(0), Real(1));
            d = std::min(d, (p - v_[j] - s * e).norm());
        }
        return d;
    }
    Aabb<2> grown(Real t) const {
        const Vec<2> g = Vec<2>::Constant(t + eps_);
        return {box_.lo - g, box_.hi + g};
    }

    std::vector<Vec<2>> v_;
    Aabb<2> box_;
    Real eps_;
};

// Twice the signed area (shoelace); zero for a polygon that encloses nothing.
Real twiceArea(const std::vector<Vec<2>>& v) {
    Real a = 0;
    for (std::size_t i = 0, j = v.size() - 1; i < v.size(); j = i++) a += v[j][0] * v[i][1] - v[i][0] * v[j][1];
    return a;
}

// Whether segments pq and rs cross at a point inside both (touching ends do not count).
bool properlyCross(const Vec<2>& p, const Vec<2>& q, const Vec<2>& r, const Vec<2>& s) {
    auto side = [](const Vec<2>& a, const Vec<2>& b, const Vec<2>& c) {
        return (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
    };
    const Real d1 = side(p, q, r), d2 = side(p, q, s), d3 = side(r, s, p), d4 = side(r, s, q);
    return ((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0));
}

std::unique_ptr<Shape<2>> polygonReader(const Dictionary& r, Real dp, bool, const std::string&) {
    r.checkKeys(regionKeysWith({"vertices"}));
    const auto rows = r.get<std::vector<std::vector<double>>>("vertices");
    if (rows.size() < 3) r.fail("vertices", "a polygon needs at least 3 vertices ((x y) (x y) (x y) ...), got " + std::to_string(rows.size()));
    std::vector<Vec<2>> v;
    for (std::size_t k = 0; k < rows.size(); ++k) {
        if (rows[k].size() != 2)
            r.fail("vertices", "vertex " + std::to_string(k + 1) + " has " + std::to_string(rows[k].size()) +
                                   " components; a polygon's vertices are (x y)");
        v.emplace_back(rows[k][0], rows[k][1]);
    }
    const std::size_t m = v.size();
    for (std::size_t i = 0; i < m; ++i)
        for (std::size_t j = i + 2; j < m; ++j) {
            if (i == 0 && j == m - 1) continue;  // neighbours through the closing edge
            if (properlyCross(v[i], v[(i + 1) % m], v[j], v[(j + 1) % m]))
                r.fail("vertices", "edges " + std::to_string(i + 1) + " and " + std::to_string(j + 1) +
                                       " cross: give the vertices in order round the polygon");
        }
    const Real size = (v[0] - v[1]).norm() + (v[1] - v[2]).norm();
    if (!(std::abs(twiceArea(v)) > 1e-12 * size * size)) r.fail("vertices", "the polygon encloses no area");
    return std::make_unique<PolygonShape>(std::move(v), dp);
}

std::unique_ptr<Shape<3>> polygonReader3(const Dictionary& r, Real, bool, const std::string&) {
    r.fail("shape", "polygon is a 2D shape; in 3D give the body as an STL surface (shape stl; file \"...\";)");
    return nullptr;
}

const bool registered = ShapeSelection<2>::add("polygon", polygonReader) && ShapeSelection<3>::add("polygon", polygonReader3);

}  // namespace

}  // namespace sph
