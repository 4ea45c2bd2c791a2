#pragma once
// soilWaterSph -parallel with a fixed soil skeleton (issue 17): the liquid's
// halo (sph/parallel/LiquidHalo.hpp) for water in and around a soil that
// never moves. Each process keeps the soil within two halo widths of its box
// (what its own water, its ghosts and its walls sum over): at the start each
// sends every other the part of its processor folder's soil near that one's
// box, and they send again only when the boxes change (a rebalance) or the
// halo widens. No process holds the whole soil at any time. Each process
// writes the soil in its own box.
//
// What differs from the liquid alone:
// - The water's smoothing length follows its volume (adaptive h: h0 n^(-1/D)
//   in the pores, more where they are partly filled), so the halo is as wide
//   as 2 h_max + skin with h_max 25 % above the largest h the run has had;
//   when h grows past that, every process plans again, wider. The width is
//   saved with the cuts, so a restart plans the same ghosts.
// - A ghost's porosity is its owner's (refreshed after each neighbourhood
//   pass): its own sums over the walls would be cut where this process keeps
//   no walls (those beyond the halo width of its box).
// - Pressures and densities of the ghosts come after the EOS, and the walls'
//   Adami state (with its porosity-scaled density) after the wall pass, as
//   for the liquid alone.
// - With an outflow buffer a buffer particle reads the liquid at its mirror
//   point, up to twice the buffer's thickness away: the halo is that much
//   wider, and the ghosts' pressures (before the mirror pass) and velocities
//   (after the last half kick) come from their owners first.
#include "sph/parallel/LiquidHalo.hpp"
#include "sph/parallel/ParallelParticles.hpp"
#include "sph/parallel/Pstream.hpp"

#include <optional>

namespace sph {

template <int D>
class SoilWaterHalo {
public:
    // support: the kernel's support over h (2 for Wendland); skin: the lists' skin (a length);
    // reach: how much farther a particle's sums read (the outflow buffer's mirror points: twice its thickness).
    SoilWaterHalo(const Box<D>& domain, Real support, Real skin, double rebalance, Real reach = 0)
        : halo_(domain, 0, rebalance), support_(support), skin_(skin), reach_(reach) {}

    // Collective, at the start. hLargest: this process's largest smoothing length
    // of the first neighbourhood pass; W: every wall on entry, this process's on
    // return; S: this process's part of a partition of the soil on entry (its
    // processor folder's), the soil near its box on return.
    void start(ParticleSet<D>& L, ParticleSet<D>& S, ParticleSet<D>& W, const Decomposition<D>* resumed, Real hLargest) {
        if (resumed && resumed->haloWidth() > 0) {
            halo_.setWidth(resumed->haloWidth());
            hHalo_ = (resumed->haloWidth() - skin_ - reach_) / support_;
        } else {
            widen(Pstream::max(hLargest));
        }
        halo_.start(L, W, resumed);
        soilTotal_ = std::size_t(Pstream::sum(double(S.size())));
        gatherSoilNear(S);
    }

    // Collective, after the drift (owned liquid only): whether every process
    // plans its halo again this step. Then the liquid migrates, renumber()
    // may reorder what this process owns, and W is its walls anew.
    // hLargest: this process's largest h of this step's neighbourhood pass.
    // S: the soil this process keeps, which soilChanged() then says was gathered anew.
    template <class Renumber>
    bool plan(ParticleSet<D>& L, ParticleSet<D>& S, ParticleSet<D>& W, Real hLargest, bool renumberDue, Renumber&& renumber) {
        const Real h = Pstream::max(hLargest);
        const bool wider = h > hHalo_;
        if (wider) widen(h);
        const bool due = halo_.rebuildNeeded(L, W, renumberDue || wider, skin_);
        soilChanged_ = false;
        if (due) {
            halo_.redistribute(L, W, renumber);
            if (halo_.rebalances() != rebalancesKept_ || halo_.width() != widthKept_) gatherSoilNear(S);
        }
        return due;
    }
    bool soilChanged() const { return soilChanged_; }
    std::size_t soilTotal() const { return soilTotal_; }
    std::size_t soilKept() const { return soilKept_; }

    void appendGhosts(ParticleSet<D>& L, const std::vector<std::string>& extra = {}) { halo_.appendGhosts(L, extra); }
    void refreshGhosts(ParticleSet<D>& L) { halo_.refreshGhosts(L); }
    // Collective: the ghosts' velocities from their owners.
    void refreshVelocities(ParticleSet<D>& L) {
        std::vector<Real> v(D * L.size());
        for (std::size_t i = 0; i < L.rows(); ++i)
            for (int d = 0; d < D; ++d) v[D * i + d] = L.v[i][d];
        halo_.refreshValues(v, D);
        for (std::size_t i = L.rows(); i < L.size(); ++i)
            for (int d = 0; d < D; ++d) L.v[i][d] = v[D * i + d];
    }
    void refreshValues(std::vector<Real>& a) { halo_.refreshValues(a); }
    void refreshWalls(ParticleSet<D>& W) { halo_.refreshWalls(W); }
    void dropGhosts(ParticleSet<D>& L) const { halo_.dropGhosts(L); }
    void sumOverRanks(std::vector<Vec<D>>& f) const { halo_.sumOverRanks(f); }
    ParticleSet<D>& allWalls() { return halo_.allWalls(); }
    const std::vector<std::uint32_t>& wallIndex() const { return halo_.wallIndex(); }
    const Decomposition<D>& decomposition() const { return halo_.decomposition(); }
    const LiquidHalo<D>& liquidHalo() const { return halo_; }

private:
    // Collective: the soil within two halo widths of this process's box (its
    // water's and its ghosts' supports and its walls' porosity sums, with room
    // to spare), from every process's S, in id order, each particle once. The
    // processes' S cover the soil (a partition at the start; the kept parts
    // after, which overlap: a particle sent twice is kept once).
    void gatherSoilNear(ParticleSet<D>& S) {
        const int P = Pstream::nProcs();
        const Real keep = 2 * halo_.width();
        const auto& dec = halo_.decomposition();
        std::vector<Bytes> out(P);
        for (int q = 0; q < P; ++q) {
            std::vector<std::uint32_t> near;
            for (std::size_t k = 0; k < S.size(); ++k)
                if (dec.distance(q, S.x[k]) < keep) near.push_back(std::uint32_t(k));
            if (!near.empty()) out[q] = packParticles(S, near);
        }
        const auto in = Pstream::comm().allToAll(out);
        ParticleSet<D> kept = S;  // its fields, also where nothing comes
        kept.resize(0);
        for (const auto& b : in)
            if (!b.empty()) kept.append(unpackParticles<D>(b, S.phase));
        sortById(kept);
        std::vector<char> twice(kept.size(), 0);
        for (std::size_t k = 1; k < kept.size(); ++k) twice[k] = kept.id[k] == kept.id[k - 1];
        kept.erase(twice);
        S = std::move(kept);
        soilKept_ = S.size();
        rebalancesKept_ = halo_.rebalances();
        widthKept_ = halo_.width();
        soilChanged_ = true;
    }

    void widen(Real h) {
        hHalo_ = Real(1.25) * h;
        halo_.setWidth(support_ * hHalo_ + skin_ + reach_);
    }

    LiquidHalo<D> halo_;
    Real support_, skin_, reach_;
    Real hHalo_ = 0;  // the largest h the halo covers
    // The soil kept for these boxes and this width.
    long rebalancesKept_ = 0;
    Real widthKept_ = 0;
    bool soilChanged_ = false;
    std::size_t soilTotal_ = 0, soilKept_ = 0;
};

}  // namespace sph
