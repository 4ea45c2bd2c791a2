#pragma once
// A dry moving soil (issue 13): the soil skeleton as the one moving phase,
// with its own momentum, stress and constitutive law, and no liquid at all
// (a dry granular case pays nothing for water). Kick-drift-kick as the
// liquid: the strain rate of the half-step velocity at the new positions
// advances the stress and the density (continuity; the porosity follows,
// n = 1 - rho/rho_s), then the stress divergence gives the acceleration.
// The parts are SkeletonLoops.hpp (pairs), SoilWallState.hpp (walls),
// SoilStress.hpp (the stress fields) and the law (ConstitutiveLaw.hpp).
#include "sph/core/Reorder.hpp"
#include "sph/parallel/ParallelParticles.hpp"
#include "sph/solver/Schemes.hpp"
#include "sph/solver/StepModel.hpp"
#include "sph/soil/SkeletonLoops.hpp"
#include "sph/soil/UndrainedStart.hpp"
#include "sph/soil/SkeletonProperties.hpp"
#include "sph/soil/SoilHalo.hpp"
#include "sph/soil/SoilStress.hpp"
#include "sph/soil/Surcharge.hpp"
#include "sph/soil/SoilWallState.hpp"
#include "sph/walls/WallBodies.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <sstream>
#include <stdexcept>

namespace sph {

template <int D, class K>
class GranularModel : public StepModel<D> {
public:
    GranularModel(const Schemes& s, const SkeletonProperties& sk, const Vec<D>& g, const Box<D>& box, Real dp,
                  WallBodies<D> bodies = {})
        : s_(s), sk_(sk), g_(g), box_(box), dp_(dp), kernel_(s.hCoeff * dp), bodies_(std::move(bodies)) {
        orderCells_.setGrid(box_, kernel_.radius());
        pairs_.setGrid(box_, kernel_.radius(), s.neighbourSkin * kernel_.radius());
        wallCells_.setGrid(box_, kernel_.radius() * (1 + s.neighbourSkin));
        prm_.alpha = sk.alpha;
        prm_.beta = sk.beta;
        prm_.h = kernel_.h();
        prm_.Wdp = kernel_.W(dp);
        prm_.stressExponent = sk.stressExponent;
        prm_.artificialStress = sk.artificialStress > 0;
        prm_.damping = sk.damping;
        prm_.g = g;
    }

    std::string describe() const override { return describeAs("dry moving soil (no liquid)"); }
    // The skeleton's log lines under a name of what it is part of (the coupled model's "moving soil").
    std::string describeAs(const char* what) const {
        std::ostringstream o;
        o << "kernel " << s_.kernel << ", h/dp " << s_.hCoeff << ", " << what << "\n         " << sk_.summary();
        if (!bodies_.empty()) o << "\nWall bodies: " << bodies_.describe();
        return o.str();
    }
    Real h() const override { return kernel_.h(); }
    Real kernelRadius() const override { return kernel_.radius(); }
    std::function<Real(Real)> kernelValue() const override { K k = kernel_; return [k](Real r) { return k.W(r); }; }
    Real rho0() const override { return rhoRef_; }
    Vec<D> gravity() const override { return g_; }
    bool conservativePoreForce() const { return sk_.conservativePoreForce; }
    Real wallContactRange() const { return sk_.wallContact * dp_; }  // m; its pore water's too
    const Box<D>& domain() const override { return box_; }
    std::size_t integrated(const Particles<D>& p) const override { return p.solid.size(); }
    std::string statistics() const override {
        std::ostringstream o;
        o << "Neighbour list: " << pairs_.builds() << " builds (skin " << s_.neighbourSkin << " of the support), mean "
          << pairs_.meanNeighbours() << " soil neighbours per particle\n";
        if (halo_)
            o << "Halo (the master's, at the end): " << halo_->halo().owned() << " own soil particles, " << halo_->halo().ghosts()
              << " ghosts from " << halo_->halo().peers() << " neighbouring subdomains; " << halo_->halo().rebalances() << " rebalances\n";
        return o.str();
    }

    void initialise(Particles<D>& p, Real t, bool freshStart) override {
        auto& S = p.solid;
        // In parallel each process keeps its part of the soil from here on, with
        // ghosts for the start's pair sums; what a start sums per column (its
        // tops, a surcharge's shares) is summed over the processes.
        const bool local = halo_ != nullptr;
        for (const char* f : {"porosity", "soilDensity"})
            if (!S.hasField(f)) throw std::runtime_error(std::string("solid particles lack the field '") + f + "' (fill the soil with sphFill)");
        bodies_.attach(p.wall, t, freshStart);
        if (local) {
            allBodies_ = bodies_;  // found on every wall: moves the halo's whole set
            soil::addStressFields(S);  // the ghosts carry them
            halo_->start(S, p.wall, resumed_ ? &*resumed_ : nullptr);
            bodies_.reindex(p.wall);
            halo_->appendGhosts(S);
        }
        wallCells_.build(p.wall.x);
        wallAtBuild_ = p.wall.x;
        wallVolume_.resize(p.wall.size());
        for (std::size_t k = 0; k < p.wall.size(); ++k) wallVolume_[k] = p.wall.m[k] / (rhoW_ > 0 ? rhoW_ : p.wall.rho[k]);
        // The filled dry density m/dp^D (constant, so a restart keeps the same c): the lightest soil's wave is the fastest.
        cellVolume_ = std::pow(dp_, D);
        Real mMin = S.empty() ? std::numeric_limits<Real>::max() : *std::min_element(S.m.begin(), S.m.end());
        if (halo_) mMin = Pstream::min(mMin);
        rhoRef_ = mMin < std::numeric_limits<Real>::max() ? mMin / cellVolume_ : 1;
        prm_.c = sk_.law->pWaveSpeed(rhoRef_);
        // The contact's stiffness is the soil's own: an overlap delta pushes
        // back like the oedometric stress E_oed delta/r0 on a particle of size dp.
        prm_.contact = soil::WallContact::of(sk_.wallContact * dp_, prm_.c, dp_);
        soil::addStressFields(S);
        soil::gatherStress(S, sigma_, state_);
        if (!freshStart && S.hasField(poreField[0])) {
            poreAcc_.resize(S.size());
            for (int k = 0; k < D; ++k)
                for (std::size_t i = 0; i < S.size(); ++i) poreAcc_[i][k] = S.field(poreField[k])[i];
        }
        if (sk_.undrained && !(rhoW_ > 0 && waterKw_ > 0))
            throw std::runtime_error("constant/soilProperties: mobileSoil initialStress undrained needs pore water (a liquid in the case); "
                                     "a dry soil starts geostatic or zero");
        if (sk_.surcharge > 0 && !(g_.norm() > 0))
            throw std::runtime_error("constant/soilProperties: mobileSoil surcharge loads the soil along gravity, and this case has g = 0");
        loadFactor_ = sk_.surchargeFactor(t);
        if (freshStart && sk_.geostatic) {
            soil::geostaticStress(S, g_, sk_.K0 >= 0 ? sk_.K0 : sk_.law->restLateralRatio(), dp_, sigma_, waterX_, rhoW_,
                                  sk_.surcharge * sk_.surchargeFactor(t), local ? topsOverAll : std::function<void(soil::ColumnValues&)>());
            if (sk_.undrained) undrainedU_ = soil::undrainedShare(S, *sk_.law, g_, waterKw_, sigma_);
            // Onto the yield surface: a K0 state may lie outside a weak soil's cone.
            std::vector<Tensor> zero(S.size(), Tensor::Zero());
            sk_.law->updateStresses(zero.data(), zero.data(), 0, sigma_.data(), state_.data(), S.size());
        }
        // A Coulomb wall's spring-sliders: unstretched at a fresh start, else as written.
        if (coulomb()) {
            wallState_.friction.assign(p.wall.size(), Vec<D>::Zero());
            if (!freshStart && p.wall.hasField(frictionField[0]))
                for (int k = 0; k < D; ++k)
                    for (std::size_t j = 0; j < p.wall.size(); ++j) wallState_.friction[j][k] = p.wall.field(frictionField[k])[j];
            // The oedometric stiffness of a layer dp thick over a wall particle's face.
            frictionStiffness_ = rhoRef_ * prm_.c * prm_.c * std::pow(dp_, D - 2);
        }
        updateLists(p, true, local);
        if (freshStart && sk_.surcharge > 0) {
            auto& a = S.hasField(soil::surchargeField) ? S.field(soil::surchargeField) : S.addField(soil::surchargeField);
            if (local) {
                const Vec<D> first = firstOfAll(S);
                a = soil::surchargeShares(S, pairs_, kernel_, g_, dp_, sk_.surcharge, &first, [](Real w) { return Real(Pstream::max(w)); },
                                          [](soil::ColumnValues& c) { mergeColumns(c, true); });
            } else {
                a = soil::surchargeShares(S, pairs_, kernel_, g_, dp_, sk_.surcharge);
            }
        }
        walls(p);
        pairState(S);
        if (freshStart) {
            soil::skeletonAcceleration<D, K>(S, soilState_, pairs_, p.wall.x, wallState_, soilWall_, kernel_, prm_);
            soil::addSurcharge(S, g_, loadFactor_);
        }
        soil::scatterStress(S, sigma_, state_);
        if (local) halo_->dropGhosts(S);
    }

    // A parallel run of a dry soil: decomposed at initialise, with a halo of its own (SoilHalo.hpp).
    void runInParallel(double rebalance) { halo_ = std::make_unique<SoilHalo<D>>(box_, pairs_.radius(), rebalance); }
    const Decomposition<D>* decomposition() const override { return halo_ ? &halo_->decomposition() : nullptr; }
    void resumeDecomposition(const Decomposition<D>& d) override { resumed_ = d; }
    Phase decomposedPhase() const override { return Phase::solid; }

    StepLimit stableStep(const Particles<D>& p) const override {
        StepLimit lim = liquidStepLimit(p.solid, kernel_.h(), prm_.c, maxCo_, 0, s_.viscousFactor, s_.forceFactor);
        if (std::string(lim.limiter) == "acoustic") lim.limiter = "soil P-wave";
        return lim;
    }
    void setMaxCo(Real c) { maxCo_ = c; }

    void step(Particles<D>& p, Real time, Real dt, long index, StepReport<D>& rep) override {
        drift(p, time, dt, index, rep, true);
        if (rep.nonFinite) return;
        advanceStress(p, dt);
        forces(p);
        typename Timers::Scope t(this->timers_, "integration");
        kickSoil(p.solid, Real(0.5) * dt);
        finishStep(p.solid);
        if (halo_) halo_->dropGhosts(p.solid);  // between steps a process holds its own soil only
    }

    // The step's phases, which a coupled model (CoupledSoilWaterModel) interleaves with the liquid's.
    void kickSoil(ParticleSet<D>& S, Real tau) {
        const long N = static_cast<long>(S.size());
#pragma omp parallel for schedule(static)
        for (long i = 0; i < N; ++i) S.v[i] += tau * S.a[i];
    }
    // x += dt v (after a half kick when kick is true), the walls moved, the lists updated.
    void drift(Particles<D>& p, Real time, Real dt, long index, StepReport<D>& rep, bool kick) {
        auto& S = p.solid;
        {
            typename Timers::Scope t(this->timers_, "integration");
            kickDrift<D>(S, box_, dt, rep, kick);
            // In parallel every process stops together (the others would wait in the halo's exchange).
            if (halo_ ? Pstream::any(rep.nonFinite) : rep.nonFinite) return;
            bodies_.move(p.wall, time);
            loadFactor_ = sk_.surchargeFactor(time);  // time: the step's end, where its forces are
        }
        typename Timers::Scope t(this->timers_, "neighbour search");
        const bool reorder = s_.reorderInterval > 0 && index % s_.reorderInterval == 0;
        renumbered_ = false;
        if (halo_) {
            // All processes build together: migration and the ghost lists change every numbering.
            auto renumber = [&] {
                if (!reorder) return;
                orderCells_.build(S.x);
                S.permute(orderCells_.order());
            };
            const bool rebuild = halo_->plan(S, p.wall, reorder, pairs_.skin(), time, allBodies_, renumber,
                                             coulomb() ? &wallState_.friction : nullptr, frictionField);
            if (rebuild) adoptWalls(p.wall);
            halo_->appendGhosts(S);
            updateLists(p, rebuild, true);
            return;
        }
        bool rebuild = wallsLeftSkin(p.wall);
        if (reorder) {
            orderCells_.build(S.x);
            const auto& order = orderCells_.order();
            S.permute(order);
            // The pore force follows its particle (the walls read it before it is renewed).
            if (poreAcc_.size() == order.size()) sph::reorder(poreAcc_, order);
            renumbered_ = true;
            // The lists follow the new numbering (a renumbering moves no particle).
            if (!rebuild) rebuild = !followNumbering(order);
        }
        updateLists(p, rebuild);
    }
    // The numbering this step's drift gave the soil (new k is old order[k]),
    // for a coupled liquid's lists of soil neighbours; empty if it kept its numbers.
    const std::vector<std::uint32_t>& renumbering() const {
        static const std::vector<std::uint32_t> none;
        return renumbered_ ? orderCells_.order() : none;
    }
    // The stress and the density (hence the porosity) from the half-step velocity.
    void advanceStress(Particles<D>& p, Real dt) {
        typename Timers::Scope t(this->timers_, "stress");
        auto& S = p.solid;
        soil::gatherStress(S, sigma_, state_);
        walls(p);  // the ghost velocities of the half-step velocity
        if (coulomb()) soil::advanceWallFriction<D>(wallState_, frictionStiffness_, dt);
        eps_.resize(S.size());
        spin_.resize(S.size());
        S.drho.resize(S.size());
        const bool poreWater = rhoW_ > 0;  // a coupled soil: its shares for the pore force
        if (poreWater) share_.resize(S.size());
        soil::skeletonRates<D, K>(S, pairs_, p.wall.x, wallState_, wallVolume_, soilWall_, kernel_, eps_, spin_, S.drho,
                                  poreWater ? &share_ : nullptr);
        const long N = static_cast<long>(S.rows());  // a parallel run's ghosts: from their owners, below
        auto& n = S.field("porosity");
        const auto& rs = S.field("soilDensity");
        forThreadShares(N, [&](long b, long e) {
            sk_.law->updateStresses(eps_.data() + b, spin_.data() + b, dt, sigma_.data() + b, state_.data() + b, std::size_t(e - b));
            for (long i = b; i < e; ++i) {
                S.rho[i] += dt * S.drho[i];
                // Spread beyond maxDilation times its filled volume a particle is a
                // spray of grains, which the continuum does not describe: it carries
                // no stress and keeps that density (at 1 % of it, sigma/rho^2 threw a
                // grain through a wall in the a = 4 collapse).
                const Real rhoMin = S.m[i] / (cellVolume_ * sk_.maxDilation);
                if (S.rho[i] < rhoMin) {
                    S.rho[i] = rhoMin;
                    sigma_[i].setZero();
                }
                n[i] = 1 - S.rho[i] / rs[i];
            }
        });
        if (halo_) halo_->refreshStress(S, sigma_);
    }
    // The acceleration: stress divergence, gravity, damping, and with pore water -grad p/rho_s.
    void forces(Particles<D>& p) {
        typename Timers::Scope t(this->timers_, "forces");
        auto& S = p.solid;
        walls(p);
        pairState(S);
        if (coulomb()) limitFriction(p);
        soil::skeletonAcceleration<D, K>(S, soilState_, pairs_, p.wall.x, wallState_, soilWall_, kernel_, prm_,
                                         poreAcc_.size() == S.size() ? &poreAcc_ : nullptr);
        soil::addSurcharge(S, g_, loadFactor_);
    }
    void finishStep(ParticleSet<D>& S) {
        soil::scatterStress(S, sigma_, state_);
        if (poreAcc_.size() != S.size()) return;
        // Written, so that a restart's walls read the same pore force as the uninterrupted run's.
        for (int k = 0; k < D; ++k) {
            auto& f = S.hasField(poreField[k]) ? S.field(poreField[k]) : S.addField(poreField[k]);
            for (std::size_t i = 0; i < S.size(); ++i) f[i] = poreAcc_[i][k];
        }
    }

    // sum_k V_k W_jk over the soil around each soil particle j, itself
    // included: the soil's share of the support, which the pore force reads.
    // A step takes it from advanceStress (stepShares); this pass is for the start.
    const std::vector<Real>& soilShares(const ParticleSet<D>& S) {
        share_.resize(S.size());
        const long N = static_cast<long>(S.size());
        const Real W0 = kernel_.W(0);
#pragma omp parallel for schedule(static)
        for (long j = 0; j < N; ++j) {
            Real s = S.m[j] / S.rho[j] * W0;
            pairs_.forEach(std::size_t(j), S.x, [&](std::uint32_t k, const Vec<D>&, Real r2) { s += S.m[k] / S.rho[k] * kernel_.W(std::sqrt(r2)); });
            share_[j] = s;
        }
        return share_;
    }
    // The shares of this step's advanceStress (with pore water), at the densities it started from.
    const std::vector<Real>& stepShares() const { return share_; }
    // Pore water (a coupled model): grad p/rho_s per soil particle, which forces() subtracts.
    std::vector<Vec<D>>& poreAcceleration() { return poreAcc_; }
    // The liquid's positions and rest density (before initialise): a geostatic start
    // under water, and the walls' volumes m/rho0 (their density is the liquid's
    // extrapolated one, which changes, and a restart would read it from the file).
    void setPoreWater(std::vector<Vec<D>> waterX, Real rhoW, Real Kw) {
        waterX_ = std::move(waterX);
        rhoW_ = rhoW;
        waterKw_ = Kw;
    }
    // An undrained start's excess pore pressure at the points x (after initialise; empty otherwise).
    std::vector<Real> undrainedExcess(const ParticleSet<D>& S, const std::vector<Vec<D>>& x) const {
        if (undrainedU_.size() != S.size()) return {};
        return soil::columnProfile(S, undrainedU_, g_, dp_, x);
    }

    std::vector<BodyLoad<D>> wallLoads(const Particles<D>& p, Real t) const override { return wallLoads(p, t, {}); }
    // The bodies' loads from the soil's force on each wall particle, plus `more` (a coupled liquid's, when not empty).
    std::vector<BodyLoad<D>> wallLoads(const Particles<D>& p, Real t, const std::vector<Vec<D>>& more) const {
        auto f = soil::skeletonWallForces<D, K>(p.solid, soilState_, p.wall.x, wallState_, wallSoil_, kernel_, prm_);
        for (std::size_t k = 0; k < more.size() && k < f.size(); ++k) f[k] += more[k];
        if (halo_) {
            // Each process's soil pushes on its walls (the ghosts are gone between
            // steps); the bodies' loads are the sums over every wall.
            auto& all = halo_->allWalls();
            const std::vector<Vec<D>> g = halo_->halo().summedOverWalls(f);
            allBodies_.move(all, t);
            return allBodies_.loads(all, g, t);
        }
        return bodies_.loads(p.wall, f, t);
    }
    bool movingWalls() const { return bodies_.moving(); }

private:
    // decided: all processes of a parallel run decided the build together (force alone decides).
    void updateLists(Particles<D>& p, bool force, bool decided = false) {
        const std::size_t rows = p.solid.rows();  // ghosts: neighbours only
        if (!pairs_.update(p.solid.x, force, rows, decided)) return;
        if (bodies_.moving()) {
            wallCells_.build(p.wall.x);
            wallAtBuild_ = p.wall.x;
        }
        const Real r = pairs_.radius();
        wallSoil_.build(p.wall.x, p.solid.x, pairs_.cells(), r);  // the ghosts too: the walls' soil state
        soilWall_.build(p.solid.x, p.wall.x, wallCells_, [r, rows](std::size_t i) { return i < rows ? r : Real(0); });
    }
    // Collective: each column's value over every process, the largest (a
    // geostatic start's tops) or the sum (a surcharge's weights), in place.
    static void mergeColumns(soil::ColumnValues& values, bool sum) {
        Bytes mine;
        for (const auto& [k, v] : values) { buffer::put(mine, k.first); buffer::put(mine, k.second); buffer::put(mine, v); }
        soil::ColumnValues all;
        for (const auto& b : Pstream::comm().allGatherBytes(mine)) {
            buffer::Reader r(b);
            while (!r.done()) {
                const long a = r.get<long>(), c = r.get<long>();
                const Real v = r.get<Real>();
                auto [it, fresh] = all.emplace(std::make_pair(a, c), v);
                if (!fresh) it->second = sum ? it->second + v : std::max(it->second, v);
            }
        }
        values = std::move(all);
    }
    static void topsOverAll(soil::ColumnValues& tops) { mergeColumns(tops, false); }
    // Collective: the position of the soil particle of smallest id over the
    // processes (a serial run's first, in a fresh fill), where the columns are centred.
    static Vec<D> firstOfAll(const ParticleSet<D>& S) {
        Bytes mine;
        std::size_t best = S.rows();
        for (std::size_t i = 0; i < S.rows(); ++i)
            if (best == S.rows() || S.id[i] < S.id[best]) best = i;
        if (best < S.rows()) { buffer::put(mine, S.id[best]); buffer::put(mine, S.x[best]); }
        Label id = std::numeric_limits<Label>::max();
        Vec<D> x = Vec<D>::Zero();
        for (const auto& b : Pstream::comm().allGatherBytes(mine)) {
            if (b.empty()) continue;
            buffer::Reader r(b);
            const Label i = r.get<Label>();
            const Vec<D> y = r.get<Vec<D>>();
            if (i < id) { id = i; x = y; }
        }
        return x;
    }
    // A parallel run's walls were chosen again: what is kept per wall follows them.
    void adoptWalls(const ParticleSet<D>& W) {
        bodies_.reindex(W);
        wallVolume_.resize(W.size());
        for (std::size_t k = 0; k < W.size(); ++k) wallVolume_[k] = W.m[k] / (rhoW_ > 0 ? rhoW_ : W.rho[k]);
        wallCells_.build(W.x);
        wallAtBuild_ = W.x;
        if (!coulomb()) return;
        wallState_.friction.assign(W.size(), Vec<D>::Zero());
        if (W.hasField(frictionField[0]))
            for (int k = 0; k < D; ++k)
                for (std::size_t j = 0; j < W.size(); ++j) wallState_.friction[j][k] = W.extra.at(frictionField[k])[j];
    }
    // The soil was renumbered: its lists are renumbered too, which costs a
    // fraction of a build. False if they were not built for this set.
    bool followNumbering(const std::vector<std::uint32_t>& order) {
        if (!pairs_.permute(order)) return false;
        soilWall_.permuteQueries(order);
        wallSoil_.permuteTargets(order);
        return true;
    }
    bool wallsLeftSkin(const ParticleSet<D>& W) const {
        return bodies_.moving() && movedMoreThan<D>(W.x, wallAtBuild_, Real(0.5) * pairs_.skin());
    }
    void walls(const Particles<D>& p) {
        soil::soilWallState<D, K>(p.wall, wallVolume_, p.solid, sigma_, wallSoil_, kernel_, g_, sk_.wallSlip, wallState_,
                                  poreAcc_.size() == p.solid.size() ? &poreAcc_ : nullptr);
    }
    bool coulomb() const { return sk_.wallSlip == SoilWallSlip::Coulomb; }
    // A Coulomb wall's spring-sliders held to tan(delta) times the push, and
    // written into the walls' fields (a restart reads them).
    void limitFriction(Particles<D>& p) {
        soil::limitWallFriction<D, K>(p.solid, soilState_, p.wall.x, wallState_, wallSoil_, kernel_, prm_,
                                      std::tan(sk_.wallFriction * M_PI / 180));
        for (int k = 0; k < D; ++k) {
            auto& f = p.wall.hasField(frictionField[k]) ? p.wall.field(frictionField[k]) : p.wall.addField(frictionField[k]);
            for (std::size_t j = 0; j < p.wall.size(); ++j) f[j] = wallState_.friction[j][k];
        }
    }
    // sigma/rho^2, the artificial stress and the velocities the pairs read.
    void pairState(const ParticleSet<D>& S) {
        soilState_.resize(S.size());
        const long N = static_cast<long>(S.size());
        const Real eps = sk_.artificialStress;
#pragma omp parallel for schedule(static)
        for (long i = 0; i < N; ++i) {
            const Real r2 = S.rho[i] * S.rho[i];
            soilState_.A[i] = sigma_[i].template topLeftCorner<D, D>() / r2;
            if (eps > 0) {
                soilState_.R[i] = soil::artificialStress<D>(sigma_[i], S.rho[i], eps);
                soilState_.tensile[i] = (soilState_.R[i].array() != 0).any();
            }
            soilState_.rho[i] = S.rho[i];
            soilState_.m[i] = S.m[i];
            soilState_.v[i] = S.v[i];
        }
    }

    Schemes s_;
    SkeletonProperties sk_;
    Vec<D> g_;
    Real loadFactor_ = 1;  // the surcharge's share of q now
    Box<D> box_;
    Real dp_;
    K kernel_;
    WallBodies<D> bodies_;
    Real maxCo_ = 0.25, rhoRef_ = 1, cellVolume_ = 1;
    soil::SkeletonParams<D> prm_;
    CellList<D> wallCells_, orderCells_;
    VerletList<D> pairs_;
    CrossList<D> soilWall_, wallSoil_;
    std::vector<Vec<D>> wallAtBuild_;
    std::vector<Real> wallVolume_;
    std::vector<Tensor> sigma_, eps_, spin_;
    std::vector<SoilPointState> state_;
    soil::SkeletonPairState<D> soilState_, wallState_;
    std::vector<Vec<D>> poreAcc_;  // grad p/rho_s (empty: dry)
    std::vector<Real> share_;      // soilShares(), stepShares()
    bool renumbered_ = false;      // by this step's drift (renumbering())
    static constexpr const char* frictionField[3] = {"soilFrictionX", "soilFrictionY", "soilFrictionZ"};  // a Coulomb wall's [N]
    Real frictionStiffness_ = 0;  // its spring-sliders' [N/m]
    static constexpr const char* poreField[3] = {"poreGradientX", "poreGradientY", "poreGradientZ"};  // grad p/rho_s [m/s^2]
    std::vector<Vec<D>> waterX_;   // for the geostatic start only
    Real rhoW_ = 0;                // the liquid's rest density (0: dry)
    Real waterKw_ = 0;             // its bulk modulus rho0 c0^2 (an undrained start's B)
    std::vector<Real> undrainedU_; // an undrained start's excess pore pressure at each soil particle
    std::unique_ptr<SoilHalo<D>> halo_;        // a parallel run's ghosts and decomposition (a dry soil)
    std::optional<Decomposition<D>> resumed_;  // a parallel restart's saved decomposition
    WallBodies<D> allBodies_;                  // the bodies on a parallel run's whole wall set
};

}  // namespace sph
