#pragma once
// Whole-run views of a parallel run's particles, for what only the master
// does (VTK, function objects) and for the walls every process keeps.
#include "sph/parallel/Decomposition.hpp"
#include "sph/parallel/LiquidHalo.hpp"
#include "sph/parallel/ParticleBuffer.hpp"
#include "sph/parallel/Pstream.hpp"

#include <algorithm>
#include <numeric>

namespace sph {

template <int D>
void sortById(ParticleSet<D>& s) {
    std::vector<std::uint32_t> order(s.size());
    std::iota(order.begin(), order.end(), 0u);
    std::stable_sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) { return s.id[a] < s.id[b]; });
    s.permute(order);
}

// Collective: every process's particles of S's phase on every process, in id
// order (the walls, which every process keeps whole).
template <int D>
void replicate(ParticleSet<D>& S) {
    ParticleSet<D> all(S.phase);
    for (const auto& b : Pstream::comm().allGatherBytes(packAll(S))) all.append(unpackParticles<D>(b, S.phase));
    sortById(all);
    S = std::move(all);
}

// Whether every process keeps the phase whole (replicate): it writes only its
// own box's part. `decomposed`: the phase the run decomposes (the liquid, or a dry moving soil).
inline bool replicated(Phase ph, Phase decomposed) { return ph != decomposed; }

template <int D>
void removePlanFields(ParticleSet<D>& s) {
    for (const auto& f : LiquidHalo<D>::planFields()) s.extra.erase(f);
}

// The part of a replicated set (walls, a fixed soil) this process writes: the particles in its box.
template <int D>
ParticleSet<D> ownedPart(const ParticleSet<D>& W, const Decomposition<D>& dec) {
    std::vector<std::uint32_t> mine;
    for (std::size_t w = 0; w < W.size(); ++w)
        if (dec.owner(W.x[w]) == Pstream::rank()) mine.push_back(std::uint32_t(w));
    ParticleSet<D> s = W;
    s.permute(mine);
    s.resize(mine.size());
    return s;
}

// Collective: the run's particles on the master, each phase in id order
// (walls and soil: each process's in its box), without the halo's bookkeeping
// fields; the other processes get an empty set.
template <int D>
Particles<D> gatherOnMaster(const Particles<D>& p, const Decomposition<D>& dec, Phase decomposed = Phase::liquid) {
    Particles<D> all;
    for (Phase ph : allPhases) {
        const Bytes mine = replicated(ph, decomposed) ? packAll(ownedPart(p[ph], dec)) : packAll(p[ph]);
        for (const auto& b : Pstream::comm().gather(mine, 0)) all[ph].append(unpackParticles<D>(b, ph));
        sortById(all[ph]);
        removePlanFields(all[ph]);
    }
    return all;
}

}  // namespace sph
