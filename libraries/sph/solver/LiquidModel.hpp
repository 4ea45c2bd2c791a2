#pragma once
// Weakly compressible SPH liquid with Adami walls (MODEL.md §3, §8), integrated
// with kick-drift-kick (velocity Verlet): one force evaluation per step.
#include "sph/liquid/DensityLoops.hpp"
#include "sph/liquid/LiquidProperties.hpp"
#include "sph/liquid/MomentumLoop.hpp"
#include "sph/parallel/LiquidHalo.hpp"
#include "sph/solver/Schemes.hpp"
#include "sph/solver/StepModel.hpp"
#include "sph/walls/AdamiWall.hpp"
#include "sph/walls/WallBodies.hpp"

#include <cmath>
#include <memory>
#include <optional>
#include <sstream>

namespace sph {

template <int D, class K>
class LiquidModel : public StepModel<D> {
public:
    LiquidModel(const Schemes& s, const LiquidProperties& lp, const Vec<D>& g, const Box<D>& box, Real dp,
                WallBodies<D> bodies = {})
        : s_(s), lp_(lp), g_(g), box_(box), dp_(dp), kernel_(s.hCoeff * dp), bodies_(std::move(bodies)) {
        // Cells of the support over cellsPerRadius: about the list's, so a build finds the
        // neighbours nearly in index order; independent of the skin, so the numbering
        // (and the sums) are too.
        orderCells_.setGrid(box_, kernel_.radius() / VerletList<D>::cellsPerRadius);
        liqPairs_.setGrid(box_, kernel_.radius(), s.neighbourSkin * kernel_.radius());
        wallCells_.setGrid(box_, kernel_.radius() * (1 + s.neighbourSkin) / VerletList<D>::cellsPerRadius);  // as the liquid list's
        dens_ = {s.delta, kernel_.h(), lp.c0, lp.rho0, g};
        mom_ = {lp.mu, s.alpha, lp.c0, kernel_.h(), g};
        if (s.viscosity == Viscosity::laminarMonaghan) mom_.centralFactor = centralViscosityFactor<D, K>(kernel_, dp);
    }

    std::string describe() const override {
        return s_.summary() + (bodies_.empty() ? "" : "\nWall bodies: " + bodies_.describe());
    }
    Real h() const override { return kernel_.h(); }
    Real kernelRadius() const override { return kernel_.radius(); }
    std::function<Real(Real)> kernelValue() const override { K k = kernel_; return [k](Real r) { return k.W(r); }; }
    Real rho0() const override { return lp_.rho0; }
    Vec<D> gravity() const override { return g_; }
    const Box<D>& domain() const override { return box_; }
    std::string statistics() const override {
        std::ostringstream o;
        o << "Neighbour list: " << liqPairs_.builds() << " builds (skin " << s_.neighbourSkin << " of the support), mean "
          << liqPairs_.meanNeighbours() << " liquid neighbours per particle\n";
        if (halo_)
            o << "Halo (the master's, at the end): " << halo_->owned() << " own liquid particles, " << halo_->ghosts()
              << " ghosts from " << halo_->peers() << " neighbouring subdomains; " << halo_->rebalances() << " rebalances\n";
        return o.str();
    }

    void initialise(Particles<D>& p, Real t, bool freshStart) override {
        bodies_.attach(p.wall, t, freshStart);
        wallCells_.build(p.wall.x);  // fixed walls: built once; moving ones: at each list build
        wallAtBuild_ = p.wall.x;
        wallVolume_.resize(p.wall.size());
        for (std::size_t w = 0; w < p.wall.size(); ++w) wallVolume_[w] = p.wall.m[w] / lp_.rho0;
        if (halo_) {
            allBodies_ = bodies_;  // found on every wall: moves the halo's whole set
            halo_->start(p.liquid, p.wall, resumed_ ? &*resumed_ : nullptr);
            adoptWalls(p.wall);
            halo_->appendGhosts(p.liquid);
        }
        updateLists(p, true, false);
        if (freshStart) {
            if (s_.density == DensityMethod::summation) summationDensity<D, K>(p.liquid, liqPairs_, p.wall, liquidWall_, kernel_);
            pressures(p);
            if (halo_) halo_->refreshGhosts(p.liquid);
            wallState(p);
            forces(p);
        } else {
            // Wall ghost velocities are not stored; the rest of the state is.
            wallState(p);
        }
        if (halo_) halo_->dropGhosts(p.liquid);
    }

    StepLimit stableStep(const Particles<D>& p) const override {
        // laminarMonaghan diffuses compression at 3 nu (nu (lap v + 2 grad div v)): it set the stable step
        // (a Couette cell at the Morris limit blew up at 20 and 40 rings across).
        const Real nu = lp_.nu() * (s_.viscosity == Viscosity::laminarMonaghan ? 3 : 1);
        return liquidStepLimit(p.liquid, kernel_.h(), lp_.c0, maxCo_, nu, s_.viscousFactor, s_.forceFactor);
    }
    void setMaxCo(Real c) { maxCo_ = c; }
    // A parallel run: the liquid is decomposed at initialise and a halo kept (sph/parallel/LiquidHalo.hpp).
    void runInParallel(double rebalance) {
        halo_ = std::make_unique<LiquidHalo<D>>(box_, liqPairs_.radius(), rebalance);
    }
    const Decomposition<D>* decomposition() const override { return halo_ ? &halo_->decomposition() : nullptr; }
    void resumeDecomposition(const Decomposition<D>& d) override { resumed_ = d; }

    void step(Particles<D>& p, Real time, Real dt, long index, StepReport<D>& rep) override {
        auto& L = p.liquid;
        {
            typename Timers::Scope t(this->timers_, "integration");
            kickDrift<D>(L, box_, dt, rep);
            // In parallel every process stops together (the others would wait in the halo's exchange).
            if (halo_ ? Pstream::any(rep.nonFinite) : rep.nonFinite) return;
            bodies_.move(p.wall, time);  // exact: from the motion at the step's end
        }
        {
            typename Timers::Scope t(this->timers_, "neighbour search");
            const bool reorder = s_.reorderInterval > 0 && index % s_.reorderInterval == 0;
            // Cell order keeps neighbours close in memory; new indices need new lists.
            auto renumber = [&] {
                if (!reorder) return;
                orderCells_.build(L.x);  // its grid does not depend on the skin, so neither does the numbering
                L.permute(orderCells_.order());
            };
            bool rebuild;
            if (halo_) {
                // All processes build together: migration and the ghost lists change every numbering.
                rebuild = halo_->rebuildNeeded(L, p.wall, reorder, liqPairs_.skin());
                if (rebuild) {
                    allBodies_.move(halo_->allWalls(), time);
                    halo_->redistribute(L, p.wall, renumber);
                    adoptWalls(p.wall);
                }
                halo_->appendGhosts(L);
            } else {
                rebuild = wallsLeftSkin(p.wall);
                renumber();
                // The lists follow the new numbering (a renumbering moves no particle).
                if (reorder && !rebuild) rebuild = !followNumbering(orderCells_.order());
            }
            updateLists(p, rebuild, halo_ != nullptr);
        }
        {
            typename Timers::Scope t(this->timers_, "density");
            if (s_.density == DensityMethod::summation) {
                summationDensity<D, K>(L, liqPairs_, p.wall, liquidWall_, kernel_);
            } else {
                continuityDispatch(p);
                const long N = static_cast<long>(L.size());
#pragma omp parallel for schedule(static)
                for (long i = 0; i < N; ++i) L.rho[i] += dt * L.drho[i];
            }
            pressures(p);
            if (halo_) halo_->refreshGhosts(L);
        }
        {
            typename Timers::Scope t(this->timers_, "walls");
            wallState(p);
        }
        {
            typename Timers::Scope t(this->timers_, "forces");
            forces(p);
        }
        {
            typename Timers::Scope t(this->timers_, "integration");
            const long N = static_cast<long>(L.size());
            const Real hdt = Real(0.5) * dt;
#pragma omp parallel for schedule(static)
            for (long i = 0; i < N; ++i) L.v[i] += hdt * L.a[i];
        }
        if (halo_) halo_->dropGhosts(L);  // between steps a process holds its own liquid only
    }

private:
    // The liquid pairs and the wall-liquid pairs are built together, for the
    // same radius (support + skin), so both stay valid while the liquid list
    // is (the walls are fixed). Pairs just beyond the support add exact zeros
    // to the wall sums, so none are selected per step.
    void updateLists(Particles<D>& p, bool force, bool decided) {
        const std::size_t rows = p.liquid.rows();  // ghosts: neighbours only
        if (!liqPairs_.update(p.liquid.x, force, rows, decided)) return;
        if (bodies_.moving()) {
            wallCells_.build(p.wall.x);
            wallAtBuild_ = p.wall.x;
        }
        const Real r = liqPairs_.radius();
        wallLiquid_.build(p.wall.x, p.liquid.x, liqPairs_.cells(), r);
        liquidWall_.build(p.liquid.x, p.wall.x, wallCells_, [r, rows](std::size_t i) { return i < rows ? r : Real(0); });
    }

    // The wall-liquid lists hold while the liquid and the walls have each moved
    // less than half the skin since the build (the liquid's own list checks its half).
    bool wallsLeftSkin(const ParticleSet<D>& W) const {
        return bodies_.moving() && movedMoreThan<D>(W.x, wallAtBuild_, Real(0.5) * liqPairs_.skin());
    }

    // The liquid was renumbered: its lists are renumbered too, which costs a
    // fraction of a build. False if they were not built for this set.
    bool followNumbering(const std::vector<std::uint32_t>& order) {
        if (!liqPairs_.permute(order)) return false;
        liquidWall_.permuteQueries(order);
        wallLiquid_.permuteTargets(order);
        return true;
    }

    // A parallel run's walls were chosen again: what is kept per wall follows them.
    void adoptWalls(const ParticleSet<D>& W) {
        bodies_.reindex(W);
        wallVolume_.resize(W.size());
        for (std::size_t w = 0; w < W.size(); ++w) wallVolume_[w] = W.m[w] / lp_.rho0;
        wallCells_.build(W.x);
        wallAtBuild_ = W.x;
    }

    void wallState(Particles<D>& p) {
        adamiWallState<D, K>(p.wall, p.liquid, wallLiquid_, kernel_, *lp_.eos, g_);
        if (halo_) halo_->refreshWalls(p.wall);
    }

    void pressures(Particles<D>& p) {
        auto& L = p.liquid;
        forThreadShares(static_cast<long>(L.size()), [&](long b, long e) {
            lp_.eos->pressures(L.rho.data() + b, nullptr, L.p.data() + b, std::size_t(e - b));
        });
    }

    void continuityDispatch(Particles<D>& p) {
        switch (s_.diffusion) {
            case DensityDiffusion::none: continuityRate<D, K, DensityDiffusion::none>(p.liquid, liqPairs_, p.wall, wallVolume_, liquidWall_, kernel_, dens_, factors_); break;
            case DensityDiffusion::Molteni: continuityRate<D, K, DensityDiffusion::Molteni>(p.liquid, liqPairs_, p.wall, wallVolume_, liquidWall_, kernel_, dens_, factors_); break;
            case DensityDiffusion::Fourtakas: continuityRate<D, K, DensityDiffusion::Fourtakas>(p.liquid, liqPairs_, p.wall, wallVolume_, liquidWall_, kernel_, dens_, factors_); break;
        }
    }

    void forces(Particles<D>& p) {
        switch (s_.viscosity) {
            case Viscosity::laminar: liquidAcceleration<D, K, Viscosity::laminar>(p.liquid, liqPairs_, p.wall, wallVolume_, liquidWall_, kernel_, mom_, factors_); break;
            case Viscosity::artificial: liquidAcceleration<D, K, Viscosity::artificial>(p.liquid, liqPairs_, p.wall, wallVolume_, liquidWall_, kernel_, mom_, factors_); break;
            case Viscosity::laminarArtificial: liquidAcceleration<D, K, Viscosity::laminarArtificial>(p.liquid, liqPairs_, p.wall, wallVolume_, liquidWall_, kernel_, mom_, factors_); break;
            case Viscosity::laminarMonaghan: liquidAcceleration<D, K, Viscosity::laminarMonaghan>(p.liquid, liqPairs_, p.wall, wallVolume_, liquidWall_, kernel_, mom_, factors_); break;
        }
    }

public:
    std::vector<BodyLoad<D>> wallLoads(const Particles<D>& p, Real t) const override {
        std::vector<Vec<D>> f;
        switch (s_.viscosity) {
            case Viscosity::laminar: f = wallPairForces<D, K, Viscosity::laminar>(p.liquid, p.wall, wallVolume_, wallLiquid_, kernel_, mom_); break;
            case Viscosity::artificial: f = wallPairForces<D, K, Viscosity::artificial>(p.liquid, p.wall, wallVolume_, wallLiquid_, kernel_, mom_); break;
            case Viscosity::laminarArtificial: f = wallPairForces<D, K, Viscosity::laminarArtificial>(p.liquid, p.wall, wallVolume_, wallLiquid_, kernel_, mom_); break;
            case Viscosity::laminarMonaghan: f = wallPairForces<D, K, Viscosity::laminarMonaghan>(p.liquid, p.wall, wallVolume_, wallLiquid_, kernel_, mom_); break;
        }
        if (halo_) {
            // Each process's liquid pushes on its walls; the bodies' loads are the sums over every wall.
            auto& all = halo_->allWalls();
            const std::vector<Vec<D>> g = halo_->summedOverWalls(f);
            allBodies_.move(all, t);
            return allBodies_.loads(all, g, t);
        }
        return bodies_.loads(p.wall, f, t);
    }

private:
    Schemes s_;
    LiquidProperties lp_;
    Vec<D> g_;
    Box<D> box_;
    Real dp_;
    K kernel_;
    Real maxCo_ = 0.25;
    CellList<D> wallCells_, orderCells_;
    CrossList<D> wallLiquid_;  // the liquid near each wall particle, for the Adami wall state
    CrossList<D> liquidWall_;  // the walls near each liquid particle
    VerletList<D> liqPairs_;  // liquid-liquid pairs, shared by the loops and kept for several steps
    std::vector<Real> wallVolume_;  // m/rho0: the lattice volume of each wall particle
    WallBodies<D> bodies_;           // constant/wallMotion: which walls move, and how
    WallBodies<D> allBodies_;        // the same for a parallel run's whole wall set
    std::vector<Vec<D>> wallAtBuild_;  // wall positions at the last list build (moving walls)
    DensityParams<D> dens_;
    MomentumParams<D> mom_;
    PairFactors factors_;  // per-particle m/rho and p/rho^2 for the pair loops
    std::unique_ptr<LiquidHalo<D>> halo_;       // a parallel run's ghosts and decomposition
    std::optional<Decomposition<D>> resumed_;   // a parallel restart's saved decomposition
};

}  // namespace sph
