#pragma once
// Per-particle factors the pair loops read for every neighbour: the volume
// m/rho and p/rho^2. Computed once per particle per loop, they take three
// divisions out of each pair evaluation.
#include "sph/particles/ParticleSet.hpp"

#include <vector>

namespace sph {

struct PairFactors {
    std::vector<Real> volume;         // m / rho
    std::vector<Real> pOverRho2;      // p / rho^2 (only with pressure)

    template <int D>
    void fill(const ParticleSet<D>& liq, bool withPressure) {
        const long N = static_cast<long>(liq.size());
        volume.resize(N);
        if (withPressure) pOverRho2.resize(N);
#pragma omp parallel for schedule(static)
        for (long i = 0; i < N; ++i) {
            volume[i] = liq.m[i] / liq.rho[i];
            if (withPressure) pOverRho2[i] = liq.p[i] / (liq.rho[i] * liq.rho[i]);
        }
    }
};

}  // namespace sph
