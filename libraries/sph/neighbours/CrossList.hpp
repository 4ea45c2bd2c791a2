#pragma once
// Neighbours of each point of one set (queries) among another (targets), within
// r, in compressed rows: a row costs only its neighbours, so a tank's many dry
// wall particles or a liquid far from walls cost no memory. Built in two passes
// (count, then fill), for lists rebuilt rarely (a Verlet list's rebuilds).
// Neighbours are in index order.
#include "sph/neighbours/CellList.hpp"
#include "sph/neighbours/PeriodicImages.hpp"

#include <algorithm>
#include <cstdint>
#include <vector>

namespace sph {

template <int D>
class CrossList {
public:
    // `cells` must be built on `targets`.
    void build(const std::vector<Vec<D>>& queries, const std::vector<Vec<D>>& targets, const CellList<D>& cells, Real r) {
        build(queries, targets, cells, [r](std::size_t) { return r; });
    }

    // The same with a radius per query point, radiusOf(i).
    template <class RadiusOf>
    void build(const std::vector<Vec<D>>& queries, const std::vector<Vec<D>>& targets, const CellList<D>& cells, RadiusOf&& radiusOf) {
        const long N = long(queries.size());
        offset_.assign(N + 1, 0);
        images_.setBox(cells.box());
#pragma omp parallel for schedule(static)
        for (long i = 0; i < N; ++i) {
            std::uint32_t c = 0;
            const Real r = radiusOf(std::size_t(i)), r2max = r * r;
            if (!(r > 0)) continue;  // an empty row (a parallel run's ghost)
            cells.forCandidates(queries[i], targets, r, [&](std::uint32_t, const Vec<D>&, Real r2) { c += std::uint32_t(r2 < r2max); });
            offset_[i + 1] = c;
        }
        for (long i = 0; i < N; ++i) offset_[i + 1] += offset_[i];
        entry_.resize(offset_[N]);
#pragma omp parallel for schedule(static)
        for (long i = 0; i < N; ++i) {
            Entry* row = entry_.data() + offset_[i];
            std::uint32_t c = 0;
            const Real r = radiusOf(std::size_t(i)), r2max = r * r;
            if (!(r > 0)) continue;
            cells.forCandidates(queries[i], targets, r, [&](std::uint32_t j, const Vec<D>& xij, Real r2) {
                if (r2 < r2max) row[c++] = {j, images_.any() ? images_.code(queries[i] - targets[j] - xij) : PeriodicImages<D>::zero};
            });
            std::sort(row, row + c, byTarget);
        }
    }

    // The queries were renumbered: new query k is old query order[k]. The rows
    // move with them; their contents (target indices) stay valid.
    void permuteQueries(const std::vector<std::uint32_t>& order) {
        const std::size_t N = order.size();
        std::vector<std::size_t> offset(N + 1, 0);
        for (std::size_t k = 0; k < N; ++k) offset[k + 1] = offset[k] + (offset_[order[k] + 1] - offset_[order[k]]);
        std::vector<Entry> entry(entry_.size());
        for (std::size_t k = 0; k < N; ++k)
            std::copy(entry_.begin() + offset_[order[k]], entry_.begin() + offset_[order[k] + 1], entry.begin() + offset[k]);
        offset_.swap(offset);
        entry_.swap(entry);
    }

    // The targets were renumbered (new target k is old target order[k]): the
    // entries take the new numbers, each row in index order again.
    void permuteTargets(const std::vector<std::uint32_t>& order) {
        std::vector<std::uint32_t> inv(order.size());
        for (std::size_t k = 0; k < order.size(); ++k) inv[order[k]] = std::uint32_t(k);
        const long N = long(offset_.size()) - 1;
#pragma omp parallel for schedule(static)
        for (long i = 0; i < N; ++i) {
            Entry* b = entry_.data() + offset_[i];
            Entry* e = entry_.data() + offset_[i + 1];
            for (Entry* q = b; q != e; ++q) q->j = inv[q->j];
            std::sort(b, e, byTarget);
        }
    }

    // Row i's entries are begin(i) ... begin(i + 1) - 1, in the order forEach visits them.
    std::size_t begin(std::size_t i) const { return offset_[i]; }
    std::size_t entries() const { return entry_.size(); }
    std::size_t rows() const { return offset_.empty() ? 0 : offset_.size() - 1; }
    static constexpr std::size_t none = std::size_t(-1);
    // The periodic image of entry k (PeriodicImages<D>::zero: none).
    std::uint8_t image(std::size_t k) const { return entry_[k].image; }
    // Calls f(k, j) for every entry k of row i, target j (no geometry).
    template <class F>
    void forEachEntry(std::size_t i, F&& f) const {
        for (std::size_t k = offset_[i], e = offset_[i + 1]; k < e; ++k) f(k, entry_[k].j);
    }

    // Calls f(j, xij, r2), xij = queries[i] - targets[j], for every listed neighbour of i.
    template <class F>
    void forEach(std::size_t i, const std::vector<Vec<D>>& queries, const std::vector<Vec<D>>& targets, F&& f) const {
        const Vec<D> xi = queries[i];
        for (std::size_t k = offset_[i], e = offset_[i + 1]; k < e; ++k) {
            const std::uint32_t j = entry_[k].j;
            const Vec<D> xij = images_.any() ? Vec<D>(xi - targets[j] - images_.shift(entry_[k].image)) : Vec<D>(xi - targets[j]);
            f(j, xij, xij.squaredNorm());
        }
    }

    // The same, skipping targets at or beyond targets.size(): a parallel run's
    // ghosts, listed at the build and dropped between steps.
    template <class F>
    void forEachPresent(std::size_t i, const std::vector<Vec<D>>& queries, const std::vector<Vec<D>>& targets, F&& f) const {
        const Vec<D> xi = queries[i];
        const std::size_t n = targets.size();
        for (std::size_t k = offset_[i], e = offset_[i + 1]; k < e; ++k) {
            const std::uint32_t j = entry_[k].j;
            if (j >= n) continue;
            const Vec<D> xij = images_.any() ? Vec<D>(xi - targets[j] - images_.shift(entry_[k].image)) : Vec<D>(xi - targets[j]);
            f(j, xij, xij.squaredNorm());
        }
    }

private:
    struct Entry {
        std::uint32_t j;
        std::uint8_t image;
    };
    // Rows in target order, two images of one target by their image (PeriodicImages.hpp).
    static bool byTarget(const Entry& a, const Entry& b) { return a.j < b.j || (a.j == b.j && a.image < b.image); }
    PeriodicImages<D> images_;
    std::vector<std::size_t> offset_;
    std::vector<Entry> entry_;
};

}  // namespace sph
