#pragma once
// Per-step list of each particle's neighbours within the support, built once
// from the cell list and shared by the density and force loops. The distance
// test over all cell candidates is an unpredictable branch (two of three fail
// in a disordered flow); doing it once per step instead of once per loop is
// the gain (docs/performance.md). Order = cell traversal order, so the sums are
// the same, bit for bit, as a direct cell-list loop.
#include "sph/neighbours/CellList.hpp"
#include "sph/neighbours/PeriodicImages.hpp"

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
        fill(x, cells, radiusOf);
    }

    // Puts each particle's neighbours in index order, so that sums over them do
    // not depend on the cell traversal (VerletList: results independent of when
    // the list was built). Insertion sort: after a cell-order sort of the
    // particles the lists are nearly sorted already.
    void sortByIndex() {
        const long N = long(count_.size());
#pragma omp parallel for schedule(static)
        for (long i = 0; i < N; ++i) {
            std::uint32_t* j = &j_[start_[i]];
            std::uint8_t* im = &image_[start_[i]];
            for (std::uint32_t a = 1, n = count_[i]; a < n; ++a) {
                const std::uint32_t jv = j[a];
                const std::uint8_t iv = im[a];
                std::uint32_t b = a;
                // Two images of one neighbour (a list radius past half the period) by their image.
                for (; b > 0 && (j[b - 1] > jv || (j[b - 1] == jv && im[b - 1] > iv)); --b) { j[b] = j[b - 1]; im[b] = im[b - 1]; }
                j[b] = jv;
                im[b] = iv;
            }
        }
    }

    // Makes the list symmetric for the rows below `rows`: where row i holds j,
    // row j (j < rows) holds i too, with the opposite image; rows from `rows`
    // on end empty (a parallel run's ghosts, which are only searched from).
    // Built for each particle's own support, a pair within the larger of the
    // two is then in both rows, so a pair loop that tests (h_i + h_j)/2 sees
    // every pair it needs without a list radius set by the largest h of all
    // (which listed 2.7 times the pairs the loops used in a 3D soil at
    // n = 0.12). Rows stay in index order (sortByIndex), so sums do not depend
    // on which side found a pair. Call after sortByIndex.
    void symmetrize(std::size_t rows) {
        const std::size_t N = count_.size();
        rows = std::min(rows, N);
        struct Add { std::uint32_t row, j; std::uint8_t image; };
        std::vector<Add> add;
#pragma omp parallel
        {
            std::vector<Add> mine;
#pragma omp for schedule(static) nowait
            for (long li = 0; li < long(N); ++li) {
                const std::uint32_t i = std::uint32_t(li);
                for (std::uint32_t a = 0; a < count_[i]; ++a) {
                    const std::uint32_t j = j_[start_[i] + a];
                    if (j >= rows) continue;
                    const std::uint8_t back = image_.empty() ? PeriodicImages<D>::zero : PeriodicImages<D>::opposite(image_[start_[i] + a]);
                    if (!holds(j, i, back)) mine.push_back({j, i, back});
                }
            }
#pragma omp critical
            add.insert(add.end(), mine.begin(), mine.end());
        }
        std::vector<std::uint32_t> extra(N, 0);
        for (const auto& e : add) ++extra[e.row];
        std::uint32_t need = 0;
        for (std::size_t k = 0; k < rows; ++k) need = std::max(need, count_[k] + extra[k]);
        if (need > cap_) grow(need);
        for (const auto& e : add) {
            const std::size_t at = start_[e.row] + count_[e.row]++;
            j_[at] = e.j;
            if (!image_.empty()) image_[at] = e.image;
        }
        for (std::size_t k = rows; k < N; ++k) count_[k] = 0;
        sortByIndex();
        double total = 0;
        for (std::size_t k = 0; k < N; ++k) total += count_[k];
        total_ = total;
    }

    // The particles were renumbered (new particle k is old particle order[k],
    // positions unchanged): the rows move with them and the neighbours take
    // their new numbers, in index order again. The list stays the one built,
    // for the same pairs, without a cell search. In place (the rows follow the
    // permutation's cycles through one spare row), so that the peak memory is
    // the list's own; false (nothing done) for a list of packed rows.
    bool permute(const std::vector<std::uint32_t>& order) {
        const std::size_t N = count_.size(), stride = std::size_t(cap_) + 1;
        if (order.size() != N || start_.size() != N + 1 || start_[N] != N * stride) return false;
        std::vector<std::uint32_t> inv(N), rowJ(stride);
        std::vector<std::uint8_t> rowImage(image_.empty() ? 0 : stride), done(N, 0);
        for (std::size_t k = 0; k < N; ++k) inv[order[k]] = std::uint32_t(k);
        // Row k takes old row order[k]: walk each cycle k -> order[k] -> ...
        for (std::size_t first = 0; first < N; ++first) {
            if (done[first]) continue;
            std::copy_n(&j_[first * stride], stride, rowJ.begin());
            if (!image_.empty()) std::copy_n(&image_[first * stride], stride, rowImage.begin());
            const std::uint32_t firstCount = count_[first];
            std::size_t k = first;
            for (;;) {
                done[k] = 1;
                const std::size_t from = order[k];
                if (from == first) break;
                std::copy_n(&j_[from * stride], stride, &j_[k * stride]);
                if (!image_.empty()) std::copy_n(&image_[from * stride], stride, &image_[k * stride]);
                count_[k] = count_[from];
                k = from;
            }
            std::copy_n(rowJ.begin(), stride, &j_[k * stride]);
            if (!image_.empty()) std::copy_n(rowImage.begin(), stride, &image_[k * stride]);
            count_[k] = firstCount;
        }
        const long n = long(N);
#pragma omp parallel for schedule(static)
        for (long k = 0; k < n; ++k) {
            std::uint32_t* j = &j_[std::size_t(k) * stride];
            for (std::uint32_t a = 0; a < count_[k]; ++a) j[a] = inv[j[a]];
        }
        sortByIndex();
        return true;
    }

    // The pairs of `wide` (built on the same positions for a larger radius) that
    // are now closer than r, in wide's order: a Verlet list's exact pairs of this step.
    // Rows are packed to wide's counts, not its fixed stride: the pair loops
    // stream this list twice a step, and at 1e6 particles that traffic shows.
    void selectWithin(const NeighbourList& wide, const std::vector<Vec<D>>& x, Real r) {
        images_ = wide.images_;
        cap_ = wide.cap_;
        const std::size_t N = wide.count_.size();
        count_.resize(N);
        start_.resize(N + 1);
        start_[0] = 0;
        for (std::size_t i = 0; i < N; ++i) start_[i + 1] = start_[i] + wide.count_[i] + 1;  // + the spare slot
        j_.resize(start_[N]);
        image_.resize(images_.any() ? start_[N] : 0);
        const Real r2max = r * r;
        const long n = long(N);
        double total = 0;
#pragma omp parallel for schedule(static) reduction(+ : total)
        for (long i = 0; i < n; ++i) {
            const std::size_t base = start_[i];
            const std::uint32_t* wj = &wide.j_[wide.start_[i]];
            std::uint32_t* oj = &j_[base];
            std::uint32_t c = 0;
            const std::uint32_t n = wide.count_[i];
            if (!images_.any()) {  // images are all zero: no image to copy
                const Vec<D> xi = x[i];
                for (std::uint32_t k = 0; k < n; ++k) {
                    const std::uint32_t j = wj[k];
                    oj[c] = j;  // branch-free: written always, kept if within r
                    c += std::uint32_t((xi - x[j]).squaredNorm() < r2max);
                }
            } else {
                std::uint8_t* oi = &image_[base];
                const std::uint8_t* wi = &wide.image_[wide.start_[i]];
                wide.forEach(std::size_t(i), x, [&, k = std::uint32_t(0)](std::uint32_t j, const Vec<D>&, Real r2) mutable {
                    oj[c] = j;
                    oi[c] = wi[k++];
                    c += std::uint32_t(r2 < r2max);
                });
            }
            count_[i] = c;
            total += c;
        }
        total_ = total;
    }

    std::size_t size() const { return count_.size(); }
    // All listed pairs (each counted from both sides), summed when the list was made.
    double pairs() const { return total_; }

    // Calls f(j, xij, r2) for every listed neighbour of i (no distance test left).
    template <class F>
    void forEach(std::size_t i, const std::vector<Vec<D>>& x, F&& f) const {
        const std::size_t base = start_[i];
        const Vec<D> xi = x[i];
        const std::uint32_t n = count_[i];
        if (!images_.any()) {  // no image shift to decode: the common, walled case
            for (std::uint32_t k = 0; k < n; ++k) {
                const std::uint32_t j = j_[base + k];
                const Vec<D> xij = xi - x[j];
                f(j, xij, xij.squaredNorm());
            }
            return;
        }
        for (std::uint32_t k = 0; k < n; ++k) {
            const std::uint32_t j = j_[base + k];
            const Vec<D> xij = xi - x[j] - images_.shift(image_[base + k]);
            f(j, xij, xij.squaredNorm());
        }
    }

private:
    // Whether row r holds neighbour j with this image (rows in index order).
    bool holds(std::uint32_t r, std::uint32_t j, std::uint8_t image) const {
        const std::uint32_t* b = &j_[start_[r]];
        const std::uint32_t* e = b + count_[r];
        for (const std::uint32_t* it = std::lower_bound(b, e, j); it != e && *it == j; ++it)
            if (image_.empty() || image_[start_[r] + std::size_t(it - b)] == image) return true;
        return false;
    }
    // Wider rows (fixed stride cap + 1), the entries kept.
    void grow(std::uint32_t need) {
        const std::size_t N = count_.size();
        std::uint32_t cap = cap_;
        while (cap < need) cap *= 2;
        std::vector<std::uint32_t> j(N * (cap + 1));
        std::vector<std::uint8_t> im(image_.empty() ? 0 : N * (cap + 1));
        for (std::size_t k = 0; k < N; ++k) {
            std::copy_n(&j_[start_[k]], count_[k], &j[k * (cap + 1)]);
            if (!im.empty()) std::copy_n(&image_[start_[k]], count_[k], &im[k * (cap + 1)]);
        }
        j_.swap(j);
        image_.swap(im);
        cap_ = cap;
        for (std::size_t k = 0; k <= N; ++k) start_[k] = k * (cap_ + 1);
    }

    template <class RadiusOf>
    void fill(const std::vector<Vec<D>>& x, const CellList<D>& cells, RadiusOf&& radiusOf) {
        const Box<D>& box = cells.box();
        images_.setBox(box);
        const bool periodic = images_.any();
        const std::size_t N = x.size();
        count_.assign(N, 0);
        for (;;) {
            j_.resize(N * (cap_ + 1));  // one spare slot per particle for the branch-free append
            image_.resize(N * (cap_ + 1));
            start_.resize(N + 1);
            for (std::size_t i = 0; i <= N; ++i) start_[i] = i * (cap_ + 1);
            long overflow = 0;
            double total = 0;
#pragma omp parallel for schedule(static) reduction(+ : overflow, total)
            for (long i = 0; i < long(N); ++i) {
                std::uint32_t c = 0;
                const std::size_t base = std::size_t(i) * (cap_ + 1);
                const Real r = radiusOf(std::size_t(i)), r2max = r * r;
                if (!(r > 0)) { count_[i] = 0; continue; }  // a row nobody reads (a parallel run's ghost)
                // Branch-free append: every candidate is written, the count
                // advances only for a neighbour (the slot past the end is spare).
                cells.forCandidates(x[i], x, r, [&](std::uint32_t j, const Vec<D>& xij, Real r2) {
                    const std::uint32_t slot = std::min(c, cap_);
                    j_[base + slot] = j;
                    image_[base + slot] = periodic ? images_.code(x[i] - x[j] - xij) : PeriodicImages<D>::zero;
                    c += std::uint32_t((r2 < r2max) & (j != std::uint32_t(i)));
                });
                count_[i] = c;
                total += c;
                if (c > cap_) ++overflow;
            }
            total_ = total;
            if (!overflow) return;
            cap_ *= 2;  // rare: a compressed region; rebuild with room
        }
    }

    std::uint32_t cap_ = D == 2 ? 48 : 160;
    PeriodicImages<D> images_;
    std::vector<std::uint32_t> count_, j_;
    std::vector<std::size_t> start_;  // where row i begins in j_ and image_
    double total_ = 0;
    std::vector<std::uint8_t> image_;
};

}  // namespace sph
