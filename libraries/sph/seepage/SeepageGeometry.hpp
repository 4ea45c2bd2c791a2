#pragma once
// The per-step particle geometry of the Darcy-limit seepage model
// (DarcySeepageModel.hpp): porosity, resistivity 1/K, bulk volume and
// smoothing length of each liquid particle, its pairs, the free surface as
// ponds, and the mirror planes that hold p = 0 on a pond's level and on the
// outflow buffer's inner plane.
#include "sph/neighbours/CellList.hpp"
#include "sph/neighbours/CrossList.hpp"
#include "sph/seepage/PondLevels.hpp"
#include "sph/seepage/SeepageControls.hpp"
#include "sph/soil/SoilLoops.hpp"
#include "sph/soil/SoilProperties.hpp"
#include "sph/solver/Schemes.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace sph {

template <int D, class K>
class SeepageGeometry {
public:
    using Mat = Eigen::Matrix<Real, D, D>;

    // A plane n.x = offset across which the head is mirrored with p' = -p, so p = 0 on it:
    // H' = z + z' - H. pond >= 0: only that pond's particles are mirrored (a pond's level).
    struct MirrorPlane {
        Vec<D> normal;
        Real offset;
        int pond;
        Real headShift = 0;  // added to H': an outflow plane's pressure where its images are taken (below)
    };

    SeepageGeometry(const Schemes& s, const SeepageControls& c, const SoilProperties& sp, Real rho0, const Vec<D>& g,
                    const Box<D>& box, Real dp)
        : s_(s), c_(c), sp_(sp), rho0_(rho0), g_(g), up_(-g.normalized()), box_(box), h0_(s.hCoeff * dp) {
        const Real cell = Real(1.05) * K::supportFactor * h0_;
        liqCells_.setGrid(box_, cell);
        solidCells_.setGrid(box_, cell);
        wallCells_.setGrid(box_, cell);
        for (int d = 0; d < D; ++d) {
            if (box_.periodic[d] || box_.outflowBuffer <= 0) continue;
            const Vec<D> e = Vec<D>::Unit(d);
            if (box_.outflow[2 * d]) outlets_.push_back({e, box_.lo[d] + box_.outflowBuffer, 1});
            if (box_.outflow[2 * d + 1]) outlets_.push_back({e, box_.hi[d] - box_.outflowBuffer, -1});
        }
    }

    // The fixed soil and walls, once.
    void setupSolid(const Particles<D>& p) {
        solidCells_.build(p.solid.x);
        wallCells_.build(p.wall.x);
        wallVolume_.resize(p.wall.size());
        for (std::size_t k = 0; k < p.wall.size(); ++k) wallVolume_[k] = p.wall.m[k] / rho0_;
        std::vector<Real> conductivity;
        soil::solidConstants(p.solid, sp_.conductivity.get(), g_.norm(), sc_, conductivity);
        kMax_ = conductivity.empty() ? 0 : *std::max_element(conductivity.begin(), conductivity.end());
    }

    Real height(const Vec<D>& x) const { return up_.dot(x); }

    // More than half of i's support is soil: its porosity field is below the
    // mean of 1 and the soil's own porosity there.
    bool inSoil(std::size_t i, const ParticleSet<D>& L) const {
        return w_.soilPorosity[i] < 1 && L.extra.at("porosity")[i] <= Real(0.5) * (1 + w_.soilPorosity[i]);
    }

    // Porosity, resistivity 1/K, bulk volume and smoothing length of every liquid particle.
    void update(Particles<D>& p) {
        auto& L = p.liquid;
        const std::size_t N = L.size();
        liqCells_.build(L.x);
        // The porosity over the soil's own h (its lattice is the dense one).
        w_.h.assign(N, h0_);
        w_.nEff.resize(N);
        w_.porosity.resize(N);
        w_.wallOpen.resize(N);
        w_.gOverK.resize(N);
        w_.soilPorosity.resize(N);
        dragRate_.resize(N);
        liqSolid_.build(L.x, p.solid.x, solidCells_, K::supportFactor * h0_);
        liqWall_.build(L.x, p.wall.x, wallCells_, K::supportFactor * h0_);
        soil::porosityAndDrag<D, K>(L, w_, p.solid, liqSolid_, sc_, p.wall, wallVolume_, liqWall_, h0_, sp_.minPorosity, true,
                                    dragRate_);
        auto& n = L.field("porosity");
        auto& h = L.field("smoothingLength");
        volume_.resize(N);
        resistivity_.resize(N);
        hMax_ = h0_;
        const Real rFree = kMax_ > 0 ? 1 / (c_.conductivityRatio * kMax_) : Real(1);
        for (std::size_t i = 0; i < N; ++i) {
            n[i] = w_.porosity[i];
            volume_[i] = L.m[i] / (rho0_ * n[i]);
            h[i] = std::min(s_.hCoeff * std::pow(volume_[i], Real(1) / D), sp_.maxSmoothingRatio * h0_);
            hMax_ = std::max(hMax_, h[i]);
            resistivity_[i] = w_.gOverK[i] / g_.norm() + rFree;  // series: the soil's 1/K and the free water's
            L.rho[i] = rho0_ * n[i];  // the liquid's bulk density
        }
        inBuffer_.assign(N, 0);
        for (std::size_t i = 0; i < N; ++i) {
            Vec<D> mirror;
            inBuffer_[i] = box_.inOutflowBuffer(L.x[i], mirror);
        }
        liqLiq_.build(L.x, L.x, liqCells_, K::supportFactor * hMax_);
        liqWall_.build(L.x, p.wall.x, wallCells_, K::supportFactor * hMax_);
    }

    // Calls f(j, xij, r2, F, Kij) for i's liquid pairs (j != i) within the pair support.
    template <class Fn>
    void forPairs(const ParticleSet<D>& L, const std::vector<Real>& h, std::size_t i, Fn&& f) const {
        liqLiq_.forEach(i, L.x, L.x, [&](std::uint32_t j, const Vec<D>& xij, Real r2) {
            const Real hij = Real(0.5) * (h[i] + h[j]);
            if (j == i || inBuffer_[j] || r2 >= K::supportFactor * K::supportFactor * hij * hij) return;
            f(j, xij, r2, K::F(std::sqrt(r2), hij), 2 / (resistivity_[i] + resistivity_[j]));
        });
    }

    // Calls f(j, xij, r2, F, Kij, s) for the mirror images j' within the pair
    // support of i, across each plane that i sees (its pond's level, the
    // outflow planes within reach), with H_j' = s - H_j. j = i is included.
    template <class Fn>
    void forGhosts(const ParticleSet<D>& L, const std::vector<Real>& h, std::size_t i, Fn&& f) const {
        for (const MirrorPlane& m : planes_) {
            const Real di = m.normal.dot(L.x[i]) - m.offset;
            if (m.pond >= 0 ? pondOf_[i] != m.pond : std::abs(di) >= K::supportFactor * hMax_) continue;
            const Vec<D> xm = L.x[i] - 2 * di * m.normal;
            liqCells_.forNeighbours(xm, L.x, K::supportFactor * hMax_, [&](std::uint32_t j, const Vec<D>& xmj, Real r2) {
                if (inBuffer_[j] || (m.pond >= 0 && pondOf_[j] != m.pond)) return;
                const Real hij = Real(0.5) * (h[i] + h[j]);
                if (r2 >= K::supportFactor * K::supportFactor * hij * hij) return;
                const Vec<D> xij = xmj - 2 * m.normal.dot(xmj) * m.normal;  // x_i - x_j' is x_i' - x_j reflected
                const Vec<D> xj = L.x[i] - xij;                            // x_j' (periodic image included)
                f(j, xij, r2, K::F(std::sqrt(r2), hij), 2 / (resistivity_[i] + resistivity_[j]),
                  height(xj) + height(xj - 2 * (m.normal.dot(xj) - m.offset) * m.normal) + m.headShift);
            });
        }
    }

    // The buffer's particles leave the solve (the outflow plane's mirror images
    // stand in for them); the free surface is found by the kernel sum, grouped
    // into ponds, and every particle within a support of a pond's surface
    // particles sees that pond's mirror images.
    void boundaries(const Particles<D>& p) {
        const auto& L = p.liquid;
        const auto& h = L.extra.at("smoothingLength");
        const long N = long(L.size());
        std::vector<char> surface(N, 0);
#pragma omp parallel for schedule(static)
        for (long i = 0; i < N; ++i) {
            if (inBuffer_[i]) continue;
            Real lambda = volume_[i] * K::W(0, h[i]);
            bool covered = false;  // water above i, within 45 degrees of the vertical
            forPairs(L, h, std::size_t(i), [&](std::uint32_t j, const Vec<D>& xij, Real r2, Real, Real) {
                lambda += volume_[j] * K::W(std::sqrt(r2), Real(0.5) * (h[i] + h[j]));
                covered |= -up_.dot(xij) > Real(0.7071) * std::sqrt(r2);
            });
            liqWall_.forEach(std::size_t(i), L.x, p.wall.x, [&](std::uint32_t k, const Vec<D>&, Real r2) {
                lambda += wallVolume_[k] * K::W(std::sqrt(r2), Real(0.5) * (h[i] + h0_));
            });
            // A thin kernel sum alone also marks the gaps between the rows of
            // pond water entering the soil (stretched to dp/n): a free surface
            // has no water above it.
            surface[i] = lambda < c_.surfaceThreshold && !covered;
        }
        // Near the outflow plane the buffer is missing from the sum: not a free surface.
        for (long i = 0; i < N; ++i)
            for (const Outlet& o : outlets_)
                if (std::abs(o.normal.dot(L.x[i]) - o.offset) < K::supportFactor * h[i]) surface[i] = 0;
        std::vector<Real> top(N);
        for (long i = 0; i < N; ++i) top[i] = height(L.x[i]) + Real(0.5) * std::pow(volume_[i], Real(1) / D);
        ponds_ = findPonds(surface, top, [&](std::size_t i, auto&& visit) {
            forPairs(L, h, i, [&](std::uint32_t j, const Vec<D>&, Real, Real, Real) { visit(j); });
        });
        surfaceCount_ = std::size_t(std::count(surface.begin(), surface.end(), 1));
        // The others take the pond of their nearest surface neighbour.
        pondOf_ = ponds_.id;
#pragma omp parallel for schedule(static)
        for (long i = 0; i < N; ++i) {
            if (surface[i] || inBuffer_[i]) continue;
            Real best = 1e300;
            forPairs(L, h, std::size_t(i), [&](std::uint32_t j, const Vec<D>&, Real r2, Real, Real) {
                if (surface[j] && r2 < best) { best = r2; pondOf_[i] = ponds_.id[j]; }
            });
        }
        planes_.clear();
        for (std::size_t P = 0; P < ponds_.level.size(); ++P) planes_.push_back({up_, ponds_.level[P], int(P)});
        const auto& head = L.extra.at("head");
        for (Outlet& o : outlets_) {
            // The images are taken across the plane midway between the sample's
            // particles nearest the outlet and the buffer's: across the outlet
            // itself they would leave a hole (up to a particle spacing wide)
            // where the buffer's first row was, a resistance that cost 10 % of K
            // at n 0.15, dp 1 mm, L 0.03 m.
            Real in = 1e300, out = 1e300;
            for (long i = 0; i < N; ++i) {
                const Real d = o.side * (o.normal.dot(L.x[i]) - o.offset);
                if (inBuffer_[i]) out = std::min(out, -d);
                else in = std::min(in, d);
            }
            o.images = in < 1e299 && out < 1e299 ? o.offset + o.side * Real(0.5) * (in - out) : o.offset;
            // p = 0 lies on the outlet, a distance delta from the images' plane:
            // they carry p' = -p + 2 p(images' plane), p(images' plane) = delta dp/dn,
            // dp/dn from a line fitted to the head of the sample's particles
            // within a support of the outlet (the last solve's: it changes slowly).
            Real sd = 0, sh = 0, sdd = 0, sdh = 0, c = 0;
            for (long i = 0; i < N; ++i) {
                const Real d = o.side * (o.normal.dot(L.x[i]) - o.offset);
                if (inBuffer_[i] || d >= K::supportFactor * h[i]) continue;
                sd += d; sh += head[i]; sdd += d * d; sdh += d * head[i]; ++c;
            }
            const Real slope = c > 1 && c * sdd - sd * sd > 0 ? (c * sdh - sd * sh) / (c * sdd - sd * sd) : Real(0);  // dH/dd
            const Real dpdn = o.side * slope - o.normal.dot(up_);                                                   // (dp/dn) / (rho0 g)
            planes_.push_back({o.normal, o.images, -1, 2 * (o.images - o.offset) * dpdn});
        }
    }

    // V_i / (sum_j V_j W_ij, the mirror images and walls included): the volume
    // that the particles' actual spacing gives, where the nominal m/(rho0 n)
    // does not (water from the pond entering the soil keeps the pond's spacing
    // while n falls).
    void normaliseVolumes(const Particles<D>& p) {
        const auto& L = p.liquid;
        const auto& h = L.extra.at("smoothingLength");
        const long N = long(L.size());
        std::vector<Real> V(volume_);
#pragma omp parallel for schedule(static)
        for (long i = 0; i < N; ++i) {
            if (inBuffer_[i]) continue;
            Real lambda = volume_[i] * K::W(0, h[i]);
            auto add = [&](std::uint32_t j, Real r2) { lambda += volume_[j] * K::W(std::sqrt(r2), Real(0.5) * (h[i] + h[j])); };
            forPairs(L, h, std::size_t(i), [&](std::uint32_t j, const Vec<D>&, Real r2, Real, Real) { add(j, r2); });
            forGhosts(L, h, std::size_t(i), [&](std::uint32_t j, const Vec<D>&, Real r2, Real, Real, Real) { add(j, r2); });
            liqWall_.forEach(std::size_t(i), L.x, p.wall.x, [&](std::uint32_t k, const Vec<D>&, Real r2) {
                lambda += wallVolume_[k] * K::W(std::sqrt(r2), Real(0.5) * (h[i] + h0_));
            });
            V[i] = volume_[i] / lambda;
        }
        volume_.swap(V);
    }

    // M_i^-1, M_i = -sum_j V_j F_ij x_ij x_ij^T over the pairs and mirror images:
    // the gradient correction of the velocity (M = I on a full isotropic support).
    void corrections(const Particles<D>& p) {
        const auto& L = p.liquid;
        const auto& h = L.extra.at("smoothingLength");
        const long N = long(L.size());
        Minv_.assign(N, Mat::Identity());
#pragma omp parallel for schedule(static)
        for (long i = 0; i < N; ++i) {
            if (inBuffer_[i]) continue;
            Mat M = Mat::Zero();
            int count = 0;
            auto add = [&](std::uint32_t j, const Vec<D>& xij, Real F) { M -= volume_[j] * F * xij * xij.transpose(); ++count; };
            forPairs(L, h, std::size_t(i), [&](std::uint32_t j, const Vec<D>& xij, Real, Real F, Real) { add(j, xij, F); });
            forGhosts(L, h, std::size_t(i), [&](std::uint32_t j, const Vec<D>& xij, Real, Real F, Real, Real) { add(j, xij, F); });
            const Real tr = M.trace() / D;
            // A particle with too few neighbours keeps the plain kernel gradient.
            if (count >= D + 1 && tr > 0 && M.determinant() > Real(1e-3) * std::pow(tr, Real(D))) Minv_[i] = M.inverse();
        }
    }

    // Each outlet's flux: the volume mean of q = n v out through it over the
    // sample's particles within a support of it (the constant-head test's q).
    void measureOutlets(const ParticleSet<D>& L) {
        const auto& h = L.extra.at("smoothingLength");
        const auto& n = L.extra.at("porosity");
        outletFlux_.clear();
        for (const Outlet& o : outlets_) {
            Real sum = 0, vol = 0;
            for (std::size_t i = 0; i < L.size(); ++i) {
                const Real d = o.side * (o.normal.dot(L.x[i]) - o.offset);
                if (inBuffer_[i] || d >= K::supportFactor * h[i]) continue;
                sum -= volume_[i] * n[i] * o.side * o.normal.dot(L.v[i]);
                vol += volume_[i];
            }
            outletFlux_.push_back(vol > 0 ? sum / vol : Real(0));
        }
    }
    const std::vector<Real>& outletFluxes() const { return outletFlux_; }

    const std::vector<Real>& volume() const { return volume_; }
    const std::vector<char>& inBuffer() const { return inBuffer_; }
    const Mat& correction(std::size_t i) const { return Minv_[i]; }
    const Ponds& ponds() const { return ponds_; }
    std::size_t surfaceCount() const { return surfaceCount_; }
    bool hasBoundary() const { return !planes_.empty(); }

private:
    Schemes s_;
    SeepageControls c_;
    SoilProperties sp_;
    Real rho0_;
    Vec<D> g_, up_;
    Box<D> box_;
    Real h0_;
    Real kMax_ = 0, hMax_ = 0;
    CellList<D> liqCells_, solidCells_, wallCells_;
    CrossList<D> liqSolid_, liqWall_, liqLiq_;
    soil::SolidConstants sc_;
    soil::LiquidWork<D> w_;
    std::vector<Real> wallVolume_, dragRate_, volume_, resistivity_;
    std::vector<char> inBuffer_;
    std::vector<Mat> Minv_;
    // An outflow face's inner plane n.x = offset (the sample on side * n) and
    // the plane its images are taken across.
    struct Outlet {
        Vec<D> normal;
        Real offset;
        int side;
        Real images = 0;
    };
    std::vector<MirrorPlane> planes_;
    std::vector<Outlet> outlets_;
    std::vector<Real> outletFlux_;
    std::size_t surfaceCount_ = 0;
    Ponds ponds_;
    std::vector<int> pondOf_;
};

}  // namespace sph
