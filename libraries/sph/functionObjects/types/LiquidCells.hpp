#pragma once
// Neighbour queries on the liquid particles of one sample: a cell list built
// once per execute, so a query costs O(neighbours) instead of O(N).
// The grid spans the liquid's bounding box (periodic images are not seen).
#include "sph/neighbours/CellList.hpp"
#include "sph/particles/ParticleSet.hpp"

#include <algorithm>
#include <cmath>

namespace sph::fo {

template <int D>
class LiquidCells {
public:
    LiquidCells(const ParticleSet<D>& liquid, Real radius) : set_(liquid), radius_(radius) {
        if (liquid.empty()) return;
        Box<D> box;
        box.lo = Vec<D>::Constant(1e300);
        box.hi = Vec<D>::Constant(-1e300);
        for (const auto& x : liquid.x) { box.lo = box.lo.cwiseMin(x); box.hi = box.hi.cwiseMax(x); }
        box.lo.array() -= radius;
        box.hi.array() += radius;
        // A far splash must not blow up the grid: at most about 2 cells per particle.
        const Real volume = (box.hi - box.lo).prod();
        const Real maxCells = 2.0 * Real(liquid.size()) + 64;
        cells_.setGrid(box, std::max(radius, std::pow(volume / maxCells, Real(1) / D)));
        cells_.build(liquid.x);
    }

    const ParticleSet<D>& liquid() const { return set_; }
    Real radius() const { return radius_; }

    // f(j, r2) for every liquid particle j with |x - x_j| < radius.
    template <class F>
    void forNeighbours(const Vec<D>& x, F&& f) const {
        if (set_.empty()) return;
        cells_.forNeighbours(x, set_.x, radius_, [&](std::uint32_t j, const Vec<D>&, Real r2) { f(j, r2); });
    }

    // Liquid neighbours of liquid particle i within the radius, i itself excluded.
    int countNeighbours(std::size_t i) const {
        int n = 0;
        forNeighbours(set_.x[i], [&](std::uint32_t j, Real) { n += (j != i); });
        return n;
    }

private:
    const ParticleSet<D>& set_;
    Real radius_;
    CellList<D> cells_;
};

}  // namespace sph::fo
