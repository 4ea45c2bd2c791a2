#include "sph/walls/WallMotion.hpp"

#include "sph/dictionary/Dictionary.hpp"

#include <algorithm>
#include <cmath>

namespace sph {

template class RunTimeSelection<WallMotion<2>, const Dictionary&>;
template class RunTimeSelection<WallMotion<3>, const Dictionary&>;

template <int D>
Vec3 readAxis(const Dictionary& d) {
    if constexpr (D == 2) {
        if (d.found("axis")) {
            const auto a = d.get<std::vector<double>>("axis");
            if (a.size() != 3 || a[0] != 0 || a[1] != 0 || !(a[2] > 0))
                d.fail("axis", "a 2D case rotates about z: give (0 0 1) or leave 'axis' out");
        }
        return Vec3(0, 0, 1);
    } else {
        const auto a = d.get<std::vector<double>>("axis");
        if (a.size() != 3) d.fail("axis", "expected 3 components");
        const Vec3 v(a[0], a[1], a[2]);
        if (!v.allFinite() || !(v.norm() > 0)) d.fail("axis", "must be a finite, non-zero vector");
        return v.normalized();
    }
}

template Vec3 readAxis<2>(const Dictionary&);
template Vec3 readAxis<3>(const Dictionary&);

TimeTable::TimeTable(const Dictionary& d, const std::string& key, std::size_t columns) : cols_(columns) {
    const auto rows = d.get<std::vector<std::vector<double>>>(key);
    if (rows.empty()) d.fail(key, "the table is empty: give ((t0 value) (t1 value) ...)");
    for (const auto& r : rows) {
        if (r.size() != 1 + columns)
            d.fail(key, "each row is (time" + std::string(columns == 1 ? " value" : " and " + std::to_string(columns) + " values") + ")");
        for (double v : r)
            if (!std::isfinite(v)) d.fail(key, "every entry must be finite");
        if (!t_.empty() && !(r[0] > t_.back())) d.fail(key, "the times must increase from row to row");
        t_.push_back(r[0]);
        y_.emplace_back(r.begin() + 1, r.end());
    }
}

Real TimeTable::value(Real t, std::size_t c) const {
    if (t <= t_.front()) return y_.front()[c];
    if (t >= t_.back()) return y_.back()[c];
    const std::size_t k = std::size_t(std::upper_bound(t_.begin(), t_.end(), t) - t_.begin()) - 1;
    const Real f = (t - t_[k]) / (t_[k + 1] - t_[k]);
    return y_[k][c] + f * (y_[k + 1][c] - y_[k][c]);
}

Real TimeTable::slope(Real t, std::size_t c) const {
    if (t < t_.front() || t >= t_.back()) return 0;
    const std::size_t k = std::size_t(std::upper_bound(t_.begin(), t_.end(), t) - t_.begin()) - 1;
    return (y_[k + 1][c] - y_[k][c]) / (t_[k + 1] - t_[k]);
}

Real TimeTable::primitive(Real t, std::size_t c) const {
    if (t <= t_.front()) return (t - t_.front()) * y_.front()[c];
    Real sum = 0;
    for (std::size_t k = 0; k + 1 < t_.size() && t > t_[k]; ++k) {
        const Real b = std::min(t, t_[k + 1]);
        sum += Real(0.5) * (b - t_[k]) * (y_[k][c] + value(b, c));  // the trapezoid is exact for a linear piece
    }
    if (t > t_.back()) sum += (t - t_.back()) * y_.back()[c];
    return sum;
}

Real TimeTable::integral(Real t, std::size_t c) const { return primitive(t, c) - primitive(0, c); }

}  // namespace sph
