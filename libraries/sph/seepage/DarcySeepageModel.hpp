#pragma once
// Saturated seepage through a fixed soil skeleton in the Darcy limit
// (seepageSph, issue 16; docs/theory.md, "Seepage without sound waves").
// Slow seepage has no inertia and no acoustics worth resolving, so instead of
// the weakly compressible liquid each step solves for the piezometric head
// H = p/(rho0 g) + z:
//   div(K grad H) = 0   on the liquid particles (Brookshaw's Laplacian; free
//                       water is Darcy flow with conductivityRatio times the
//                       soil's largest K, hydrostatic to 1/ratio of the head),
//   p = 0               on each pond's level (dp/2 above its top particles) and
//                       on the outflow buffer's inner plane, by mirror images of
//                       the particles with the opposite pressure,
//   no flux             through walls (no wall pairs).
// The pond (free) water moves with q = -K grad H (corrected gradient). The
// saturated pore water keeps its distribution (theta = n does not change in a
// fixed saturated skeleton): its particles are the nodes of the solve and carry
// the pore velocity q/n as a field, and the pond water that enters the soil
// leaves it at the outflow, removed and counted (constantLevel: the pond is a
// reservoir held at its level). The step is set by the pond's motion, maxCo h/|v|.
#include "sph/seepage/HeadSolver.hpp"
#include "sph/seepage/SeepageGeometry.hpp"
#include "sph/solver/Schemes.hpp"
#include "sph/solver/StepModel.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace sph {

template <int D, class K>
class DarcySeepageModel : public StepModel<D> {
public:
    DarcySeepageModel(const Schemes& s, const SeepageControls& c, const SoilProperties& sp, Real rho0, const Vec<D>& g,
                      const Box<D>& box, Real dp)
        : s_(s), c_(c), rho0_(rho0), g_(g), up_(-g.normalized()), box_(box), h0_(s.hCoeff * dp),
          geo_(s, c, sp, rho0, g, box, dp) {}

    std::string describe() const override {
        std::ostringstream o;
        o << "Darcy limit, pressure-implicit: div(K grad H) = 0 each step, pond water at q = -K grad H, pore water held "
             "saturated; kernel " << s_.kernel << ", h = " << s_.hCoeff << " dp (per particle from its bulk volume)\n         "
          << c_.summary();
        return o.str();
    }
    Real h() const override { return h0_; }
    Real kernelRadius() const override { return K::supportFactor * h0_; }
    std::function<Real(Real)> kernelValue() const override { const Real h = h0_; return [h](Real r) { return K::W(r, h); }; }
    Real rho0() const override { return rho0_; }
    Vec<D> gravity() const override { return g_; }
    const Box<D>& domain() const override { return box_; }
    std::string stepLog() const override {
        const auto& level = geo_.ponds().level;
        std::ostringstream o;
        o << last_.line(c_.preconditioner) << "\nFree surface: " << geo_.surfaceCount() << " particles in " << level.size()
          << " pond(s), level";
        for (std::size_t k = 0; k < std::min<std::size_t>(level.size(), 4); ++k) o << ' ' << level[k];
        o << (level.size() > 4 ? " ... m" : " m");
        for (const Real q : geo_.outletFluxes()) o << "\nOutlet: mean seepage velocity out q = " << q << " m/s";
        return o.str();
    }
    std::string statistics() const override {
        std::ostringstream o;
        o << "Pond water into the soil (let out at the outflow): " << absorbed_ << " particles\n"
          << "Head solves: " << solves_ << ", conjugate-gradient iterations " << iterations_ << " (mean "
          << (solves_ ? double(iterations_) / double(solves_) : 0.0) << ", max " << maxIterations_ << ")\n";
        return o.str();
    }

    void initialise(Particles<D>& p, Real, bool freshStart) override {
        geo_.setupSolid(p);
        auto& L = p.liquid;
        const bool ownState = !freshStart && L.hasField("head") && L.hasField("pondWater");  // seepageSph wrote it
        for (const char* f : {"head", "porosity", "smoothingLength"})
            if (!L.hasField(f)) L.addField(f);
        if (!L.hasField("pondWater")) {
            // The start's split between free (pond) water and the soil's pore water.
            L.addField("pondWater");
            geo_.update(p);
            auto& pond = L.field("pondWater");
            for (std::size_t i = 0; i < L.size(); ++i) pond[i] = !geo_.inSoil(i, L);
        }
        // A restart keeps the written head and velocity: re-solving from the
        // converged head would move it by the solver's tolerance, and the run
        // would no longer equal an uninterrupted one. A fresh start (or a state
        // another solver wrote) solves
        // until the outlet's pressure gradient, which its images read from the
        // last head, has settled (each pass moves it by about delta/L).
        if (ownState) return solve(p, /*keepState=*/true);
        for (int pass = 0; pass < startPasses; ++pass) solve(p, false);
    }

    // The pond water sets the step (the pore water does not move).
    StepLimit stableStep(const Particles<D>& p) const override {
        const auto& L = p.liquid;
        const auto& h = L.extra.at("smoothingLength");
        const auto& pond = L.extra.at("pondWater");
        Real rate = 0;  // max |v_i| / h_i
        for (std::size_t i = 0; i < L.size(); ++i)
            if (pond[i] != 0 && !c_.constantLevel) rate = std::max(rate, L.v[i].norm() / h[i]);
        return {rate > 0 ? maxCo_ / rate : Real(1e300), "advective"};
    }

    void step(Particles<D>& p, Real, Real dt, long, StepReport<D>& rep) override {
        auto& L = p.liquid;
        if (!c_.constantLevel) {
            Timers::Scope sc(this->timers_, "advection");
            kickDrift(L, box_, dt, rep, /*kick=*/false, &L.field("pondWater"));  // the pond water alone
        }
        if (rep.nonFinite) return;
        bool current;
        {
            Timers::Scope sc(this->timers_, "geometry");
            geo_.update(p);
            current = intoSoil(L, rep) == 0;  // nothing removed: the geometry holds for the solve
        }
        solve(p, false, current);
    }

    void setMaxCo(Real c) { maxCo_ = c; }

private:
    static constexpr int startPasses = 4;

    Real height(const Vec<D>& x) const { return up_.dot(x); }

    // Pond water that has entered the soil (more than half its support soil)
    // joins the saturated pore water, so the same volume leaves at the outflow:
    // it is removed and counted as outflow.
    std::size_t intoSoil(ParticleSet<D>& L, StepReport<D>& rep) {
        const auto& pond = L.field("pondWater");
        std::vector<char> entered(L.size(), 0);
        std::size_t count = 0;
        for (std::size_t i = 0; i < L.size(); ++i) count += entered[i] = pond[i] != 0 && geo_.inSoil(i, L);
        if (count) L.erase(entered);
        absorbed_ += count;
        rep.outflow += count;
        return count;
    }

    // geometryCurrent: geo_.update(p) has run on these particles already.
    void solve(Particles<D>& p, bool keepState, bool geometryCurrent = false) {
        auto& L = p.liquid;
        const std::size_t N = L.size();
        if (!geometryCurrent) {
            Timers::Scope sc(this->timers_, "geometry");
            geo_.update(p);
        }
        if (N == 0) return;
        {
            Timers::Scope sc(this->timers_, "boundaries");
            geo_.boundaries(p);
        }
        if (keepState) return;
        {
            Timers::Scope sc(this->timers_, "volumes");
            geo_.normaliseVolumes(p);
            geo_.corrections(p);
        }
        if (!geo_.hasBoundary())
            throw std::runtime_error("seepage: no free surface and no outflow buffer, so nothing fixes the head (give the water a "
                                     "free surface, or an outflow face with outflowBuffer in constant/domain)");
        auto& head = L.field("head");
        const auto& h = L.field("smoothingLength");
        const auto& V = geo_.volume();
        const auto& buffer = geo_.inBuffer();
        std::vector<int> unknown(N, -1);
        int n = 0;
        for (std::size_t i = 0; i < N; ++i)
            if (!buffer[i]) unknown[i] = n++;
        {
            Timers::Scope sc(this->timers_, "assembly");
            // -div(K grad H)_i V_i = sum_j c_ij (H_i - H_j), c_ij = 2 K_ij V_i V_j (-F_ij), the mirror
            // images included: symmetric positive definite.
            entries_.clear();
            rhs_.assign(n, 0);
            guess_.resize(n);
            for (std::size_t i = 0; i < N; ++i) {
                const int r = unknown[i];
                if (r < 0) continue;
                Real diag = 0;
                geo_.forPairs(L, h, i, [&](std::uint32_t j, const Vec<D>&, Real, Real F, Real Kij) {
                    const Real cij = -2 * Kij * V[i] * V[j] * F;
                    diag += cij;
                    entries_.push_back({r, unknown[j], -cij});
                });
                geo_.forGhosts(L, h, i, [&](std::uint32_t j, const Vec<D>&, Real, Real F, Real Kij, Real sj) {
                    // c (H_i - H_j') = c (H_i + H_j - s_j)
                    const Real cij = -2 * Kij * V[i] * V[j] * F;
                    diag += cij;
                    entries_.push_back({r, unknown[j], cij});
                    rhs_[r] += cij * sj;
                });
                entries_.push_back({r, r, diag});
                guess_[r] = head[i];
            }
        }
        {
            Timers::Scope sc(this->timers_, "head solve");
            last_ = solveHead(n, entries_, rhs_, guess_, c_);
        }
        ++solves_;
        iterations_ += last_.iterations;
        maxIterations_ = std::max(maxIterations_, last_.iterations);
        if (!last_.converged) {
            std::ostringstream o;
            o << "seepage: the head solve did not converge (" << last_.line(c_.preconditioner) << "); raise head/maxIter or the "
              << "tolerance in system/sphSolution";
            throw std::runtime_error(o.str());
        }
        for (std::size_t i = 0; i < N; ++i) {
            head[i] = unknown[i] >= 0 ? guess_[unknown[i]] : height(L.x[i]);  // the buffer: p = 0
            L.p[i] = rho0_ * g_.norm() * (head[i] - height(L.x[i]));
        }
        Timers::Scope sc(this->timers_, "velocity");
        velocities(p);
    }

    // v = q/n (pore water; pond water: q) with q_i = -M_i^-1 sum_j V_j K_ij (H_j - H_i) grad W_ij over the pairs and
    // the mirror images (exact for a linear head). The buffer's water is out of the
    // solve (the outflow plane's images stand in for it) and shows no velocity.
    void velocities(Particles<D>& p) {
        auto& L = p.liquid;
        const auto& head = L.field("head");
        const auto& h = L.field("smoothingLength");
        const auto& n = L.field("porosity");
        const auto& pond = L.field("pondWater");
        const auto& V = geo_.volume();
        const auto& buffer = geo_.inBuffer();
        const long N = long(L.size());
#pragma omp parallel for schedule(static)
        for (long i = 0; i < N; ++i) {
            L.a[i].setZero();
            if (buffer[i]) { L.v[i].setZero(); continue; }
            Vec<D> flux = Vec<D>::Zero();
            geo_.forPairs(L, h, std::size_t(i), [&](std::uint32_t j, const Vec<D>& xij, Real, Real F, Real Kij) {
                flux += V[j] * Kij * (head[j] - head[i]) * F * xij;
            });
            geo_.forGhosts(L, h, std::size_t(i), [&](std::uint32_t j, const Vec<D>& xij, Real, Real F, Real Kij, Real sj) {
                flux += V[j] * Kij * (sj - head[j] - head[i]) * F * xij;
            });
            L.v[i] = -(geo_.correction(std::size_t(i)) * flux) / (pond[i] != 0 ? Real(1) : n[i]);  // free water: v = q
        }
        geo_.measureOutlets(L);
    }

    Schemes s_;
    SeepageControls c_;
    Real rho0_;
    Vec<D> g_, up_;
    Box<D> box_;
    Real h0_;
    Real maxCo_ = 0.25;
    SeepageGeometry<D, K> geo_;
    std::vector<Real> rhs_, guess_;
    std::vector<MatrixEntry> entries_;
    SolveReport last_;
    long solves_ = 0, iterations_ = 0;
    int maxIterations_ = 0;
    std::size_t absorbed_ = 0;
};

}  // namespace sph
