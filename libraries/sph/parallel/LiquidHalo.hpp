#pragma once
// The liquid's halo in a parallel run: each process owns the liquid in its
// subdomain and keeps, for the pair loops, ghost copies of the liquid that
// other processes own within the halo width (support + skin) of its box.
//
// Between neighbour-list builds the ghost lists stay fixed (the skin rule
// covers the motion in between, as for the Verlet list itself), so each step
// exchanges values only: positions, velocities, densities and masses after
// the drift, densities and pressures after the EOS, and the Adami state of
// the walls near a subdomain's faces. At a build (decided by all processes
// together) particles that left their box migrate to its owner and the lists
// are planned again; when the counts drift apart by more than `rebalance`
// the domain is decomposed anew.
//
// Every process keeps the whole wall set (they move by a prescribed motion,
// which each evaluates) but steps only the walls within the halo width of
// its box: a process's cost does not grow with the walls of the others. A
// wall's Adami state is exact only on the process whose box holds it (its
// liquid lies within the halo there), so that process sends it to the
// others that need it.
//
// The positions at the last plan are particle fields (haloX, haloY, haloZ),
// saved with the processor folders with the decomposition itself, so that a
// restart plans the same lists and rebuilds at the same steps as a run that
// did not stop: the results are the same, bit for bit.
//
// The halo serves the phase that is decomposed: the liquid, or a dry moving
// soil (GranularModel, whose walls' soil state needs a wider halo, see
// SoilHalo.hpp).
#include "sph/parallel/Decomposition.hpp"
#include "sph/parallel/ParticleBuffer.hpp"
#include "sph/parallel/Pstream.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <iostream>
#include <stdexcept>

namespace sph {

template <int D>
class LiquidHalo {
public:
    LiquidHalo(const Box<D>& domain, Real width, double rebalance, Phase phase = Phase::liquid)
        : dec_(domain), width_(width), rebalance_(rebalance), phase_(phase) {}

    const Decomposition<D>& decomposition() const { return dec_; }
    // Names of the fields that hold the positions of the last plan.
    static const std::array<std::string, 3>& planFields() {
        static const std::array<std::string, 3> n{"haloX", "haloY", "haloZ"};
        return n;
    }

    // Collective, at the start. `resumed`: the decomposition a parallel run
    // saved with the start folder (its particles carry their plan positions);
    // otherwise the liquid is decomposed here and sent to its owners.
    // W holds every wall on entry and this process's walls on return.
    void start(ParticleSet<D>& L, ParticleSet<D>& W, const Decomposition<D>* resumed) {
        allWalls_ = W;
        if (resumed && hasPlanFields(L) && hasPlanFields(W)) {
            dec_ = *resumed;
            nOwned_ = L.size();
            plan(L, W, /*fromFields=*/true);
            return;
        }
        decompose(L);
        migrate(L);
        nOwned_ = L.size();
        plan(L, W, false);
    }
    // Every wall, in the same order on every process (moving walls: place them at the step's time first).
    ParticleSet<D>& allWalls() { return allWalls_; }
    // The index in allWalls() of each of this process's walls.
    const std::vector<std::uint32_t>& wallIndex() const { return localWall_; }

    // Collective: whether every process rebuilds its lists this step (a local
    // reason: renumbering; a particle or wall moved half the skin since the
    // plan; particles removed).
    bool rebuildNeeded(const ParticleSet<D>& L, const ParticleSet<D>& W, bool localReason, Real skin) const {
        bool need = localReason || L.size() != nOwned_;
        if (!need) need = 2 * std::sqrt(std::max(maxShift2(L, L.size()), maxShift2(W, W.size()))) > skin;
        return Pstream::any(need);
    }

    // Collective, at a build: rebalance if due, migrate, renumber (reorder()
    // permutes the owned particles), plan the lists, choose the walls again
    // (allWalls() placed at the step's time).
    template <class Reorder>
    void redistribute(ParticleSet<D>& L, ParticleSet<D>& W, Reorder&& reorder) {
        if (rebalance_ > 0) {
            const auto counts = Pstream::comm().allGather({double(L.size())});
            double total = 0, most = 0;
            for (double c : counts) { total += c; most = std::max(most, c); }
            if (most > (1 + rebalance_) * total / double(counts.size())) {
                decompose(L);
                ++rebalances_;
                std::cout << "Rebalanced: the largest subdomain held " << long(most) << " of " << long(total)
                          << " " << phaseName(phase_) << " particles; decomposed again\n";
            }
        }
        migrate(L);
        reorder();
        nOwned_ = L.size();
        plan(L, W, false);
    }

    // Collective: appends this step's ghosts (positions, velocities, densities,
    // masses, and the fields named in `extra`).
    void appendGhosts(ParticleSet<D>& L, const std::vector<std::string>& extra = {}) {
        nOwned_ = L.size();
        std::vector<Bytes> out(peers_.size());
        std::vector<std::string> ghostFields{"position", "velocity", "density", "mass"};
        ghostFields.insert(ghostFields.end(), extra.begin(), extra.end());
        for (std::size_t k = 0; k < peers_.size(); ++k) out[k] = packParticles(L, send_[k], ghostFields);
        const auto in = Pstream::comm().exchange(peers_, out);
        recvCount_.assign(peers_.size(), 0);
        for (std::size_t k = 0; k < peers_.size(); ++k) {
            const ParticleSet<D> g = unpackParticles<D>(in[k], phase_);
            recvCount_[k] = g.size();
            L.append(g);
        }
        L.ghosts = L.size() - nOwned_;
    }
    // Collective: the ghosts' densities and pressures from their owners.
    void refreshGhosts(ParticleSet<D>& L) {
        std::vector<Bytes> out(peers_.size());
        for (std::size_t k = 0; k < peers_.size(); ++k) out[k] = packDensityPressure(L, send_[k]);
        const auto in = Pstream::comm().exchange(peers_, out);
        std::size_t at = nOwned_;
        for (std::size_t k = 0; k < peers_.size(); ++k) {
            unpackDensityPressure(in[k], L, at, recvCount_[k]);
            at += recvCount_[k];
        }
    }
    // Collective: the ghosts' values of a per-particle array (owned entries
    // first, then the ghosts, as appended) from their owners; `per` values a
    // particle (particle i's at per i ... per i + per - 1).
    void refreshValues(std::vector<Real>& a, std::size_t per = 1) {
        std::vector<Bytes> out(peers_.size());
        for (std::size_t k = 0; k < peers_.size(); ++k)
            for (auto i : send_[k])
                for (std::size_t c = 0; c < per; ++c) buffer::put(out[k], a[per * i + c]);
        const auto in = Pstream::comm().exchange(peers_, out);
        std::size_t at = per * nOwned_;
        for (std::size_t k = 0; k < peers_.size(); ++k) {
            if (in[k].size() != per * recvCount_[k] * sizeof(Real)) throw std::runtime_error("ghost refresh: size mismatch");
            buffer::Reader r(in[k]);
            for (std::size_t n = 0; n < per * recvCount_[k]; ++n) a[at++] = r.get<Real>();
        }
    }
    // Collective: the Adami state (pressure, density, ghost velocity) of the
    // walls whose box is another process's. The density comes as its owner
    // made it (a soil's walls scale it by their porosity).
    void refreshWalls(ParticleSet<D>& W) {
        std::vector<Bytes> out(peers_.size());
        for (std::size_t k = 0; k < peers_.size(); ++k)
            for (auto w : wallSend_[k]) { buffer::put(out[k], W.p[w]); buffer::put(out[k], W.rho[w]); buffer::put(out[k], W.vb[w]); }
        const auto in = Pstream::comm().exchange(peers_, out);
        for (std::size_t k = 0; k < peers_.size(); ++k) {
            buffer::Reader r(in[k]);
            for (auto w : wallRecv_[k]) {
                W.p[w] = r.get<Real>();
                W.rho[w] = r.get<Real>();
                W.vb[w] = r.get<Vec<D>>();
            }
        }
    }
    void dropGhosts(ParticleSet<D>& L) const {
        if (L.size() > nOwned_) L.resize(nOwned_);
        L.ghosts = 0;
    }
    // Collective: sums per-wall vectors (each process's share from its own liquid).
    void sumOverRanks(std::vector<Vec<D>>& f) const {
        if (f.empty()) return;
        Pstream::comm().allReduce(f.front().data(), int(f.size() * D), Communicator::Op::sum);
    }
    // Collective: a vector per wall of this process (its particles' pairs with
    // them) as one per wall of allWalls(), summed over the processes: the walls' loads.
    std::vector<Vec<D>> summedOverWalls(const std::vector<Vec<D>>& f) const {
        std::vector<Vec<D>> g(allWalls_.size(), Vec<D>::Zero());
        for (std::size_t k = 0; k < f.size(); ++k) g[localWall_[k]] = f[k];
        sumOverRanks(g);
        return g;
    }
    // The halo's width from the next plan on (a soil's liquid: its smoothing
    // lengths grew); saved with the decomposition, which a restart resumes.
    void setWidth(Real w) {
        width_ = w;
        dec_.setHaloWidth(w);
    }
    Real width() const { return width_; }
    std::size_t owned() const { return nOwned_; }
    long rebalances() const { return rebalances_; }
    std::size_t peers() const { return peers_.size(); }
    std::size_t ghosts() const {
        std::size_t n = 0;
        for (auto c : recvCount_) n += c;
        return n;
    }

private:
    static bool hasPlanFields(const ParticleSet<D>& S) {
        for (int d = 0; d < D; ++d) if (!S.hasField(planFields()[d])) return false;
        return true;
    }
    static Vec<D> planPosition(const ParticleSet<D>& S, std::size_t k) {
        Vec<D> x;
        for (int d = 0; d < D; ++d) x[d] = S.extra.at(planFields()[d])[k];
        return x;
    }
    static void setPlanFields(ParticleSet<D>& S) {
        for (int d = 0; d < D; ++d) {
            auto& f = S.addField(planFields()[d]);
            for (std::size_t k = 0; k < S.size(); ++k) f[k] = S.x[k][d];
        }
    }
    static Real maxShift2(const ParticleSet<D>& S, std::size_t n) {
        if (!hasPlanFields(S)) return 0;
        const Real* x0[3] = {};
        for (int d = 0; d < D; ++d) x0[d] = S.extra.at(planFields()[d]).data();
        Real d2 = 0;
        const long N = long(n);
#pragma omp parallel for schedule(static) reduction(max : d2)
        for (long k = 0; k < N; ++k) {
            Real s = 0;
            for (int d = 0; d < D; ++d) s += (S.x[k][d] - x0[d][k]) * (S.x[k][d] - x0[d][k]);
            d2 = std::max(d2, s);
        }
        return d2;
    }

    // Every process's liquid positions, then the same bisection everywhere.
    void decompose(const ParticleSet<D>& L) {
        Bytes mine;
        for (const auto& x : L.x) buffer::put(mine, x);
        std::vector<Vec<D>> all;
        for (const auto& b : Pstream::comm().allGatherBytes(mine)) {
            buffer::Reader r(b);
            while (!r.done()) all.push_back(r.get<Vec<D>>());
        }
        const Real saved = dec_.haloWidth();
        dec_ = Decomposition<D>(all, Pstream::nProcs(), dec_.domain());
        dec_.setHaloWidth(saved);
    }

    // Each owned particle outside this box goes to the process whose box holds it.
    void migrate(ParticleSet<D>& L) {
        const int P = Pstream::nProcs(), me = Pstream::rank();
        std::vector<std::vector<std::uint32_t>> go(P);
        std::vector<char> drop(L.size(), 0);
        bool any = false;
        for (std::size_t i = 0; i < L.size(); ++i) {
            const int q = dec_.owner(L.x[i]);
            if (q != me) { go[q].push_back(std::uint32_t(i)); drop[i] = 1; any = true; }
        }
        if (!Pstream::any(any)) return;
        std::vector<Bytes> out(P);
        for (int q = 0; q < P; ++q) if (!go[q].empty()) out[q] = packParticles(L, go[q]);
        const auto in = Pstream::comm().allToAll(out);
        L.erase(drop);
        for (int q = 0; q < P; ++q)
            if (!in[q].empty()) L.append(unpackParticles<D>(in[q], phase_));
    }

    // The ghost and wall lists for the positions of the plan, and this
    // process's walls: those within the halo width of its box (in the order
    // of allWalls(), so that a sender's and a receiver's lists agree).
    void plan(ParticleSet<D>& L, ParticleSet<D>& W, bool fromFields) {
        const int me = Pstream::rank();
        if (!fromFields) { setPlanFields(L); setPlanFields(allWalls_); }
        // The Adami state of the walls kept so far goes with them (the next
        // density pass reads it before the walls' pass renews it).
        allWalls_.vb.resize(allWalls_.size(), Vec<D>::Zero());
        if (W.size() == localWall_.size())
            for (std::size_t k = 0; k < W.size(); ++k) {
                const auto g = localWall_[k];
                allWalls_.p[g] = W.p[k];
                allWalls_.rho[g] = W.rho[k];
                allWalls_.vb[g] = W.vb[k];
            }
        localWall_.clear();
        for (std::size_t w = 0; w < allWalls_.size(); ++w)
            if (dec_.distance(me, planPosition(allWalls_, w)) < width_) localWall_.push_back(std::uint32_t(w));
        std::vector<Vec<D>> vb(localWall_.size());
        for (std::size_t k = 0; k < vb.size(); ++k) vb[k] = allWalls_.vb[localWall_[k]];
        W = allWalls_;
        W.permute(localWall_);
        W.resize(localWall_.size());
        W.vb = std::move(vb);
        peers_ = dec_.neighbours(me, width_);
        const std::size_t K = peers_.size();
        send_.assign(K, {});
        wallSend_.assign(K, {});
        wallRecv_.assign(K, {});
        for (std::size_t i = 0; i < nOwned_; ++i) {
            const Vec<D> x = planPosition(L, i);
            for (std::size_t k = 0; k < K; ++k)
                if (dec_.distance(peers_[k], x) < width_) send_[k].push_back(std::uint32_t(i));
        }
        for (std::size_t w = 0; w < W.size(); ++w) {
            const Vec<D> x = planPosition(W, w);
            const int o = dec_.owner(x);
            for (std::size_t k = 0; k < K; ++k) {
                if (o == me && dec_.distance(peers_[k], x) < width_) wallSend_[k].push_back(std::uint32_t(w));
                if (o == peers_[k] && dec_.distance(me, x) < width_) wallRecv_[k].push_back(std::uint32_t(w));
            }
        }
    }

    Decomposition<D> dec_;
    ParticleSet<D> allWalls_{Phase::wall};
    std::vector<std::uint32_t> localWall_;
    Real width_;
    double rebalance_;
    Phase phase_;  // the phase decomposed
    std::vector<int> peers_;
    std::vector<std::vector<std::uint32_t>> send_, wallSend_, wallRecv_;
    std::vector<std::size_t> recvCount_;
    std::size_t nOwned_ = 0;
    long rebalances_ = 0;
};

}  // namespace sph
