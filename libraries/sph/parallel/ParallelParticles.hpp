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

// Collective: every process's walls on every process, in id order.
template <int D>
void replicateWalls(ParticleSet<D>& W) {
    ParticleSet<D> all(Phase::wall);
    for (const auto& b : Pstream::comm().allGatherBytes(packAll(W))) all.append(unpackParticles<D>(b, Phase::wall));
    sortById(all);
    W = std::move(all);
}

template <int D>
void removePlanFields(ParticleSet<D>& s) {
    for (const auto& f : LiquidHalo<D>::planFields()) s.extra.erase(f);
}

// The walls this process writes: those in its box.
template <int D>
ParticleSet<D> ownedWalls(const ParticleSet<D>& W, const Decomposition<D>& dec) {
    std::vector<std::uint32_t> mine;
    for (std::size_t w = 0; w < W.size(); ++w)
        if (dec.owner(W.x[w]) == Pstream::rank()) mine.push_back(std::uint32_t(w));
    ParticleSet<D> s = W;
    s.permute(mine);
    s.resize(mine.size());
    return s;
}

// Collective: the run's particles on the master, each phase in id order
// (the walls: each process's in its box), without the halo's bookkeeping
// fields; the other processes get an empty set.
template <int D>
Particles<D> gatherOnMaster(const Particles<D>& p, const Decomposition<D>& dec) {
    Particles<D> all;
    for (Phase ph : allPhases) {
        const Bytes mine = ph == Phase::wall ? packAll(ownedWalls(p.wall, dec)) : packAll(p[ph]);
        for (const auto& b : Pstream::comm().gather(mine, 0)) all[ph].append(unpackParticles<D>(b, ph));
        sortById(all[ph]);
        removePlanFields(all[ph]);
    }
    return all;
}

}  // namespace sph
