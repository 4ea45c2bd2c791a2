#pragma once
// The moving soil's pair loops (Bui et al. 2008, docs/theory.md "Mobile soil"):
//  - rates: the velocity gradient L = sum_j V_j (v_j - v_i) (x) grad_i W_ij,
//    hence the strain rate (L + L^T)/2 and spin (L - L^T)/2 the law reads, and
//    the continuity rate drho_i/dt = sum_j m_j (v_i - v_j).grad_i W_ij;
//  - momentum: dv_i/dt = sum_j m_j (sigma_i/rho_i^2 + sigma_j/rho_j^2
//    + (R_i + R_j) f_ij^n - Pi_ij I) grad_i W_ij + g - damping v_i,
//    R the artificial stress (SoilStress.hpp), f_ij = W(r)/W(dp), Pi_ij
//    Monaghan's artificial viscosity on the P-wave speed;
//  - wall contact: a soil particle closer than contact.range to a wall
//    particle is pushed back in proportion to the overlap (a penalty with the
//    soil's own stiffness, GranularModel), so that no stress state drives it
//    into the wall;
//  - wall friction (a Coulomb wall): a wall particle's pairs push the soil
//    along its normal n_k only (N_k in all); across it, a spring-slider
//    (Cundall & Strack 1979) per wall particle: its force F_k grows by
//    -k_t (v_slip across n_k) dt, is kept at most tan(delta) max(N_k, 0), and
//    is shared among the soil in its support by W_ki / sum_i W_ki.
// Walls enter as neighbours with the state SoilWallState.hpp gives them.
#include "sph/core/ThreadShares.hpp"
#include "sph/neighbours/CrossList.hpp"
#include "sph/neighbours/VerletList.hpp"
#include "sph/particles/ParticleSet.hpp"
#include "sph/soil/SoilStress.hpp"
#include "sph/soil/WallContact.hpp"

#include <cmath>
#include <vector>

namespace sph::soil {

// Per-particle inputs of the momentum pairs, refreshed each step.
template <int D>
struct SkeletonPairState {
    std::vector<Mat<D>> A;  // sigma/rho^2 in the plane of motion
    std::vector<Mat<D>> R;  // artificial stress (already over rho^2)
    std::vector<char> tensile;  // R != 0: only a tensile stress has one
    std::vector<Real> rho, m;
    std::vector<Vec<D>> v;
    // A Coulomb wall's (else empty): its normal into the soil, its Shepard sum
    // sum_i W_ki over the soil, the soil's velocity relative to it there, and
    // its friction force on the soil (wallFriction).
    std::vector<Vec<D>> n, slip, friction;
    std::vector<Real> sumW;
    void resize(std::size_t k) {
        A.resize(k); R.assign(k, Mat<D>::Zero()); tensile.assign(k, 0); rho.resize(k); m.resize(k); v.resize(k);
    }
};

template <int D>
struct SkeletonParams {
    Real alpha = 0, beta = 0, c = 0, h = 0;
    Real stressExponent = 2.55, Wdp = 1;  // W(dp), the artificial stress's reference
    bool artificialStress = false;
    Real damping = 0;
    Vec<D> g = Vec<D>::Zero();
    WallContact contact;  // the push back from the walls (WallContact.hpp; 0 range: off)
};

// The acceleration of soil particle i due to neighbour j (soil, or a wall with its soil state).
template <int D, class K>
struct SkeletonPair {
    const K& kernel;
    const SkeletonParams<D>& prm;
    Mat<D> Ai, Ri;
    bool tensileI;
    Vec<D> vi;
    Real rhoi;

    Vec<D> operator()(const Mat<D>& Aj, const Mat<D>& Rj, bool tensileJ, Real mj, Real rhoj, const Vec<D>& vj, const Vec<D>& xij, Real r2) const {
        const Real r = std::sqrt(r2), F = kernel.F(r);
        Mat<D> T = Ai + Aj;
        // R_i + R_j = 0 for a pair in compression: no pow (it was 10 % of a coupled step).
        if (prm.artificialStress && (tensileI || tensileJ)) T += std::pow(kernel.W(r) / prm.Wdp, prm.stressExponent) * (Ri + Rj);
        Vec<D> acc = mj * F * (T * xij);
        // Approaching pairs only (vx < 0), without a branch: in a flowing soil
        // the sign is a coin toss for the branch predictor.
        const Real vx = std::min((vi - vj).dot(xij), Real(0));
        const Real mu = prm.h * vx / (r2 + Real(0.01) * prm.h * prm.h);
        const Real Pi = (-prm.alpha * prm.c * mu + prm.beta * mu * mu) / (Real(0.5) * (rhoi + rhoj));
        acc -= (mj * Pi * F) * xij;
        return acc;
    }
};

// Velocity gradient (as 3x3: plane strain in 2D) and continuity rate of each
// soil particle; with `share`, also the soil's share of each support,
// sum_j V_j W_ij with i itself, at the densities of the pass (a coupled soil's
// pore force reads it: a pass of its own over the pairs was 3 % of its step).
template <int D, class K>
void skeletonRates(const ParticleSet<D>& S, const VerletList<D>& pairs, const std::vector<Vec<D>>& wallX, const SkeletonPairState<D>& wall,
                   const std::vector<Real>& wallVolume, const CrossList<D>& soilWall, const K& kernel,
                   std::vector<Tensor>& eps, std::vector<Tensor>& spin, std::vector<Real>& drho, std::vector<Real>* share = nullptr) {
    const long N = static_cast<long>(S.size());
    const Real W0 = kernel.W(0);
#pragma omp parallel for schedule(static)
    for (long i = 0; i < N; ++i) {
        Mat<D> L = Mat<D>::Zero();
        Real dr = 0, sh = S.m[i] / S.rho[i] * W0;
        const Vec<D> vi = S.v[i];
        pairs.forEach(std::size_t(i), S.x, [&](std::uint32_t j, const Vec<D>& xij, Real r2) {
            const Real r = std::sqrt(r2);
            const Vec<D> gradW = kernel.F(r) * xij;
            const Vec<D> vji = S.v[j] - vi;
            L.noalias() += (S.m[j] / S.rho[j]) * vji * gradW.transpose();
            dr -= S.m[j] * vji.dot(gradW);
            if (share) sh += S.m[j] / S.rho[j] * kernel.W(r);
        });
        if (share) (*share)[i] = sh;
        soilWall.forEach(std::size_t(i), S.x, wallX, [&](std::uint32_t k, const Vec<D>& xik, Real r2) {
            const Vec<D> gradW = kernel.F(std::sqrt(r2)) * xik;
            const Vec<D> vki = wall.v[k] - vi;
            L.noalias() += wallVolume[k] * vki * gradW.transpose();
            dr -= S.rho[i] * wallVolume[k] * vki.dot(gradW);
        });
        Tensor G = Tensor::Zero();
        G.template topLeftCorner<D, D>() = L;
        eps[i] = Real(0.5) * (G + G.transpose());
        spin[i] = Real(0.5) * (G - G.transpose());
        drho[i] = dr;
    }
}

// The acceleration of soil particle i (mass mi) due to Coulomb wall particle
// k: the part along n_k of its contact and (near soil) its pair term, and the
// wall's share of its friction force.
template <int D, class K>
inline Vec<D> coulombWallPair(const SkeletonPair<D, K>& pair, const SkeletonParams<D>& prm, const SkeletonPairState<D>& wall,
                              std::uint32_t k, Real mi, const Vec<D>& xik, Real r2) {
    Vec<D> a = prm.contact.push(xik, r2);
    if (wall.m[k] > 0) a += pair(wall.A[k], Mat<D>::Zero(), false, wall.m[k], wall.rho[k], wall.v[k], xik, r2);
    const Vec<D>& n = wall.n[k];
    a = a.dot(n) * n;
    if (wall.sumW[k] > 0) a += (pair.kernel.W(std::sqrt(r2)) / (wall.sumW[k] * mi)) * wall.friction[k];
    return a;
}

template <bool Friction, int D, class K>
void skeletonAccelerationOf(ParticleSet<D>& S, const SkeletonPairState<D>& soil, const VerletList<D>& pairs,
                            const std::vector<Vec<D>>& wallX, const SkeletonPairState<D>& wall, const CrossList<D>& soilWall, const K& kernel,
                            const SkeletonParams<D>& prm, const std::vector<Vec<D>>* minusAcc) {
    const long N = static_cast<long>(S.size());
#pragma omp parallel for schedule(static)
    for (long i = 0; i < N; ++i) {
        const SkeletonPair<D, K> pair{kernel, prm, soil.A[i], soil.R[i], bool(soil.tensile[i]), S.v[i], S.rho[i]};
        Vec<D> a = prm.g - prm.damping * S.v[i];
        pairs.forEach(std::size_t(i), S.x, [&](std::uint32_t j, const Vec<D>& xij, Real r2) {
            a += pair(soil.A[j], soil.R[j], bool(soil.tensile[j]), S.m[j], S.rho[j], S.v[j], xij, r2);
        });
        const Real mi = S.m[i];
        soilWall.forEach(std::size_t(i), S.x, wallX, [&](std::uint32_t k, const Vec<D>& xik, Real r2) {
            if constexpr (Friction) {
                a += coulombWallPair(pair, prm, wall, k, mi, xik, r2);
            } else {  // the terms added one by one, as before Coulomb walls (the same round-off)
                if (wall.m[k] > 0) a += pair(wall.A[k], Mat<D>::Zero(), false, wall.m[k], wall.rho[k], wall.v[k], xik, r2);
                a += prm.contact.push(xik, r2);
            }
        });
        S.a[i] = minusAcc ? Vec<D>(a - (*minusAcc)[i]) : a;
    }
}

// Momentum of each soil particle into S.a, less minusAcc[i] where given (a
// coupled soil's grad p/rho_s: subtracted here, not in a pass of its own).
// Walls with a friction force (wallFriction) are Coulomb walls.
template <int D, class K>
void skeletonAcceleration(ParticleSet<D>& S, const SkeletonPairState<D>& soil, const VerletList<D>& pairs,
                          const std::vector<Vec<D>>& wallX, const SkeletonPairState<D>& wall, const CrossList<D>& soilWall, const K& kernel,
                          const SkeletonParams<D>& prm, const std::vector<Vec<D>>* minusAcc = nullptr) {
    if (wall.friction.empty()) skeletonAccelerationOf<false, D, K>(S, soil, pairs, wallX, wall, soilWall, kernel, prm, minusAcc);
    else skeletonAccelerationOf<true, D, K>(S, soil, pairs, wallX, wall, soilWall, kernel, prm, minusAcc);
}

// The force each wall particle's pairs put on the soil (Friction: as a Coulomb wall's).
template <bool Friction, int D, class K>
Vec<D> wallForceOnSoil(std::size_t k, const ParticleSet<D>& S, const SkeletonPairState<D>& soil, const std::vector<Vec<D>>& wallX,
                       const SkeletonPairState<D>& wall, const CrossList<D>& wallSoil, const K& kernel, const SkeletonParams<D>& prm) {
    Vec<D> f = Vec<D>::Zero();
    // Present soil only: between steps a parallel run's ghosts are gone (its loads are summed over the processes).
    wallSoil.forEachPresent(k, wallX, S.x, [&](std::uint32_t i, const Vec<D>& xki, Real r2) {
        const SkeletonPair<D, K> pair{kernel, prm, soil.A[i], soil.R[i], bool(soil.tensile[i]), S.v[i], S.rho[i]};
        const Vec<D> xik = -xki;
        if constexpr (Friction) {
            f += S.m[i] * coulombWallPair(pair, prm, wall, std::uint32_t(k), S.m[i], xik, r2);
        } else {
            f += S.m[i] * prm.contact.push(xik, r2);
            if (wall.m[k] > 0) f += S.m[i] * pair(wall.A[k], Mat<D>::Zero(), false, wall.m[k], wall.rho[k], wall.v[k], xik, r2);
        }
    });
    return f;
}

// A Coulomb wall's spring-sliders, before the step's forces: each grows by the
// soil's slip across n_k over dt (stiffness kt, a force per length), and
// turns with n_k (a moving wall's normal turns).
template <int D>
void advanceWallFriction(SkeletonPairState<D>& wall, Real kt, Real dt) {
    const long N = static_cast<long>(wall.n.size());
    wall.friction.resize(std::size_t(N), Vec<D>::Zero());
#pragma omp parallel for schedule(static)
    for (long k = 0; k < N; ++k) {
        const Vec<D>& n = wall.n[k];
        Vec<D> f = wall.friction[k] - (kt * dt) * (wall.slip[k] - wall.slip[k].dot(n) * n);
        wall.friction[k] = f - f.dot(n) * n;
    }
}

// ... and held to Coulomb's bound tan(delta) max(N_k, 0), N_k the push of the
// wall particle's pairs on the soil along n_k at the step's stresses.
template <int D, class K>
void limitWallFriction(const ParticleSet<D>& S, const SkeletonPairState<D>& soil, const std::vector<Vec<D>>& wallX,
                       SkeletonPairState<D>& wall, const CrossList<D>& wallSoil, const K& kernel, const SkeletonParams<D>& prm,
                       Real tanDelta) {
    const long N = static_cast<long>(wallX.size());
    wall.friction.resize(std::size_t(N), Vec<D>::Zero());
#pragma omp parallel for schedule(static, 64)
    for (long k = 0; k < N; ++k) {
        // The friction lies across n_k, so it adds nothing to the push.
        const Real push = wallForceOnSoil<true, D, K>(std::size_t(k), S, soil, wallX, wall, wallSoil, kernel, prm).dot(wall.n[k]);
        const Real limit = tanDelta * std::max(push, Real(0)), f = wall.friction[k].norm();
        if (f > limit) wall.friction[k] *= limit / f;
    }
}

// The soil's force on each wall particle: minus the reaction of the pair terms above.
template <int D, class K>
std::vector<Vec<D>> skeletonWallForces(const ParticleSet<D>& S, const SkeletonPairState<D>& soil,
                                       const std::vector<Vec<D>>& wallX, const SkeletonPairState<D>& wall,
                                       const CrossList<D>& wallSoil, const K& kernel, const SkeletonParams<D>& prm) {
    const long N = static_cast<long>(wallX.size());
    std::vector<Vec<D>> f(N, Vec<D>::Zero());
    const bool friction = !wall.friction.empty();
#pragma omp parallel for schedule(static)
    for (long k = 0; k < N; ++k)
        f[k] = friction ? Vec<D>(-wallForceOnSoil<true, D, K>(std::size_t(k), S, soil, wallX, wall, wallSoil, kernel, prm))
                        : Vec<D>(-wallForceOnSoil<false, D, K>(std::size_t(k), S, soil, wallX, wall, wallSoil, kernel, prm));
    return f;
}

}  // namespace sph::soil
