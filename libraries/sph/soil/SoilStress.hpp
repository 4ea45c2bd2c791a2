#pragma once
// The moving soil's stress, kept as per-particle fields of the solid set so
// that time folders store it (exact restarts) and VTK shows it (issue 13):
// the components stressXX, stressYY, stressZZ, stressXY (and stressXZ,
// stressYZ in 3D; plane strain in 2D keeps stressZZ), the law's accumulated
// plasticStrain, and for ParaView the mean stress p' = tr(sigma)/3 and the
// von Mises stress sqrt(3 J2). Tension is positive (ConstitutiveLaw.hpp).
#include "sph/particles/ParticleSet.hpp"
#include "sph/soil/ConstitutiveLaw.hpp"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <vector>

namespace sph::soil {

template <int D>
using Mat = Eigen::Matrix<Real, D, D>;

namespace stressField {
inline constexpr const char* components[6] = {"stressXX", "stressYY", "stressZZ", "stressXY", "stressXZ", "stressYZ"};
inline constexpr int row[6] = {0, 1, 2, 0, 0, 1}, col[6] = {0, 1, 2, 1, 2, 2};
inline constexpr const char* plasticStrain = "plasticStrain";
inline constexpr const char* meanStress = "meanStress";
inline constexpr const char* vonMises = "vonMises";
inline constexpr int count(int D) { return D == 2 ? 4 : 6; }
}  // namespace stressField

// Adds the stress fields (zero) where the set lacks them; true if any was added.
template <int D>
bool addStressFields(ParticleSet<D>& S) {
    bool added = false;
    for (int c = 0; c < stressField::count(D); ++c)
        if (!S.hasField(stressField::components[c])) { S.addField(stressField::components[c]); added = true; }
    for (const char* f : {stressField::plasticStrain, stressField::meanStress, stressField::vonMises})
        if (!S.hasField(f)) S.addField(f);
    return added;
}

template <int D>
void gatherStress(ParticleSet<D>& S, std::vector<Tensor>& sigma, std::vector<SoilPointState>& state) {
    const long N = static_cast<long>(S.size());
    sigma.resize(S.size());
    state.resize(S.size());
    const Real* f[6];
    for (int c = 0; c < stressField::count(D); ++c) f[c] = S.field(stressField::components[c]).data();
    const Real* ep = S.field(stressField::plasticStrain).data();
#pragma omp parallel for schedule(static)  // every step of a moving soil
    for (long i = 0; i < N; ++i) {
        sigma[i].setZero();
        for (int c = 0; c < stressField::count(D); ++c) {
            const int r = stressField::row[c], k = stressField::col[c];
            sigma[i](r, k) = sigma[i](k, r) = f[c][i];
        }
        state[i].plasticStrain = ep[i];
    }
}

inline Real vonMisesOf(const Tensor& s) {
    const Tensor dev = s - (s.trace() / 3) * Tensor::Identity();
    return std::sqrt(Real(1.5) * (dev.array() * dev.array()).sum());
}

template <int D>
void scatterStress(ParticleSet<D>& S, const std::vector<Tensor>& sigma, const std::vector<SoilPointState>& state) {
    const long N = static_cast<long>(S.size());
    Real* f[6];
    for (int c = 0; c < stressField::count(D); ++c) f[c] = S.field(stressField::components[c]).data();
    Real* ep = S.field(stressField::plasticStrain).data();
    Real* pm = S.field(stressField::meanStress).data();
    Real* vm = S.field(stressField::vonMises).data();
#pragma omp parallel for schedule(static)  // every step of a moving soil
    for (long i = 0; i < N; ++i) {
        for (int c = 0; c < stressField::count(D); ++c) f[c][i] = sigma[i](stressField::row[c], stressField::col[c]);
        ep[i] = state[i].plasticStrain;
        pm[i] = sigma[i].trace() / 3;
        vm[i] = vonMisesOf(sigma[i]);
    }
}

// Gray, Monaghan & Swift (2001): R = -epsilon sigma_a / rho^2 along each
// principal direction a where the principal stress sigma_a is tensile, zero
// where it is compressive; in the plane of motion (D x D).
template <int D>
Mat<D> artificialStress(const Tensor& sigma, Real rho, Real epsilon) {
    const Mat<D> s = sigma.template topLeftCorner<D, D>();
    // Most of a soil is in compression. Where every row's diagonal plus its
    // off-diagonal magnitudes lies clearly below zero (Gershgorin), so does
    // every principal stress, by far more than the solver's round-off: no
    // eigen-solve (it was 1.6 % of a coupled step).
    const Real big = s.cwiseAbs().maxCoeff();
    bool compressive = big > 0;
    for (int a = 0; a < D && compressive; ++a)
        compressive = s(a, a) + (s.row(a).cwiseAbs().sum() - std::abs(s(a, a))) < -Real(1e-10) * big;
    if (compressive) return Mat<D>::Zero();
    Eigen::SelfAdjointEigenSolver<Mat<D>> es;
    es.computeDirect(s);
    const auto& ev = es.eigenvalues();
    if (ev.maxCoeff() <= 0) return Mat<D>::Zero();
    Eigen::Matrix<Real, D, 1> r;
    for (int a = 0; a < D; ++a) r[a] = ev[a] > 0 ? -epsilon * ev[a] / (rho * rho) : 0;
    return es.eigenvectors() * r.asDiagonal() * es.eigenvectors().transpose();
}

// Columns of width dp along gravity (g != 0): a point's column, and up = -g/|g|.
template <int D>
struct SoilColumns {
    Vec<D> up, e1, e2;
    Real dp;
    SoilColumns(const Vec<D>& g, Real width) : dp(width) {
        up = -g / g.norm();
        // Two horizontal axes (one in 2D) perpendicular to up.
        e1.setZero();
        e1[0] = 1;
        if (std::abs(up.dot(e1)) > 0.9) { e1.setZero(); e1[1] = 1; }
        e1 = (e1 - e1.dot(up) * up).normalized();
        e2.setZero();
        if constexpr (D == 3) e2 = up.cross(e1);
    }
    std::pair<long, long> operator()(const Vec<D>& x) const {
        const long a = std::lround(x.dot(e1) / dp - o1), b = D == 3 ? std::lround(x.dot(e2) / dp - o2) : 0;
        return std::pair<long, long>(a, b);
    }
    // Columns centred on x0's, so that a lattice through x0 is never on a
    // rounding tie: a lattice at (k + 1/2) dp, as the fill's, read x/dp at
    // 0.49999... or 0.5 and put two lattice columns into one (the surcharge
    // then lost one column's load in twenty).
    SoilColumns& centredOn(const Vec<D>& x0) {
        o1 = x0.dot(e1) / dp - std::round(x0.dot(e1) / dp);
        o2 = D == 3 ? x0.dot(e2) / dp - std::round(x0.dot(e2) / dp) : 0;
        return *this;
    }

private:
    Real o1 = 0, o2 = 0;
};

// The geostatic state of a soil at rest: sigma_v = -rho |g| depth along g and
// K0 sigma_v across it (the out-of-plane stress too), depth measured from the
// top of the soil above each particle (the highest particle of its column of
// width dp, plus dp/2: where the particle volumes end).
// With pore water (waterX, the liquid's positions, and rhoW): the effective
// stress, each layer below the water table weighing (rho - (1 - n) rho_w) g
// (buoyancy). The water table is the top of the liquid in the particle's
// column (its highest particle plus dp/2), or the highest liquid overall
// where a column holds none. A surcharge q on the surface (Surcharge.hpp)
// adds q to every particle's sigma_v.
// A value per column (SoilColumns' key): its top, or a sum over it.
using ColumnValues = std::map<std::pair<long, long>, Real>;

// mergeTops: a parallel run's (each process holds a part of the columns): the
// tops over every process, in place (GranularModel's).
template <int D>
void geostaticStress(const ParticleSet<D>& S, const Vec<D>& g, Real K0, Real dp, std::vector<Tensor>& sigma,
                     const std::vector<Vec<D>>& waterX = {}, Real rhoW = 0, Real surcharge = 0,
                     const std::function<void(ColumnValues&)>& mergeTops = {}) {
    const Real gm = g.norm();
    if (gm == 0) return;
    const SoilColumns<D> column(g, dp);
    const Vec<D>& up = column.up;
    using Tops = ColumnValues;
    auto highest = [&](const std::vector<Vec<D>>& x) {
        Tops top;
        for (const auto& xi : x) {
            const Real z = up.dot(xi);
            auto [it, fresh] = top.emplace(column(xi), z);
            if (!fresh) it->second = std::max(it->second, z);
        }
        if (mergeTops) mergeTops(top);
        return top;
    };
    const Tops top = highest(S.x), water = highest(waterX);
    Real waterMax = -std::numeric_limits<Real>::infinity();
    for (const auto& [k, z] : water) waterMax = std::max(waterMax, z);
    const bool wet = !water.empty() && rhoW > 0;
    const auto* n = S.hasField("porosity") ? &S.extra.at("porosity") : nullptr;
    Tensor U = Tensor::Zero();  // up (x) up, embedded in 3D
    for (int a = 0; a < D; ++a)
        for (int b = 0; b < D; ++b) U(a, b) = up[a] * up[b];
    sigma.resize(S.size());
    for (std::size_t i = 0; i < S.size(); ++i) {
        const Real z = up.dot(S.x[i]);
        const Real depth = top.at(column(S.x[i])) + dp / 2 - z;
        Real sv = -S.rho[i] * gm * depth - surcharge;
        if (wet && n) {
            const auto it = water.find(column(S.x[i]));
            const Real table = (it != water.end() ? it->second : waterMax) + dp / 2;
            sv += (1 - (*n)[i]) * rhoW * gm * std::clamp(table - z, Real(0), depth);
        }
        sigma[i] = K0 * sv * (Tensor::Identity() - U) + sv * U;
    }
}

}  // namespace sph::soil
