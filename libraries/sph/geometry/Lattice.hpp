#pragma once
// The one particle lattice every region uses: points at (k + 1/2) dp for integer
// k on each axis. A shared lattice makes regions line up, puts the first wall
// layer dp/2 outside a face aligned with a multiple of dp (fluid-wall gap dp),
// and lets overlaps be found by integer index instead of a distance search.
#include "sph/core/Types.hpp"

#include <array>
#include <cmath>
#include <cstddef>
#include <functional>

namespace sph {

// Axis-aligned bounding box.
template <int D>
struct Aabb {
    Vec<D> lo = Vec<D>::Zero();
    Vec<D> hi = Vec<D>::Zero();
};

using LatticeKey = std::array<long long, 3>;  // unused components stay 0 in 2D

struct LatticeKeyHash {
    std::size_t operator()(const LatticeKey& k) const {
        std::size_t h = 1469598103934665603ull;
        for (long long c : k) h = (h ^ static_cast<std::size_t>(c)) * 1099511628211ull;
        return h;
    }
};

// A tolerance far below dp so that a bound lying exactly on a lattice point
// behaves as half-open [lo, hi) despite rounding.
inline Real latticeTolerance(Real dp) { return 1e-9 * dp; }

// Index range [first, last] of the lattice points in [lo, hi) along one axis.
inline long long latticeFirst(Real lo, Real dp) { return static_cast<long long>(std::ceil(lo / dp - 0.5 - 1e-9)); }
inline long long latticeLast(Real hi, Real dp) { return static_cast<long long>(std::ceil(hi / dp - 0.5 - 1e-9)) - 1; }

// Calls fn(key, x) for every lattice point of the box [lo, hi).
template <int D, class Fn>
void forEachLatticePoint(const Aabb<D>& box, Real dp, Fn&& fn) {
    long long first[3] = {0, 0, 0}, last[3] = {0, 0, 0};
    for (int d = 0; d < D; ++d) {
        first[d] = latticeFirst(box.lo[d], dp);
        last[d] = latticeLast(box.hi[d], dp);
        if (last[d] < first[d]) return;
    }
    LatticeKey k{0, 0, 0};
    Vec<D> x;
    for (k[2] = first[2]; k[2] <= last[2]; ++k[2])
        for (k[1] = first[1]; k[1] <= last[1]; ++k[1])
            for (k[0] = first[0]; k[0] <= last[0]; ++k[0]) {
                for (int d = 0; d < D; ++d) x[d] = (Real(k[d]) + 0.5) * dp;
                fn(k, x);
            }
}

}  // namespace sph
