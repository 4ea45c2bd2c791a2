#pragma once
// Per-step list of each particle's neighbours within the support, built once
// from the cell list and shared by the density and force loops. The distance
// test over all cell candidates is an unpredictable branch (two of three fail
// in a disordered flow); doing it once per step instead of once per loop is
// the gain (docs/performance.md). Order = cell traversal order, so the sums are
// the same, bit for bit, as a direct cell-list loop.
#include "sph/neighbours/CellList.hpp"

#include <cmath>
#include <algorithm>
#include <cstdint>
#include <vector>

namespace sph {

template <int D>
class NeighbourList {
public:
    // Neighbours j != i of every particle of `x` within r, from `cells` built on x.
    void build(const std::vector<Vec<D>>& x, const CellList<D>& cells, Real r) {
        build(x, cells, [r](std::size_t) { return r; });
    }

    // The same with a radius per particle, radiusOf(i) (per-particle smoothing lengths).
    template <class RadiusOf>
    void build(const std::vector<Vec<D>>& x, const CellList<D>& cells, RadiusOf&& radiusOf) {
        const Box<D>& box = cells.box();
        periodic_ = false;
        for (int d = 0; d < D; ++d) {
            period_[d] = box.periodic[d] ? box.hi[d] - box.lo[d] : 0;
            periodic_ = periodic_ || box.periodic[d];
        }
        const std::size_t N = x.size();
        count_.assign(N, 0);
        for (;;) {
            j_.resize(N * (cap_ + 1));  // one spare slot per particle for the branch-free append
            image_.resize(N * (cap_ + 1));
            long overflow = 0;
#pragma omp parallel for schedule(static) reduction(+ : overflow)
            for (long i = 0; i < long(N); ++i) {
                std::uint32_t c = 0;
                const std::size_t base = std::size_t(i) * (cap_ + 1);
                const Real r = radiusOf(std::size_t(i)), r2max = r * r;
                // Branch-free append: every candidate is written, the count
                // advances only for a neighbour (the slot past the end is spare).
                cells.forCandidates(x[i], x, r, [&](std::uint32_t j, const Vec<D>& xij, Real r2) {
                    const std::uint32_t slot = std::min(c, cap_);
                    j_[base + slot] = j;
                    image_[base + slot] = periodic_ ? imageCode(x[i] - x[j] - xij) : std::uint8_t(zeroImage);
                    c += std::uint32_t((r2 < r2max) & (j != std::uint32_t(i)));
                });
                count_[i] = c;
                if (c > cap_) ++overflow;
            }
            if (!overflow) return;
            cap_ *= 2;  // rare: a compressed region; rebuild with room
        }
    }

    // Calls f(j, xij, r2) for every listed neighbour of i (no distance test left).
    template <class F>
    void forEach(std::size_t i, const std::vector<Vec<D>>& x, F&& f) const {
        const std::size_t base = i * (cap_ + 1);
        const Vec<D> xi = x[i];
        for (std::uint32_t k = 0, n = count_[i]; k < n; ++k) {
            const std::uint32_t j = j_[base + k];
            const Vec<D> xij = xi - x[j] - shift(image_[base + k]);
            f(j, xij, xij.squaredNorm());
        }
    }

private:
    // Images are -1, 0, +1 periods per axis (the support is shorter than the box
    // on periodic axes in every case the solvers accept), coded base 3.
    std::uint8_t imageCode(const Vec<D>& s) const {
        int code = 0, mul = 1;
        for (int d = 0; d < D; ++d) {
            const int q = period_[d] > 0 ? int(std::lround(s[d] / period_[d])) : 0;
            code += (q + 1) * mul;
            mul *= 3;
        }
        return std::uint8_t(code);
    }
    Vec<D> shift(std::uint8_t code) const {
        Vec<D> s;
        for (int d = 0; d < D; ++d) { s[d] = Real(int(code % 3) - 1) * period_[d]; code /= 3; }
        return s;
    }

    static constexpr int zeroImage = D == 2 ? 4 : 13;  // code of (0, 0[, 0])
    std::uint32_t cap_ = D == 2 ? 48 : 160;
    bool periodic_ = false;
    Vec<D> period_ = Vec<D>::Zero();
    std::vector<std::uint32_t> count_, j_;
    std::vector<std::uint8_t> image_;
};

}  // namespace sph
