#pragma once
// Liquid + fixed porous soil skeleton (MODEL.md §4, §5, §8). The soil is data:
// its cells, volumes and g/K are computed once and never integrated or sorted.
// With mobileSoil the soil moves (CoupledSoilWaterModel integrates it): its
// volumes, cells and lists are refreshed every step, and the drag pulls the
// liquid towards the soil's velocity and gives the soil its reaction (CouplingLoops.hpp).
// The seepage drag is stiff (rate n g/K ~ 1e5 1/s for fine sand), so each
// half kick solves dv/dt = a - beta v exactly: the step stays the CFL step.
#include "sph/core/Reorder.hpp"
#include "sph/liquid/LiquidProperties.hpp"
#include "sph/soil/CouplingLoops.hpp"
#include "sph/soil/MomentumDispatch.hpp"
#include "sph/soil/OutflowBuffer.hpp"
#include "sph/soil/PartialSaturation.hpp"
#include "sph/soil/PorePressure.hpp"
#include "sph/soil/SoilLoops.hpp"
#include "sph/soil/SoilProperties.hpp"
#include "sph/soil/SoilWaterHalo.hpp"
#include "sph/soil/WallPorosity.hpp"
#include "sph/solver/StepModel.hpp"

#include <algorithm>
#include <stdexcept>
#include <cmath>
#include <memory>
#include <optional>
#include <sstream>
#include <type_traits>

namespace sph {

template <int D, class K>
class SoilWaterModel : public StepModel<D> {
public:
    SoilWaterModel(const Schemes& s, const LiquidProperties& lp, const SoilProperties& sp, const Vec<D>& g,
                   const Box<D>& box, Real dp, soil::PressureForm form, bool mobileSoil = false)
        : s_(s), lp_(lp), sp_(sp), g_(g), box_(box), dp_(dp), h0_(s.hCoeff * dp), form_(form), mobile_(mobileSoil) {
        // Grid for the base smoothing length, 5 % wider: the adaptive h of
        // liquid at a slightly low density (h a few % above h0) would otherwise
        // make every query reach a second ring of cells (2.8x the candidates;
        // measured: the fixed-skeleton benchmark's neighbour search took 2.8x
        // that of the same liquid without soil). Larger h reach further cells.
        const Real cell = Real(1.05) * K::supportFactor * h0_;
        liqCells_.setGrid(box_, cell);
        liqList_.setGrid(box_, cell, s.neighbourSkin * K::supportFactor * h0_);
        walls_.setGrid(box_, cell);
        solidCells_.setGrid(box_, cell);
        dens_ = {s.delta, lp.c0, lp.rho0, g};
        mom_ = {lp.mu, s.alpha, lp.c0, g};
    }

    std::string describe() const override {
        std::ostringstream o;
        o << s_.summary() << ", pressure gradient " << (form_ == soil::PressureForm::symmetric ? "symmetric" : form_ == soil::PressureForm::difference ? "difference" : "volume")
          << "\n         " << sp_.summary();
        return o.str();
    }
    Real h() const override { return h0_; }
    Real kernelRadius() const override { return K::supportFactor * h0_; }
    std::function<Real(Real)> kernelValue() const override { const Real h = h0_; return [h](Real r) { return K::W(r, h); }; }
    Real rho0() const override { return lp_.rho0; }
    Real soundSpeed() const { return lp_.c0; }
    Vec<D> gravity() const override { return g_; }
    const Box<D>& domain() const override { return box_; }
    std::string statistics() const override {
        std::ostringstream o;
        o << "Neighbour list: " << liqList_.builds() << " builds (skin " << s_.neighbourSkin << " of the support), "
          << fixedBuilds_ << " of the solid and wall neighbours\n";
        if (halo_) {
            const auto& h = halo_->liquidHalo();
            o << "Halo (the master's, at the end): " << h.owned() << " own liquid particles, " << h.ghosts() << " ghosts from "
              << h.peers() << " neighbouring subdomains; " << h.rebalances() << " rebalances; width " << h.width() << " m; soil kept "
              << halo_->soilKept() << " of " << halo_->soilTotal() << "\n";
        }
        return o.str();
    }

    void initialise(Particles<D>& p, Real, bool freshStart) override {
        auto& L = p.liquid;
        const bool hadRate = L.hasField("dragRate");
        if (!hadRate) L.addField("dragRate");
        if (!L.hasField("porosity")) L.addField("porosity", 1);
        if (unsaturated()) {
            if (!L.hasField("waterContent")) L.addField("waterContent");
            if (!L.hasField("suction")) L.addField("suction");
        }
        restartH_ = !freshStart && sp_.adaptiveSmoothing && L.hasField("smoothingLength");
        if (halo_) {
            halo_->start(L, p.solid, p.wall, resumed_ ? &*resumed_ : nullptr, largestH(L));
            halo_->appendGhosts(L, restartH_ ? std::vector<std::string>{"smoothingLength"} : std::vector<std::string>{});
        }
        setupSolid(p);
        setupWalls(p);
        resizeWork(L.size());
        // A restart keeps the file's drag rate when it depends on the speed: it
        // was evaluated at the last step's half-kick velocity, which the
        // written (end-of-step) velocity no longer gives, and the next half
        // kick must use the same rate as the uninterrupted run (bit-exact restarts).
        const bool keepRate = !freshStart && sp_.nonlinearDrag() && hadRate;
        std::vector<Real> rate;
        if (keepRate) rate = L.field("dragRate");
        neighbourhood(p, 0, false);
        if (keepRate) L.field("dragRate") = rate;
        if (freshStart) {
            // The pre-processor's lattice porosity is sharp, the SPH field is
            // smooth over h: start the liquid at the bulk density that the field
            // gives for its (hydrostatic) pressure, so the start is at rest.
            // (Rescaling the masses to the field as well made the start unstable.)
            // (Only with modification 1: the 'previous' model keeps the file's bulk
            // densities, whose EOS tension is what packs its liquid into the soil.)
            if (sp_.porosityCorrection) {
                startDensities(L);
                if (halo_) halo_->refreshGhosts(L);
                // An adaptive h follows the density, and the porosity field the h:
                // until they agree, the first step's h (from these densities) gave
                // another field than the one they were set from, and the liquid at
                // the soil surface started at +-2000 m/s^2 (the consolidation
                // tutorial's start rang by more than its load).
                if (sp_.adaptiveSmoothing) consistentStart(p);
            }
            pressures(p);
            wallState(p);
            forces(p);
            outletVelocities(L);
        } else {
            wallState(p);
        }
        if (halo_) halo_->dropGhosts(L);
    }

    // The drag is integrated exactly: it sets no limit (issue 3); the base h is the smallest.
    StepLimit stableStep(const Particles<D>& p) const override {
        return liquidStepLimit(p.liquid, h0_, lp_.c0, maxCo_, lp_.nu(), s_.viscousFactor, s_.forceFactor);
    }
    void setMaxCo(Real c) { maxCo_ = c; }

    void step(Particles<D>& p, Real, Real dt, long index, StepReport<D>& rep) override {
        kickLiquid(p, Real(0.5) * dt);
        drift(p, dt, rep);
        // In parallel every process stops together (the others would wait in the halo's exchange).
        if (halo_ ? Pstream::any(rep.nonFinite) : rep.nonFinite) return;
        if (halo_) planHalo(p, index);
        update(p, dt, index);
        // Between steps a process holds its own liquid only; an outflow buffer's
        // mirror points read the ghosts' kicked velocities first.
        const bool ghostsToTheEnd = halo_ && !buffer_.empty();
        if (halo_ && !ghostsToTheEnd) halo_->dropGhosts(p.liquid);
        kickLiquid(p, Real(0.5) * dt);
        if (ghostsToTheEnd) halo_->refreshVelocities(p.liquid);
        finishStep(p);
        if (ghostsToTheEnd) halo_->dropGhosts(p.liquid);
    }

    // A parallel run (soilWaterSph -parallel, a fixed skeleton): the liquid is
    // decomposed at initialise and a halo kept (SoilWaterHalo.hpp).
    void runInParallel(double rebalance) {
        halo_ = std::make_unique<SoilWaterHalo<D>>(box_, K::supportFactor, s_.neighbourSkin * K::supportFactor * h0_, rebalance,
                                                   2 * box_.outflowBuffer);
    }
    const Decomposition<D>* decomposition() const override { return halo_ ? &halo_->decomposition() : nullptr; }
    void resumeDecomposition(const Decomposition<D>& d) override { resumed_ = d; }

    // The step's phases, which CoupledSoilWaterModel interleaves with the soil's.
    void kickLiquid(Particles<D>& p, Real tau) {
        typename Timers::Scope t(this->timers_, "integration");
        kick(p, tau);
    }
    void finishStep(Particles<D>& p) { outletVelocities(p.liquid); }
    void drift(Particles<D>& p, Real dt, StepReport<D>& rep) {
        typename Timers::Scope t(this->timers_, "integration");
        auto& L = p.liquid;
        long outside = 0, bad = 0;
        const long N = static_cast<long>(L.size());
#pragma omp parallel for schedule(static) reduction(+ : outside, bad)
        for (long i = 0; i < N; ++i) {
            L.x[i] += dt * L.v[i];
            box_.wrap(L.x[i]);
            if (!L.x[i].allFinite() || !L.v[i].allFinite()) ++bad;
            else if (!box_.contains(L.x[i])) ++outside;
        }
        collectLeaving(L, box_, bad, outside, rep);
        if (rep.nonFinite) return;
        resizeWork(L.size());
    }
    // At the drifted positions: neighbours, porosity and drag rate, density, pressure, walls, accelerations.
    void update(Particles<D>& p, Real dt, long index) {
        auto& L = p.liquid;
        neighbourhood(p, index, true);
        {
            typename Timers::Scope t(this->timers_, "density");
            continuity(p);
            const long N = static_cast<long>(L.rows());  // a parallel run's ghosts take their owners' densities
#pragma omp parallel for schedule(static)
            for (long i = 0; i < N; ++i) L.rho[i] += dt * L.drho[i];
            pressures(p);
        }
        {
            typename Timers::Scope t(this->timers_, "walls");
            wallState(p);
        }
        {
            typename Timers::Scope t(this->timers_, "forces");
            forces(p);
        }
    }
    // A moving soil was renumbered by its drift (new k is old order[k]; empty:
    // not renumbered): the lists that hold soil particles follow it, so the
    // next neighbour search need not build them again.
    void followSoil(const std::vector<std::uint32_t>& order) {
        if (order.empty() || solidX0_.size() != order.size()) return;  // not built for this set: the size check rebuilds
        solidLiq_.permuteQueries(order);
        liqSolid_.permuteTargets(order);
        sph::reorder(solidX0_, order);
        relink_ = true;
    }
    // A moving soil's half kick, tau, with its share of the liquid's drag in
    // that kick (minus the liquid's, CouplingLoops.hpp): after kickLiquid.
    void kickSoil(Particles<D>& p, Real tau) {
        typename Timers::Scope t(this->timers_, "integration");
        soil::dragReaction<D>(p.solid, solidLiq_, sc_, exchange_, tau);
    }
    // grad p/rho_s at each soil particle, from the liquid's pressure force now.
    // soilShare: the soil's own sum_k V_k W at each soil particle (GranularModel::stepShares, soilShares at the start).
    void poreAcceleration(Particles<D>& p, const std::vector<Real>& soilShare, std::vector<Vec<D>>& acc) {
        typename Timers::Scope t(this->timers_, "forces");
        soil::porePressureAcceleration<D>(p.solid, p.liquid, w_, pressureAcc_, solidLiq_, soilShare, exchange_, acc);
        if (conservativePore_) soil::addUntakenPressure<D>(p.solid, p.liquid, w_, liqSolid_, solidLiq_, sc_, exchange_, acc);
    }
private:
    // v <- v e^{-beta tau} + a (1 - e^{-beta tau})/beta: exact for the linear drag
    // towards the (fixed) solid's velocity, and v + a tau where there is no soil.
    // A nonlinear law's beta is that of the neighbourhood pass (lagged): still
    // exact for that rate, so stable at any beta dt.
    void kick(Particles<D>& p, Real tau) {
        auto& L = p.liquid;
        auto& beta = L.field("dragRate");
        if (mobile_) {
            exchange_.resize(L.size());
            soil::dragKick<D>(L, w_, beta, p.solid, liqSolid_, sc_, tau, exchange_, [&](long i) { return inBuffer(std::size_t(i)); });
            return;
        }
        const long N = static_cast<long>(L.size());
#pragma omp parallel for schedule(static)
        for (long i = 0; i < N; ++i) {
            if (inBuffer(i)) continue;  // moved by the flow inside (outletVelocities)
            const Real bt = beta[i] * tau;
            if (bt < Real(1e-12)) { L.v[i] += tau * L.a[i]; continue; }
            const Real e = std::exp(-bt);
            L.v[i] = e * L.v[i] + (-std::expm1(-bt) / beta[i]) * L.a[i];
        }
    }

    void setupSolid(const Particles<D>& p) {
        solidCells_.build(p.solid.x);
        // Empty: the two-phase model on liquid alone (pressureGradient volume without soil).
        soil::solidConstants(p.solid, sp_.conductivity.get(), g_.norm(), sc_, conductivity_);
    }

    // The walls' porosity (WallPorosity.hpp): once for a fixed soil, every step for a moving one.
    void setupWalls(Particles<D>& p) {
        walls_.update(p.wall, p.solid, solidCells_, sc_, lp_.rho0, h0_, sp_.porosityCorrection, sp_.minPorosity, movingWalls_);
    }

    void resizeWork(std::size_t n) {
        w_.h.resize(n);
        w_.nEff.resize(n);
        w_.porosity.resize(n);
        w_.wallOpen.resize(n);
        if (sp_.nonlinearDrag()) {
            w_.gOverK.resize(n);
            w_.speed.resize(n);
        }
        if (!unsaturated()) return;
        w_.theta.resize(n);
        w_.dryPull.resize(n);
        w_.soilPorosity.resize(n);
        suction_.resize(n);  // stays 0 without a suction law
        intrinsic_.resize(n);
        Theta_.resize(n);
    }

    bool unsaturated() const { return sp_.unsaturated.active(); }
    bool suctionOn() const { return sp_.unsaturated.suctionActs(); }

    // Smoothing lengths, cells, porosity and drag rate at the current positions.
    void neighbourhood(Particles<D>& p, long index, bool reorder) {
        if (mobile_) {  // the soil moved: its volumes (from its density), cells and the walls' porosity
            setupSolid(p);
            setupWalls(p);
        }
        neighbourSearch(p, index, reorder);
        // Timed apart from the search (the two used to nest and count twice).
        typename Timers::Scope t(this->timers_, "porosity and drag");
        auto& L = p.liquid;
        if (mobile_)
            soil::porosityAndDrag<D, K, true>(L, w_, p.solid, liqSolid_, sc_, p.wall, walls_.volume(), liqWall_, h0_,
                                              sp_.minPorosity, sp_.porosityCorrection, L.field("dragRate"), &exchange_.kept);
        else
            soil::porosityAndDrag<D, K>(L, w_, p.solid, liqSolid_, sc_, p.wall, walls_.volume(), liqWall_, h0_,
                                        sp_.minPorosity, sp_.porosityCorrection, L.field("dragRate"));
        if (halo_) halo_->refreshValues(w_.nEff);  // a ghost's own wall sums may be cut: its owner's porosity
        L.field("porosity") = w_.porosity;
        if (unsaturated()) {
            // A nonlinear drag law shares its parallel region (PartialSaturation.hpp).
            soil::partialSaturation<D, K>(L, w_, liqList_, sp_, lp_.rho0, g_.norm(), Theta_, suction_);
        } else if (sp_.nonlinearDrag()) {
            Real* beta = L.field("dragRate").data();
            forThreadShares(static_cast<long>(L.size()), [&](long b, long e) { soil::scaleDrag(L, w_, *sp_.drag, g_.norm(), beta, b, e); });
        }
        buffer_.mark(L, box_);
        if (mobile_) soilNeighbours(p);
    }

    // A moving soil: each liquid particle's soil width h_s and the soil side's
    // weights, which the drag exchange and the pore pressure on the soil read
    // (the list is updateFixedNeighbours').
    void soilNeighbours(const Particles<D>& p) {
        exchange_.resize(p.liquid.size());
        const long N = static_cast<long>(p.liquid.size());
#pragma omp parallel for schedule(static)
        for (long i = 0; i < N; ++i) exchange_.hs[i] = soilWidth(std::size_t(i));
        exchange_.gatherSoilSide();
    }

    // The start's bulk densities: the field's n rho(p) for the file's pressure.
    // Pores that are only partly filled (soil::partlyFilled; a moist
    // fill: `saturation` below 1) carry no EOS pressure (pressures()): their
    // bulk density is their water content's, rho0 theta, so that m/rho is each
    // particle's share of the space (n rho0 made the moist water's volumes and
    // h those of a saturated soil's).
    void startDensities(ParticleSet<D>& L) {
        lp_.eos->densities(L.p.data(), w_.nEff.data(), L.rho.data(), L.size());
        if (!unsaturated()) return;
        const Real thetaS = sp_.unsaturated.retention.thetaS;
        for (std::size_t i = 0; i < L.size(); ++i)
            if (soil::partlyFilled(w_, i, thetaS)) L.rho[i] = lp_.rho0 * w_.theta[i];
    }

    // Densities from the file's pressures and h from the densities, in turn,
    // until h moves by less than 1e-9 of itself (a few rounds; at most 50).
    void consistentStart(Particles<D>& p) {
        auto& L = p.liquid;
        for (int round = 0; round < 50; ++round) {
            const std::vector<Real> h = w_.h;
            neighbourhood(p, 0, false);
            startDensities(L);
            Real moved = 0;
            for (std::size_t i = 0; i < L.rows(); ++i) moved = std::max(moved, std::abs(w_.h[i] - h[i]) / h[i]);
            if (halo_) {
                halo_->refreshGhosts(L);
                moved = Pstream::max(moved);  // every process takes the same rounds
            }
            if (moved < 1e-9) return;
        }
    }

    // The outflow buffer (OutflowBuffer.hpp): its liquid is moved by the flow at its mirror points.
    bool inBuffer(std::size_t i) const { return buffer_.contains(i); }
    void outletVelocities(ParticleSet<D>& L) { buffer_.velocities(L, liqCells_, w_.h, hMax_); }
    void outletPressures(ParticleSet<D>& L) { buffer_.pressures(L, liqCells_, w_.h, hMax_, w_.nEff, lp_.rho0); }

    // Liquid particle i's smoothing length for the next neighbourhood pass: from
    // its volume (adaptive), or the time folder's at a restart's first pass.
    Real smoothingLength(const ParticleSet<D>& L, std::size_t i) const {
        if (restartH_) return L.extra.at("smoothingLength")[i];
        if (!sp_.adaptiveSmoothing) return h0_;
        return std::clamp(s_.hCoeff * std::pow(L.m[i] / L.rho[i], Real(1) / D), h0_, sp_.maxSmoothingRatio * h0_);
    }
    Real largestH(const ParticleSet<D>& L) const {
        Real h = h0_;
        for (std::size_t i = 0; i < L.rows(); ++i) h = std::max(h, smoothingLength(L, i));
        return h;
    }

    // A parallel run, after the drift: the halo planned again when due (the
    // liquid migrates and may be renumbered, the walls near the box are chosen
    // again), then this step's ghosts.
    void planHalo(Particles<D>& p, long index) {
        typename Timers::Scope t(this->timers_, "neighbour search");
        auto& L = p.liquid;
        const bool renumber = s_.reorderInterval > 0 && index % s_.reorderInterval == 0;
        haloPlanned_ = halo_->plan(L, p.solid, p.wall, largestH(L), renumber, [&] {
            if (!renumber) return;
            liqCells_.build(L.x);
            L.permute(liqCells_.order());
        });
        if (halo_->soilChanged()) setupSolid(p);  // another part of the soil: its cells and constants
        if (haloPlanned_) {
            walls_.invalidate();  // another wall set: its cells, cover and porosity anew
            setupWalls(p);
        }
        halo_->appendGhosts(L);
        resizeWork(L.size());
    }

    void neighbourSearch(Particles<D>& p, long index, bool reorder) {
        typename Timers::Scope t(this->timers_, "neighbour search");
        auto& L = p.liquid;
        const long N = static_cast<long>(L.size());
        Real hMax = h0_;
#pragma omp parallel for schedule(static) reduction(max : hMax)
        for (long i = 0; i < N; ++i) {
            const Real h = smoothingLength(L, std::size_t(i));
            w_.h[i] = h;
            hMax = std::max(hMax, h);
        }
        // Adaptive h comes from the density before the step's density update, which
        // a time folder does not hold: written, so that a restart's first
        // neighbourhood uses the same h as the uninterrupted run (bit-exact restarts).
        if (sp_.adaptiveSmoothing) {
            if (!L.hasField("smoothingLength")) L.addField("smoothingLength");
            L.field("smoothingLength") = w_.h;
        }
        restartH_ = false;
        hMax_ = hMax;
        liqCells_.build(L.x);
        // In parallel the halo renumbers, at its plans (planHalo).
        const bool renumber = !halo_ && reorder && s_.reorderInterval > 0 && index % s_.reorderInterval == 0;
        bool unfollowed = false;  // renumbered, and the liquid's own list was not of this set
        if (renumber) {
            const auto order = liqCells_.order();
            L.permute(order);
            unfollowed = !liqList_.permute(order);
            // New particle k is old order[k]: what is stored per particle follows.
            sph::reorder(w_.h, order);
            // The soil and wall neighbours move with their liquid particle: no rebuild.
            if (fixedX0_.size() == order.size()) {
                liqSolid_.permuteQueries(order);
                liqWall_.permuteQueries(order);
                sph::reorder(fixedX0_, order);
                sph::reorder(fixedH0_, order);
                if (mobile_) {
                    solidLiq_.permuteTargets(order);
                    relink_ = true;
                }
            }
            liqCells_.build(L.x);
        }
        {
            // One Verlet list for the liquid-liquid loops (water content,
            // continuity, forces); each pair still checks its own (h_i + h_j)/2,
            // and is listed for the larger of its two supports (symmetric).
            // A planned halo has new ghosts and numbers: every list anew. Ghosts have no rows.
            const bool planned = haloPlanned_;
            haloPlanned_ = false;
            liqList_.updateSymmetric(L.x, [&](std::size_t i) { return K::supportFactor * w_.h[i]; }, L.rows(),
                                     unfollowed || !reorder || planned);
            updateFixedNeighbours(p, !reorder || planned);
        }
    }

    // The solid and wall particles near each liquid particle, within its own
    // support 2 h_i (solid sums; the walls' pairs, 2 (h_i + h0)/2, are inside
    // it), listed for that radius plus the skin. The solid and the walls are
    // fixed, so the lists hold while max_i (|x_i - x_i at the build| +
    // 2 max(0, h_i - h_i at the build)) <= skin (for the Wendland and cubic
    // support 2h); when the liquid is renumbered their rows move with it.
    void updateFixedNeighbours(Particles<D>& p, bool force) {
        const auto& L = p.liquid;
        const long N = static_cast<long>(L.size());
        const Real skin = s_.neighbourSkin * K::supportFactor * h0_;
        bool rebuild = force || fixedX0_.size() != L.size() || (mobile_ && solidX0_.size() != p.solid.size()) ||
                       (movingWalls_ && wallX0_.size() != p.wall.size());
        if (!rebuild) {
            Real m = 0;
#pragma omp parallel for schedule(static) reduction(max : m)
            for (long i = 0; i < N; ++i) m = std::max(m, (L.x[i] - fixedX0_[i]).norm() + K::supportFactor * std::max(Real(0), w_.h[i] - fixedH0_[i]));
            // A moving soil: a pair closes by at most both displacements.
            if (mobile_) m += maxDisplacement(p.solid.x, solidX0_);
            if (movingWalls_) m += maxDisplacement(p.wall.x, wallX0_);
            rebuild = m > skin;
        }
        if (!rebuild) {
            if (relink_) exchange_.link(solidLiq_, liqSolid_, p.solid.size());  // renumbered lists: new entries
            relink_ = false;
            return;
        }
        relink_ = false;
        fixedX0_ = L.x;
        fixedH0_ = w_.h;
        if (movingWalls_) wallX0_ = p.wall.x;
        auto radius = [&](std::size_t i) { return K::supportFactor * w_.h[i] + skin; };
        liqSolid_.build(L.x, p.solid.x, solidCells_, radius);
        liqWall_.build(L.x, p.wall.x, walls_.cells(), radius);
        if (mobile_) {
            // The soil's liquid neighbours within the widest support plus the skin (the pairs check their own h_s).
            solidX0_ = p.solid.x;
            Real hsMax = 0;
            for (std::size_t i = 0; i < L.size(); ++i) hsMax = std::max(hsMax, soilWidth(i));
            solidLiq_.build(p.solid.x, L.x, liqCells_, K::supportFactor * hsMax + skin);
            exchange_.link(solidLiq_, liqSolid_, p.solid.size());
        }
        ++fixedBuilds_;
    }
    static Real maxDisplacement(const std::vector<Vec<D>>& x, const std::vector<Vec<D>>& x0) {
        Real m = 0;
        const long N = static_cast<long>(x.size());
#pragma omp parallel for schedule(static) reduction(max : m)
        for (long i = 0; i < N; ++i) m = std::max(m, (x[i] - x0[i]).norm());
        return m;
    }
    // The width of liquid particle i's soil sums (porosityAndDrag's h_s).
    Real soilWidth(std::size_t i) const { return sp_.porosityCorrection ? w_.h[i] : Real(0.5) * (w_.h[i] + h0_); }

    void pressures(Particles<D>& p) {
        auto& L = p.liquid;
        if (unsaturated())
            soil::partlySaturatedPressures<D>(L, w_, *lp_.eos, lp_.rho0, sp_.unsaturated.retention.thetaS,
                                              sp_.unsaturated.summationDensity, suction_, intrinsic_);
        else
            soil::saturatedPressures<D>(L, w_, *lp_.eos);
        if (halo_ && !buffer_.empty()) halo_->refreshGhosts(L);  // the mirror points read the ghosts' pressures
        outletPressures(L);
        if (halo_) halo_->refreshGhosts(L);
    }

    void wallState(Particles<D>& p) {
        soil::soilWallState<D, K>(p.wall, walls_.nEff(), p.liquid, w_, liqCells_, hMax_, h0_, *lp_.eos, g_);
        if (halo_) halo_->refreshWalls(p.wall);
    }

    void continuity(Particles<D>& p) {
        auto& L = p.liquid;
        switch (s_.diffusion) {
            case DensityDiffusion::none: soil::soilContinuity<D, K, DensityDiffusion::none>(L, w_, liqList_, p.wall, walls_.volume(), liqWall_, h0_, dens_); break;
            case DensityDiffusion::Molteni: soil::soilContinuity<D, K, DensityDiffusion::Molteni>(L, w_, liqList_, p.wall, walls_.volume(), liqWall_, h0_, dens_); break;
            case DensityDiffusion::Fourtakas: soil::soilContinuity<D, K, DensityDiffusion::Fourtakas>(L, w_, liqList_, p.wall, walls_.volume(), liqWall_, h0_, dens_); break;
        }
    }

    template <class Fn>
    void momentumDispatch(Fn&& fn) const { soil::momentumDispatch(form_, suctionOn(), s_.viscosity, fn); }
    void forces(Particles<D>& p) {
        auto& L = p.liquid;
        if (mobile_) pressureAcc_.resize(L.size());
        Vec<D>* pa = mobile_ ? pressureAcc_.data() : nullptr;
        momentumDispatch([&](auto form, auto pull, auto visc) {
            soil::soilAcceleration<D, K, decltype(form)::value, decltype(visc)::value, decltype(pull)::value>(
                L, w_, liqList_, p.wall, walls_.volume(), liqWall_, h0_, mom_, pa, contact_);
        });
    }

public:
    // The liquid's force on each wall particle (the reaction of its wall pairs), for the walls' loads.
    std::vector<Vec<D>> wallForces(const Particles<D>& p) const {
        std::vector<Vec<D>> f;
        momentumDispatch([&](auto form, auto pull, auto visc) {
            f = soil::soilWallForces<D, K, decltype(form)::value, decltype(visc)::value, decltype(pull)::value>(
                p.liquid, w_, p.wall, walls_.volume(), liqWall_, h0_, mom_, contact_);
        });
        return f;
    }
    // mobileSoil poreForce conservative (CouplingLoops.hpp, addUntakenPressure).
    void setConservativePoreForce(bool on) { conservativePore_ = on; }
    // A moving soil's wall contact holds its pore water too (soilAcceleration); range in m, 0: off.
    void setPoreWaterContact(Real range) { contact_ = soil::WallContact::of(range, lp_.c0, dp_); }
    // Walls that move (constant/wallMotion): the lists see their displacement too.
    void setMovingWalls(bool moving) { movingWalls_ = moving; }

private:
    Schemes s_;
    LiquidProperties lp_;
    SoilProperties sp_;
    Vec<D> g_;
    Box<D> box_;
    Real dp_, h0_;
    soil::PressureForm form_;
    Real maxCo_ = 0.25;
    Real hMax_ = 0;
    CellList<D> liqCells_, solidCells_;
    soil::WallPorosity<D, K> walls_;   // the walls' cells, volumes and porosity
    CrossList<D> liqSolid_, liqWall_;  // fixed neighbours of the liquid (updateFixedNeighbours)
    CrossList<D> solidLiq_;            // a moving soil's liquid neighbours
    soil::DragExchange<D> exchange_;   // a moving soil's drag impulses
    std::vector<Real> conductivity_;   // the soil's K now (the conductivity law's)
    std::vector<Vec<D>> pressureAcc_;  // a moving soil's pore force reads the liquid's pressure acceleration
    bool mobile_ = false;
    bool conservativePore_ = false;    // mobileSoil poreForce conservative
    soil::WallContact contact_;        // a moving soil's wall contact, for its pore water
    bool restartH_ = false;            // the first neighbourhood of a restart reads h from the time folder
    std::vector<Vec<D>> fixedX0_;
    std::vector<Real> fixedH0_;
    std::vector<Vec<D>> solidX0_;      // a moving soil's positions at the lists' build
    bool relink_ = false;              // the lists were renumbered since exchange_ was linked
    std::vector<Vec<D>> wallX0_;       // moving walls' positions at the lists' build
    bool movingWalls_ = false;
    long fixedBuilds_ = 0;
    VerletList<D> liqList_;
    soil::SolidConstants sc_;
    soil::LiquidWork<D> w_;
    std::vector<Real> suction_;  // S per liquid particle (partly saturated soil only)
    std::vector<Real> Theta_;    // normalised water content (partly saturated soil only)
    std::vector<Real> intrinsic_;  // the EOS's input density (partly saturated soil only)
    soil::OutflowBuffer<D, K> buffer_;
    soil::SoilDensityParams<D> dens_;
    soil::SoilMomentumParams<D> mom_;
    std::unique_ptr<SoilWaterHalo<D>> halo_;   // a parallel run's ghosts and decomposition
    std::optional<Decomposition<D>> resumed_;  // a parallel restart's saved decomposition
    bool haloPlanned_ = false;                 // this step's halo was planned: the next search builds every list
};

}  // namespace sph
