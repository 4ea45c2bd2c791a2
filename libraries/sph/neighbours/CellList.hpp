#pragma once
// Cell-linked list: O(N) neighbour search by counting sort of particles into a
// uniform grid of cells (as wide as the search radius, or a fraction of it: a finer grid reads
// fewer candidates, several cells deep). Periodic axes wrap,
// with the image shift applied once per visited cell, not per pair.
#include "sph/core/Types.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

namespace sph {

template <int D>
struct Box {
    Vec<D> lo = Vec<D>::Zero();
    Vec<D> hi = Vec<D>::Zero();
    std::array<bool, D> periodic{};
    // Open faces (2d: min side, 2d+1: max side of axis d): particles leaving
    // through them are removed as outflow, not reported as lost.
    std::array<bool, 2 * D> outflow{};
    bool leavesThroughOutflow(const Vec<D>& x) const {
        bool any = false;
        for (int d = 0; d < D; ++d) {
            if (periodic[d]) continue;
            if (x[d] < lo[d]) { if (!outflow[2 * d]) return false; any = true; }
            if (x[d] > hi[d]) { if (!outflow[2 * d + 1]) return false; any = true; }
        }
        return any;
    }
    // Open-boundary buffer (soilWaterSph): the liquid within this distance of an
    // outflow face holds p = 0 on the buffer's inner plane and moves with the
    // flow just inside it, so the liquid at the outlet keeps a full kernel support.
    Real outflowBuffer = 0;
    // Whether x lies in the buffer; if so, mirror holds x reflected across the
    // buffer's inner plane (where the velocity is read).
    bool inOutflowBuffer(const Vec<D>& x, Vec<D>& mirror) const {
        if (outflowBuffer <= 0) return false;
        for (int d = 0; d < D; ++d) {
            if (periodic[d]) continue;
            if (outflow[2 * d] && x[d] < lo[d] + outflowBuffer) {
                mirror = x;
                mirror[d] = 2 * (lo[d] + outflowBuffer) - x[d];
                return true;
            }
            if (outflow[2 * d + 1] && x[d] > hi[d] - outflowBuffer) {
                mirror = x;
                mirror[d] = 2 * (hi[d] - outflowBuffer) - x[d];
                return true;
            }
        }
        return false;
    }
    bool contains(const Vec<D>& x) const {
        for (int d = 0; d < D; ++d)
            if (!periodic[d] && (x[d] < lo[d] || x[d] > hi[d])) return false;
        return true;
    }
    // Brings a position back into the box along periodic axes.
    void wrap(Vec<D>& x) const {
        for (int d = 0; d < D; ++d) {
            if (!periodic[d]) continue;
            const Real L = hi[d] - lo[d];
            if (x[d] < lo[d]) x[d] += L;
            else if (x[d] >= hi[d]) x[d] -= L;
        }
    }
};

template <int D>
class CellList {
public:
    void setGrid(const Box<D>& box, Real minCellSize) {
        box_ = box;
        numCells_ = 1;
        for (int d = 0; d < D; ++d) {
            const Real L = box.hi[d] - box.lo[d];
            int n = std::max(1, static_cast<int>(std::floor(L / minCellSize)));
            // Cells must not be smaller than minCellSize, periodic axes included:
            // with 1 or 2 cells on a periodic axis a cell is visited once per image
            // shift (different shifts, so no pair twice), whereas forcing 3 cells
            // on an axis shorter than 3 minCellSize made them too small and lost pairs.
            n_[d] = n;
            size_[d] = L / n;
            inv_[d] = 1 / size_[d];
            numCells_ *= n;
        }
    }

    const Box<D>& box() const { return box_; }

    // Counting sort of particle indices by cell; order() lists them cell by cell.
    void build(const std::vector<Vec<D>>& x) {
        const std::size_t N = x.size();
        cellOf_.resize(N);
        start_.assign(numCells_ + 1, 0);
        for (std::size_t i = 0; i < N; ++i) {
            cellOf_[i] = cellIndex(x[i]);
            ++start_[cellOf_[i] + 1];
        }
        for (std::size_t c = 0; c < numCells_; ++c) start_[c + 1] += start_[c];
        order_.resize(N);
        std::vector<std::uint32_t> fill(start_.begin(), start_.end() - 1);
        for (std::size_t i = 0; i < N; ++i) order_[fill[cellOf_[i]]++] = static_cast<std::uint32_t>(i);
    }

    const std::vector<std::uint32_t>& order() const { return order_; }

    // Calls f(j, xij, r2) for every particle j of the built set within r of xi,
    // where xij = xi - xj (periodic image included). The particle itself is included.
    template <class F>
    void forNeighbours(const Vec<D>& xi, const std::vector<Vec<D>>& xj, Real r, F&& f) const {
        const Real r2max = r * r;
        forCandidates(xi, xj, r, [&](std::uint32_t j, const Vec<D>& xij, Real r2) {
            if (r2 < r2max) f(j, xij, r2);
        });
    }

    // Calls f(j, xij, r2) for every particle of the cells within reach r,
    // without the distance test (for branch-free callers such as NeighbourList).
    // The cells are visited in index order; a row of cells along x that does
    // not wrap is one contiguous run of order(), read as one range.
    template <class F>
    void forCandidates(const Vec<D>& xi, const std::vector<Vec<D>>& xj, Real r, F&& f) const {
        std::array<int, D> c;
        for (int d = 0; d < D; ++d) c[d] = cellCoord(xi[d], d);
        auto visit = [&](std::size_t first, std::size_t last, const Vec<D>& shift) {  // cells first ... last
            for (std::uint32_t k = start_[first], e = start_[last + 1]; k < e; ++k) {
                const std::uint32_t j = order_[k];
                const Vec<D> xij = xi - xj[j] - shift;
                f(j, xij, xij.squaredNorm());
            }
        };
        // Cells as far as r reaches (one ring when r <= cell size; more for a
        // finer grid, or for particles whose smoothing length exceeds the grid's).
        std::array<int, D> k;
        for (int d = 0; d < D; ++d) k[d] = std::max(1, static_cast<int>(std::ceil(r * inv_[d] - Real(1e-9))));
        const bool xRun = c[0] - k[0] >= 0 || !box_.periodic[0];
        const bool xRunHi = c[0] + k[0] < n_[0] || !box_.periodic[0];
        const int x0 = std::max(0, c[0] - k[0]), x1 = std::min(n_[0] - 1, c[0] + k[0]);
        std::array<int, D> nc;
        Vec<D> shift;
        auto row = [&](std::size_t base) {  // the cells along x at offset base
            if (xRun && xRunHi) {
                shift[0] = 0;
                visit(base + x0, base + x1, shift);
                return;
            }
            for (int ox = -k[0]; ox <= k[0]; ++ox) {
                if (!axis(c[0] + ox, 0, nc[0], shift[0])) continue;
                visit(base + nc[0], base + nc[0], shift);
            }
        };
        if constexpr (D == 2) {
            for (int oy = -k[1]; oy <= k[1]; ++oy) {
                if (!axis(c[1] + oy, 1, nc[1], shift[1])) continue;
                row(std::size_t(n_[0]) * nc[1]);
            }
        } else {
            for (int oz = -k[2]; oz <= k[2]; ++oz) {
                if (!axis(c[2] + oz, 2, nc[2], shift[2])) continue;
                for (int oy = -k[1]; oy <= k[1]; ++oy) {
                    if (!axis(c[1] + oy, 1, nc[1], shift[1])) continue;
                    row(std::size_t(n_[0]) * (nc[1] + std::size_t(n_[1]) * nc[2]));
                }
            }
        }
    }

private:
    int cellCoord(Real xd, int d) const {
        const int k = static_cast<int>(std::floor((xd - box_.lo[d]) * inv_[d]));
        return std::clamp(k, 0, n_[d] - 1);
    }
    std::size_t cellIndex(const Vec<D>& x) const {
        std::size_t idx = 0, stride = 1;
        for (int d = 0; d < D; ++d) {
            idx += stride * cellCoord(x[d], d);
            stride *= n_[d];
        }
        return idx;
    }
    // Maps a neighbour cell coordinate onto the grid; false if it lies outside a wall-bounded axis.
    bool axis(int k, int d, int& out, Real& shift) const {
        shift = 0;
        if (k >= 0 && k < n_[d]) { out = k; return true; }
        if (!box_.periodic[d]) return false;
        // Periodic image q periods away (several when the reach spans the box).
        const int q = k >= 0 ? k / n_[d] : -((-k + n_[d] - 1) / n_[d]);
        out = k - q * n_[d];
        shift = q * (box_.hi[d] - box_.lo[d]);
        return true;
    }

    Box<D> box_;
    std::array<int, D> n_{};
    Vec<D> size_ = Vec<D>::Zero(), inv_ = Vec<D>::Zero();
    std::size_t numCells_ = 0;
    std::vector<std::uint32_t> cellOf_, start_, order_;
};

}  // namespace sph
