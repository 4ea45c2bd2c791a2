#pragma once
// The porosity of the wall particles as the liquid in a soil sees it
// (SoilWaterModel): n_w from the soil near each wall particle, over the part
// of its support that the walls leave open. The Adami state extrapolates the
// liquid's intrinsic density and scales it by n_w, so that a wall stands in
// for the water in the pores next to it.
#include "sph/neighbours/CellList.hpp"
#include "sph/particles/ParticleSet.hpp"
#include "sph/soil/SoilLoops.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace sph::soil {

template <int D, class K>
class WallPorosity {
public:
    void setGrid(const Box<D>& box, Real cell) { cells_.setGrid(box, cell); }
    // The walls were moved or replaced (a parallel run's plan): their cells and cover anew at the next update.
    void invalidate() { setUp_ = false; }

    // Once for a fixed soil, every step for a moving one. The walls' cells and
    // their own cover change only when the walls move, and are kept otherwise
    // (rebuilt each step, the serial cell build and the cover were half of
    // this pass in a moving soil).
    void update(const ParticleSet<D>& W, const ParticleSet<D>& solid, const CellList<D>& solidCells, const SolidConstants& sc,
                Real rho0, Real h0, bool correction, Real minPorosity, bool movingWalls) {
        const bool changed = movingWalls || !setUp_ || cover_.size() != W.size();
        if (changed) {
            cells_.build(W.x);
            cover_.assign(W.size(), 0);
            setUp_ = true;
        }
        volume_.resize(W.size());
        nEff_.assign(W.size(), 1);
        const long NW = static_cast<long>(W.size());
#pragma omp parallel for schedule(static, 64)  // chunks: the walls near soil are in one part of the list
        for (long k = 0; k < NW; ++k) {
            volume_[k] = W.m[k] / rho0;
            if (!correction) continue;
            Real phi = 0, bulk = 0;
            solidCells.forNeighbours(W.x[k], solid.x, K::supportFactor * h0, [&](std::uint32_t j, const Vec<D>&, Real r2) {
                const Real Wk = K::W(std::sqrt(r2), h0);
                phi += sc.trueVolume[j] * Wk;
                bulk += sc.bulkVolume[j] * Wk;
            });
            // Moving walls, no soil near: n_w = 1 whatever the wall's cover, which
            // the next step takes again (most of a paddle is out of the bed).
            // Walls that stand keep the cover of every particle: soil may come later.
            if (movingWalls && !(phi > 0)) continue;
            if (changed) {
                Real cover = 0;
                cells_.forNeighbours(W.x[k], W.x, K::supportFactor * h0, [&](std::uint32_t j, const Vec<D>&, Real r2) {
                    cover += W.m[j] / rho0 * K::W(std::sqrt(r2), h0);
                });
                cover_[k] = cover;
            }
            nEff_[k] = std::clamp(1 - phi / std::max({Real(0.25), 1 - cover_[k], bulk}), minPorosity, Real(1));
        }
    }

    const CellList<D>& cells() const { return cells_; }
    const std::vector<Real>& volume() const { return volume_; }  // m/rho0: each wall particle's lattice volume
    const std::vector<Real>& nEff() const { return nEff_; }

private:
    CellList<D> cells_;
    std::vector<Real> cover_;  // sum_j V_j W of the walls around each wall particle
    bool setUp_ = false;       // cells_ and cover_ hold the walls' positions
    std::vector<Real> volume_, nEff_;
};

}  // namespace sph::soil
