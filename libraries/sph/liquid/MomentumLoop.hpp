#pragma once
// Liquid momentum equation, MODEL.md §3: symmetric pressure gradient,
// Morris et al. (1997) laminar viscosity, optional Monaghan artificial
// viscosity, and gravity. laminarMonaghan is the central laminar form of
// Monaghan (2005), 2(d+2) mu/(rho_i rho_j) (v_ij.x_ij)/(r^2 + eta^2) along
// grad W: each pair's force lies along x_ij, so it conserves angular momentum,
// where Morris's (along v_ij) lets a rotating flow lose torque between the
// walls (a Couette cell: the inner cylinder's torque 40 % below the outer's). Walls enter with their Adami pressure and ghost velocity.
#include "sph/neighbours/CrossList.hpp"
#include "sph/liquid/PairFactors.hpp"
#include "sph/neighbours/VerletList.hpp"
#include "sph/particles/ParticleSet.hpp"
#include "sph/solver/Schemes.hpp"

#include <cmath>

namespace sph {

template <int D>
struct MomentumParams {
    Real mu = 1e-3;
    Real alpha = 0;     // artificial viscosity
    Real c0 = 0;
    Real h = 0;
    Vec<D> g = Vec<D>::Zero();
    Real centralFactor = 2 * (D + 2);  // laminarMonaghan's xi (centralViscosityFactor)
};

// laminarMonaghan's constant: 2(d+2) in the continuum, divided by what the
// discrete sum gives on the square (cubic) lattice of spacing dp, so that the
// operator is exact there for a quadratic velocity (Laplacian 2). On the
// lattice the bare 2(d+2) gives 0.938 of the viscosity with the cubic spline
// at h = 1.5 dp (0.964 at 2 dp): the Poiseuille profile 6.6 % fast and a
// Couette cell's torque 6-10 % low. Morris's form sums to 0.995 there.
template <int D, class K>
Real centralViscosityFactor(const K& kernel, Real dp) {
    const Real h = kernel.h(), eta2 = Real(0.01) * h * h, V = std::pow(dp, D);
    const int n = int(std::ceil(kernel.radius() / dp)) + 1;
    Real sum = 0;
    const int nz = D == 3 ? n : 0;
    for (int i = -n; i <= n; ++i)
        for (int j = -n; j <= n; ++j)
            for (int k = -nz; k <= nz; ++k) {
                const Real x = i * dp, y = j * dp, z = k * dp, r2 = x * x + y * y + z * z;
                if (r2 == 0) continue;
                sum -= V * x * x * y * y * kernel.F(std::sqrt(r2)) / (r2 + eta2);
            }
    // u_x = y^2: the operator gives xi sum nu, the exact value is 2 nu.
    return 2 / sum;
}

// The acceleration of liquid particle i due to one neighbour j (liquid, or a
// wall with its Adami state): the momentum loop sums it, and wallPairForces
// takes its reaction on the walls.
template <int D, class K, Viscosity Visc>
struct MomentumPair {
    const K& kernel;
    Real eta2, twoMu, ah;
    Vec<D> vi;
    Real rhoi, pi, viscI, centralMu;  // pi = p_i/rho_i^2, viscI = 2 mu/rho_i, centralMu = 2(d+2) mu/rho_i

    MomentumPair(const K& k, const MomentumParams<D>& prm, const Vec<D>& v, Real rho, Real pOverRho2)
        : kernel(k), eta2(Real(0.01) * prm.h * prm.h), twoMu(2 * prm.mu), ah(prm.alpha * prm.h * prm.c0), vi(v), rhoi(rho),
          pi(pOverRho2), viscI(twoMu / rho), centralMu(prm.centralFactor * prm.mu / rho) {}

    // Vj = mj/rhoj and Pj = pj/rhoj^2, precomputed per particle.
    Vec<D> operator()(Real mj, Real Pj, Real Vj, Real rhoj, const Vec<D>& vj, const Vec<D>& xij, Real r2) const {
        constexpr bool laminar = Visc == Viscosity::laminar || Visc == Viscosity::laminarArtificial;
        constexpr bool artificial = Visc == Viscosity::artificial || Visc == Viscosity::laminarArtificial;
        constexpr bool central = Visc == Viscosity::laminarMonaghan;
        const Real F = kernel.F(std::sqrt(r2));
        // Momentum-conserving form: -m_j (p_i/rho_i^2 + p_j/rho_j^2) grad W.
        const Real s = -mj * (pi + Pj);
        const Vec<D> vij = vi - vj;
        Vec<D> acc = (s * F) * xij;
        // F last: the kernel (after a square root) is the longest chain of the pair.
        if constexpr (laminar) acc += (viscI * Vj * r2 / (r2 + eta2) * F) * vij;
        if constexpr (central) acc += (centralMu * Vj * vij.dot(xij) * F / (r2 + eta2)) * xij;
        if constexpr (artificial) {
            const Real vx = vij.dot(xij);
            if (vx < 0) {
                const Real muij = vx / (r2 + eta2);
                // Pi_ij = -alpha c0 h mu_ij / rho_bar.
                acc += (mj * ah * muij / (Real(0.5) * (rhoi + rhoj)) * F) * xij;
            }
        }
        return acc;
    }
};

// A wall particle's fixed volume carries its extrapolated density (m = rho_w
// V_w); a fixed mass would leave a volume gap at the wall and a spurious force
// of order p/rho per unit length.
template <int D, class Pair>
Vec<D> wallPairTerm(const Pair& pair, const ParticleSet<D>& wall, const std::vector<Real>& wallVolume, std::uint32_t j,
                    const Vec<D>& xij, Real r2) {
    const Real rhoj = wall.rho[j];
    return pair(rhoj * wallVolume[j], wall.p[j] / (rhoj * rhoj), wallVolume[j], rhoj, wall.vb[j], xij, r2);
}

template <int D, class K, Viscosity Visc>
void liquidAcceleration(ParticleSet<D>& liq, const VerletList<D>& liqPairs, const ParticleSet<D>& wall,
                        const std::vector<Real>& wallVolume, const CrossList<D>& liquidWall, const K& kernel,
                        const MomentumParams<D>& prm, PairFactors& f) {
    const long N = static_cast<long>(liq.rows());  // a parallel run's ghosts are neighbours only
    f.fill(liq, true);
    const std::vector<Real>&V = f.volume, &P = f.pOverRho2;

#pragma omp parallel for schedule(static)
    for (long i = 0; i < N; ++i) {
        const MomentumPair<D, K, Visc> pair(kernel, prm, liq.v[i], liq.rho[i], P[i]);
        Vec<D> acc = prm.g;
        liqPairs.forEach(i, liq.x, [&](std::uint32_t j, const Vec<D>& xij, Real r2) {
            acc += pair(liq.m[j], P[j], V[j], liq.rho[j], liq.v[j], xij, r2);
        });
        liquidWall.forEach(i, liq.x, wall.x, [&](std::uint32_t j, const Vec<D>& xij, Real r2) {
            acc += wallPairTerm(pair, wall, wallVolume, j, xij, r2);
        });
        liq.a[i] = acc;
    }
}

// The force the liquid puts on each wall particle: minus the sum of m_i times
// each pair's term of liquidAcceleration (the same pairs, from the wall's side).
// Only a wallForces function object asks for it. In a parallel run each
// process counts its own liquid (the ghosts are gone between steps).
template <int D, class K, Viscosity Visc>
std::vector<Vec<D>> wallPairForces(const ParticleSet<D>& liq, const ParticleSet<D>& wall, const std::vector<Real>& wallVolume,
                                   const CrossList<D>& wallLiquid, const K& kernel, const MomentumParams<D>& prm) {
    const long N = static_cast<long>(wall.size());
    std::vector<Vec<D>> force(N, Vec<D>::Zero());
#pragma omp parallel for schedule(static)
    for (long j = 0; j < N; ++j) {
        Vec<D> sum = Vec<D>::Zero();
        wallLiquid.forEachPresent(j, wall.x, liq.x, [&](std::uint32_t i, const Vec<D>& xji, Real r2) {
            const Real rhoi = liq.rho[i];
            const MomentumPair<D, K, Visc> pair(kernel, prm, liq.v[i], rhoi, liq.p[i] / (rhoi * rhoi));
            sum -= liq.m[i] * wallPairTerm(pair, wall, wallVolume, std::uint32_t(j), Vec<D>(-xji), r2);
        });
        force[j] = sum;
    }
    return force;
}

}  // namespace sph
