#pragma once
// Which periodic image of a neighbour a list entry means, in one byte: -1, 0
// or +1 periods per axis (the support is shorter than the box on periodic
// axes in every case the solvers accept), coded base 3. Where a list's radius
// passes half the period a row can hold two images of one neighbour: the lists
// order such entries by their image, so that sums do not depend on the build.
#include "sph/neighbours/CellList.hpp"

#include <cmath>
#include <cstdint>

namespace sph {

template <int D>
class PeriodicImages {
public:
    static constexpr std::uint8_t zero = D == 2 ? 4 : 13;  // code of (0, 0[, 0])

    void setBox(const Box<D>& box) {
        any_ = false;
        for (int d = 0; d < D; ++d) {
            period_[d] = box.periodic[d] ? box.hi[d] - box.lo[d] : 0;
            any_ = any_ || box.periodic[d];
        }
    }
    bool any() const { return any_; }

    // The code of the shift s (a whole number of periods per axis).
    std::uint8_t code(const Vec<D>& s) const {
        int c = 0, mul = 1;
        for (int d = 0; d < D; ++d) {
            const int q = period_[d] > 0 ? int(std::lround(s[d] / period_[d])) : 0;
            c += (q + 1) * mul;
            mul *= 3;
        }
        return std::uint8_t(c);
    }
    // The code of -s: the image that the other particle of the pair sees.
    static std::uint8_t opposite(std::uint8_t c) { return std::uint8_t(2 * zero - c); }
    Vec<D> shift(std::uint8_t c) const {
        Vec<D> s;
        for (int d = 0; d < D; ++d) { s[d] = Real(int(c % 3) - 1) * period_[d]; c /= 3; }
        return s;
    }

private:
    bool any_ = false;
    Vec<D> period_ = Vec<D>::Zero();
};

}  // namespace sph
