#pragma once
// Neighbour list with a skin (Verlet 1967): built for the radius r + skin and
// reused until some particle has moved half the skin since the build, so every
// pair now closer than r is still listed. Each step the pairs now within r are
// selected from it, a cheap pass over the list instead of a cell search.
//
// Each particle's neighbours are kept in index order, so the sums do not depend
// on when the list was built: the results are the same, bit for bit, for any
// skin (skin 0 rebuilds every step), and a restart reproduces a run that did not stop.
#include "sph/core/Reorder.hpp"
#include "sph/neighbours/NeighbourList.hpp"

#include <algorithm>
#include <cmath>

namespace sph {

template <int D>
class VerletList {
public:
    // The list radius r plus the skin (a length); the list keeps its own cells,
    // a third of that radius wide and built only when the list is: a build then
    // reads (7/9)^D of the candidates of cells one radius wide (0.47 in 3D), and
    // the lists come out the same (they are put in index order). Measured on
    // the 3D dam break: halves 1.17x faster searches than whole cells, thirds
    // 1.10x faster than halves, quarters slower again (more cells to visit).
    void setGrid(const Box<D>& box, Real r, Real skin) {
        r_ = r;
        skin_ = skin;
        cells_.setGrid(box, (r + skin) / cellsPerRadius);
    }
    Real skin() const { return skin_; }

    // Makes the list valid for positions x: rebuilds it when forced (the
    // particles were renumbered) or when the largest displacement since the
    // last build exceeds skin/2, then selects this step's exact pairs (no
    // kernel evaluations wasted on the skin). Returns true if it rebuilt.
    // Particles from `rows` on (a parallel run's ghosts) are neighbours only: their own rows stay empty.
    // With `decided` the caller has made the displacement check itself (all
    // processes of a parallel run decide together), so `force` alone decides.
    bool update(const std::vector<Vec<D>>& x, bool force, std::size_t rows = std::size_t(-1), bool decided = false) {
        const Real r = r_, none = -skin_;
        const bool rebuilt = rebuildIfNeeded(x, [r, rows, none](std::size_t i) { return i < rows ? r : none; }, force, decided);
        perParticle_ = false;
        if (skin_ > 0) exact_.selectWithin(wide_, x, r_);
        pairSum_ += (skin_ > 0 ? exact_ : wide_).pairs();
        particleSteps_ += double(std::min(rows, x.size()));
        return rebuilt;
    }

    // The particles were renumbered (new k is old order[k], positions as they
    // were): the list follows them instead of being built again, and stays
    // valid while they move less than half the skin from the last build.
    // Returns false (nothing done: build it) if the list is not of this set.
    bool permute(const std::vector<std::uint32_t>& order) {
        if (order.size() != x0_.size() || wide_.size() != x0_.size() || !wide_.permute(order)) return false;
        reorder(x0_, order);
        reorder(radius0_, order);
        return true;
    }

    // The cells of the last build ((r + skin) / cellsPerRadius wide), for lists of other sets against these particles.
    const CellList<D>& cells() const { return cells_; }
    Real radius() const { return r_ + skin_; }

    // Per-particle radii, each particle's own support (adaptive h; the cells
    // sized for the base radius plus the skin, see setGrid): lists each pair
    // within the larger of its two radii plus the skin, in both rows
    // (NeighbourList::symmetrize), for the rows below `rows`; the others
    // (ghosts) are searched from and end empty. The pairs are not selected: a
    // pair loop tests its own (h_i + h_j)/2 support, and sees every pair. The
    // list holds while 2 max|dx| + max_i (radius_i now - radius_i at the build)
    // <= skin: a pair now within the larger radius was within that radius at
    // the build plus the skin.
    template <class RadiusOf>
    bool updateSymmetric(const std::vector<Vec<D>>& x, RadiusOf&& ownRadius, std::size_t rows, bool force) {
        perParticle_ = true;
        symmetricRows_ = rows;
        const bool rebuilt = rebuildIfNeeded(x, ownRadius, force || rows != rows0_);
        rows0_ = rows;
        return rebuilt;
    }

    template <class F>
    void forEach(std::size_t i, const std::vector<Vec<D>>& x, F&& f) const {
        (skin_ > 0 && !perParticle_ ? exact_ : wide_).forEach(i, x, std::forward<F>(f));
    }

    long builds() const { return builds_; }
    // Mean number of neighbours per particle over the updates (for ns per interaction).
    double meanNeighbours() const { return particleSteps_ > 0 ? pairSum_ / particleSteps_ : 0; }

    static constexpr int cellsPerRadius = 3;

private:
    // A pair not listed was at least radius_i(build) + skin apart; it is now
    // closer than radius_i(now) only if 2 max|dx| + max_i (radius_i now -
    // radius_i at the build) > skin (a wrap across a periodic face shows as a
    // displacement of a period).
    template <class RadiusOf>
    bool rebuildIfNeeded(const std::vector<Vec<D>>& x, RadiusOf&& radiusOf, bool force, bool decided = false) {
        const long N = long(x.size());
        bool rebuild = force || x.size() != x0_.size();
        if (!rebuild && !decided) {
            Real d2 = 0, grow = 0;
#pragma omp parallel for schedule(static) reduction(max : d2, grow)
            for (long i = 0; i < N; ++i) {
                d2 = std::max(d2, (x[i] - x0_[i]).squaredNorm());
                grow = std::max(grow, radiusOf(std::size_t(i)) - radius0_[i]);
            }
            rebuild = 2 * std::sqrt(d2) + grow > skin_;
        }
        if (!rebuild) return false;
        radius0_.resize(N);
#pragma omp parallel for schedule(static)
        for (long i = 0; i < N; ++i) radius0_[i] = radiusOf(std::size_t(i));
        cells_.build(x);
        const Real skin = skin_;
        wide_.build(x, cells_, [&](std::size_t i) { return radius0_[i] + skin; });
        wide_.sortByIndex();
        if (symmetricRows_ != std::size_t(-1)) wide_.symmetrize(symmetricRows_);
        x0_ = x;
        ++builds_;
        return true;
    }

    CellList<D> cells_;
    NeighbourList<D> wide_;   // pairs within r + skin at the last build
    NeighbourList<D> exact_;  // pairs within r now
    std::vector<Vec<D>> x0_;  // positions at the last build
    std::vector<Real> radius0_;  // per-particle radii at the last build
    Real skin_ = 0, r_ = 0;
    bool perParticle_ = false;
    std::size_t symmetricRows_ = std::size_t(-1), rows0_ = std::size_t(-1);  // updateSymmetric's rows (-1: not symmetric)
    long builds_ = 0;
    double pairSum_ = 0, particleSteps_ = 0;
};

}  // namespace sph
