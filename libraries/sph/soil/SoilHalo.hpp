#pragma once
// A dry moving soil in a parallel run (soilWaterSph -parallel, issue 17): the
// soil is decomposed and haloed as the liquid is (sph/parallel/LiquidHalo.hpp),
// with what its walls and its stress need.
// - The soil is decomposed at the start and migrates as the liquid does; the
//   start's pair sums run with the ghosts, and what it sums per column (a
//   geostatic start's tops, a surcharge's shares) is summed over the
//   processes (GranularModel::initialise).
// - A wall's soil state (the stress and velocity it takes from the soil within
//   a support) is computed by each process that keeps the wall, so a wall next
//   to a process's own soil must see all of that wall's soil neighbours there:
//   the halo is two list radii wide, 2 (support + skin), not one.
// - Ghosts carry the stress and the porosity with their position, velocity,
//   density and mass; after the stress update their stress, density and
//   porosity come from their owners again.
// - A Coulomb wall's spring-sliders are history: at each plan every wall takes
//   the value of the process whose box holds it (where all its soil is present).
#include "sph/parallel/LiquidHalo.hpp"
#include "sph/parallel/Pstream.hpp"
#include "sph/soil/SoilStress.hpp"
#include "sph/walls/WallBodies.hpp"

#include <string>
#include <vector>

namespace sph {

template <int D>
class SoilHalo {
public:
    // listRadius: the soil's list radius (support + skin).
    SoilHalo(const Box<D>& domain, Real listRadius, double rebalance) : halo_(domain, 2 * listRadius, rebalance, Phase::solid) {}

    // Collective, at the start: S this process's processor folder's soil, W
    // every wall, on entry; this process's soil and walls on return.
    void start(ParticleSet<D>& S, ParticleSet<D>& W, const Decomposition<D>* resumed) { halo_.start(S, W, resumed); }

    // Collective, after the drift: whether every process plans its halo again
    // this step (then the soil migrates, renumber() may reorder what this
    // process owns, and W is its walls anew). friction: a Coulomb wall's
    // spring-sliders per wall of W (nullptr: none), kept in W's fields `names`.
    template <class Renumber>
    bool plan(ParticleSet<D>& S, ParticleSet<D>& W, bool renumberDue, Real skin, Real time, const WallBodies<D>& allBodies,
              Renumber&& renumber, const std::vector<Vec<D>>* friction, const char* const* names) {
        if (!halo_.rebuildNeeded(S, W, renumberDue, skin)) return false;
        allBodies.move(halo_.allWalls(), time);
        if (friction) shareFriction(W, *friction, names);
        halo_.redistribute(S, W, renumber);
        return true;
    }

    void appendGhosts(ParticleSet<D>& S) {
        std::vector<std::string> extra{"porosity", "soilDensity"};
        for (int c = 0; c < soil::stressField::count(D); ++c) extra.emplace_back(soil::stressField::components[c]);
        halo_.appendGhosts(S, extra);
    }
    // Collective, after the stress update of the owned soil: the ghosts' stress, density and porosity.
    void refreshStress(ParticleSet<D>& S, std::vector<Tensor>& sigma) {
        constexpr int C = soil::stressField::count(D);
        constexpr std::size_t per = C + 2;
        const std::size_t n = S.size(), owned = S.rows();
        auto& porosity = S.field("porosity");
        std::vector<Real> a(per * n);
        for (std::size_t i = 0; i < owned; ++i) {
            for (int c = 0; c < C; ++c) a[per * i + c] = sigma[i](soil::stressField::row[c], soil::stressField::col[c]);
            a[per * i + C] = S.rho[i];
            a[per * i + C + 1] = porosity[i];
        }
        halo_.refreshValues(a, per);
        for (std::size_t i = owned; i < n; ++i) {
            sigma[i].setZero();
            for (int c = 0; c < C; ++c) {
                const int r = soil::stressField::row[c], k = soil::stressField::col[c];
                sigma[i](r, k) = sigma[i](k, r) = a[per * i + c];
            }
            S.rho[i] = a[per * i + C];
            porosity[i] = a[per * i + C + 1];
        }
    }
    void dropGhosts(ParticleSet<D>& S) const { halo_.dropGhosts(S); }
    ParticleSet<D>& allWalls() { return halo_.allWalls(); }
    const Decomposition<D>& decomposition() const { return halo_.decomposition(); }
    const LiquidHalo<D>& halo() const { return halo_; }

private:
    // Each wall's spring-slider from the process whose box holds it, into the whole set's fields.
    void shareFriction(const ParticleSet<D>& W, const std::vector<Vec<D>>& friction, const char* const* names) {
        std::vector<Vec<D>> mine(W.size(), Vec<D>::Zero());
        const int me = Pstream::rank();
        for (std::size_t k = 0; k < W.size() && k < friction.size(); ++k)
            if (halo_.decomposition().owner(W.x[k]) == me) mine[k] = friction[k];
        const std::vector<Vec<D>> f = halo_.summedOverWalls(mine);
        auto& all = halo_.allWalls();
        for (int d = 0; d < D; ++d) {
            auto& fd = all.hasField(names[d]) ? all.field(names[d]) : all.addField(names[d]);
            for (std::size_t w = 0; w < all.size(); ++w) fd[w] = f[w][d];
        }
    }

    LiquidHalo<D> halo_;
};

}  // namespace sph
