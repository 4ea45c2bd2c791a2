#pragma once
// A uniform surcharge q [Pa] on the soil's surface (mobileSoil surcharge,
// issue 13): the load of a flexible plate, or of a fill too wide to model,
// that a consolidation starts under. At the fresh start each column of the
// soil (SoilColumns, width dp) takes the force q dp^(D-1) along gravity,
// spread over its top rows (surchargeShares), held as an acceleration in the
// soil field `surcharge` (restart state; the particles keep it as they move).
// The geostatic and undrained starts count the load acting at the start in
// sigma_v (geostaticStress), so a start under it is at rest; surchargeRamp
// raises it smoothly (half a cosine) from t = 0. Soil that later rises above the loaded rows
// is not loaded: a load on the surface as it was, not a plate that follows.
#include "sph/particles/ParticleSet.hpp"
#include "sph/soil/SoilStress.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>

namespace sph::soil {

inline constexpr const char* surchargeField = "surcharge";

// Each soil particle's share of q as an acceleration [m/s^2]. The load is
// spread as the kernel sees the surface, f = q grad(chi) for the soil's
// smoothed indicator chi: particle i's weight is its volume times the
// downward part of -sum_j V_j grad_i W_ij (zero in the interior and at the
// floor), normalised per column to q dp^(D-1). On the top row alone the load
// left the stress alternating by +-3 % from row to row down to 10 dp.
// In a parallel run (each process its part of the soil, and ghosts without
// rows) the columns are centred on `first`, the whole soil's first particle,
// and `maxOver` and `sumOver` take the largest weight and the columns' totals
// over the processes (GranularModel's).
template <int D, class K, class Pairs>
std::vector<Real> surchargeShares(const ParticleSet<D>& S, const Pairs& pairs, const K& kernel, const Vec<D>& g, Real dp, Real q,
                                  const Vec<D>* first = nullptr, const std::function<Real(Real)>& maxOver = {},
                                  const std::function<void(ColumnValues&)>& sumOver = {}) {
    SoilColumns<D> column(g, dp);
    if (first) column.centredOn(*first);
    else if (!S.empty()) column.centredOn(S.x.front());
    std::vector<Real> w(S.size(), 0);
    for (std::size_t i = 0; i < S.size(); ++i) {
        Vec<D> grad = Vec<D>::Zero();
        pairs.forEach(i, S.x, [&](std::uint32_t j, const Vec<D>& xij, Real r2) {
            grad += (S.m[j] / S.rho[j] * kernel.F(std::sqrt(r2))) * xij;
        });
        w[i] = S.m[i] / S.rho[i] * std::max(Real(0), -column.up.dot(grad));
    }
    // The interior's sums are round-off of a symmetric lattice: not loaded.
    Real wMax = S.empty() ? 0 : *std::max_element(w.begin(), w.end());
    if (maxOver) wMax = maxOver(wMax);
    for (auto& wi : w)
        if (wi < Real(1e-6) * wMax) wi = 0;
    ColumnValues total;  // per column (a ghost's w is 0: its row is empty)
    for (std::size_t i = 0; i < S.size(); ++i) total[column(S.x[i])] += w[i];
    if (sumOver) sumOver(total);
    std::vector<Real> a(S.size(), 0);
    const Real force = q * std::pow(dp, D - 1);
    for (std::size_t i = 0; i < S.size(); ++i) {
        const Real t = total[column(S.x[i])];
        if (t > 0) a[i] = force * w[i] / (t * S.m[i]);
    }
    return a;
}

// S.a += factor times the surcharge along gravity (nothing without the field).
template <int D>
void addSurcharge(ParticleSet<D>& S, const Vec<D>& g, Real factor) {
    if (!S.hasField(surchargeField) || factor == 0) return;
    const Real* a = S.field(surchargeField).data();
    const Vec<D> down = factor * g / g.norm();
    const long N = static_cast<long>(S.size());
#pragma omp parallel for schedule(static)
    for (long i = 0; i < N; ++i) S.a[i] += a[i] * down;
}

}  // namespace sph::soil
