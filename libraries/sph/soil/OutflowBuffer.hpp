#pragma once
// The outflow buffer of a two-phase case (constant/domain outflowBuffer): the
// liquid within it holds p = 0, the outlet's pressure, on the buffer's inner
// plane (pressures), at the rest density, and moves with the velocity of the
// liquid at its mirror point inside (a Shepard average over the liquid outside
// the buffer). The liquid at the outlet then keeps a full kernel support:
// without it the truncated support read as drained pores (theta < n, p floored
// at 0) over a kernel radius, half the sample at n = 0.1 (docs/theory.md).
#include "sph/core/Types.hpp"
#include "sph/neighbours/CellList.hpp"
#include "sph/particles/ParticleSet.hpp"

#include <cmath>
#include <vector>

namespace sph::soil {

template <int D, class K>
class OutflowBuffer {
public:
    bool empty() const { return inside_.empty(); }
    bool contains(std::size_t i) const { return !inside_.empty() && inside_[i]; }

    // Which liquid particles are in the buffer now, and their mirror points (nothing without a buffer).
    void mark(const ParticleSet<D>& L, const Box<D>& box) {
        if (box.outflowBuffer <= 0) return;
        inside_.assign(L.size(), 0);
        mirror_.resize(L.size());
        for (std::size_t i = 0; i < L.size(); ++i) inside_[i] = box.inOutflowBuffer(L.x[i], mirror_[i]);
    }

    // In place: a buffer particle takes the velocity at its mirror point, read from the liquid outside only.
    // h: the liquid's smoothing lengths, hMax their largest; cells built on L.x.
    void velocities(ParticleSet<D>& L, const CellList<D>& cells, const std::vector<Real>& h, Real hMax) const {
        if (empty()) return;
        const long N = static_cast<long>(L.size());
#pragma omp parallel for schedule(static)
        for (long i = 0; i < N; ++i)
            if (inside_[i]) atMirror(L, cells, h, hMax, i, [&](std::uint32_t j) { return L.v[j]; }, L.v[i]);
    }

    // p = 0 at the buffer's inner plane: a buffer particle takes minus the
    // pressure at its mirror point, so a linear pressure profile runs on through
    // the plane (a flat p = 0 in the buffer cut the gradient over the last
    // kernel radius: K 2-4 % low). Its density is the rest density nEff rho0:
    // the volumes m/rho of the sums tile space.
    void pressures(ParticleSet<D>& L, const CellList<D>& cells, const std::vector<Real>& h, Real hMax,
                   const std::vector<Real>& nEff, Real rho0) const {
        if (empty()) return;
        const long N = static_cast<long>(L.size());
#pragma omp parallel for schedule(static)
        for (long i = 0; i < N; ++i) {
            if (!inside_[i]) continue;
            Real pm = 0;
            atMirror(L, cells, h, hMax, i, [&](std::uint32_t j) { return L.p[j]; }, pm);
            L.p[i] = -pm;
            L.rho[i] = nEff[i] * rho0;
        }
    }

private:
    // Shepard average of f over the liquid outside the buffer, at buffer particle i's mirror point.
    template <class F, class T>
    void atMirror(const ParticleSet<D>& L, const CellList<D>& cells, const std::vector<Real>& h, Real hMax,
                  std::size_t i, F&& f, T& out) const {
        Real sumW = 0;
        T sum = out * Real(0);
        const Real hi = h[i];
        cells.forNeighbours(mirror_[i], L.x, K::supportFactor * Real(0.5) * (hi + hMax), [&](std::uint32_t j, const Vec<D>&, Real r2) {
            if (inside_[j]) return;
            const Real hij = Real(0.5) * (hi + h[j]);
            if (r2 >= K::supportFactor * K::supportFactor * hij * hij) return;
            const Real W = L.m[j] / L.rho[j] * K::W(std::sqrt(r2), hij);
            sumW += W;
            sum += W * f(j);
        });
        if (sumW > 0) out = sum / sumW;  // none found: keep the value
    }

    std::vector<char> inside_;    // 1: in the buffer (empty without one)
    std::vector<Vec<D>> mirror_;  // where a buffer particle reads its velocity and pressure
};

}  // namespace sph::soil
