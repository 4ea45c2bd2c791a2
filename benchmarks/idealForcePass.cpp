// sphIdealPass: an idealised WCSPH force pass, the ceiling the solver's pair
// loops are measured against. Cell-sorted arrays of a 2D lattice, Wendland C2,
// pressure + Morris viscosity + continuity in one gather loop; no neighbour
// search, integration or output is timed. Prints particle-steps/s and
// nanoseconds per particle-neighbour interaction.
#include "sph/app/Arguments.hpp"
#include "sph/kernels/WendlandC2.hpp"
#include "sph/neighbours/CellList.hpp"

#include <omp.h>

#include <chrono>
#include <cstdio>
#include <iostream>

namespace po = boost::program_options;
using namespace sph;

int main(int argc, char** argv) {
    return guardedMain([&] {
        po::options_description opts("sphIdealPass");
        int nx = 200, ny = 100, passes = 50;
        double hCoeff = 1.5;
        opts.add_options()("nx", po::value<int>(&nx)->default_value(200), "lattice columns")
                          ("ny", po::value<int>(&ny)->default_value(100), "lattice rows")
                          ("passes", po::value<int>(&passes)->default_value(50), "force passes timed")
                          ("h", po::value<double>(&hCoeff)->default_value(1.5), "h / dp");
        const auto args = parseArguments(argc, argv, "Idealised 2D force pass (Wendland C2): pressure, viscosity, continuity.", opts);
        if (!args) return 0;
        const Real dp = 0.01, h = hCoeff * dp;
        const WendlandC2<2> k(h);
        const std::size_t N = std::size_t(nx) * ny;
        std::vector<Vec<2>> x(N), v(N, Vec<2>::Zero()), a(N);
        std::vector<Real> rho(N, 1000), p(N), m(N, 1000 * dp * dp), drho(N);
        for (int i = 0; i < nx; ++i)
            for (int j = 0; j < ny; ++j) {
                const std::size_t q = std::size_t(i) * ny + j;
                x[q] = Vec<2>((i + 0.5) * dp, (j + 0.5) * dp);
                v[q] = Vec<2>(1e-3 * std::sin(0.1 * j), 0);
                p[q] = 1000 * 9.81 * (ny - j) * dp;
            }
        Box<2> box;
        box.lo = Vec<2>(0, 0);
        box.hi = Vec<2>(nx * dp, ny * dp);
        CellList<2> cells;
        cells.setGrid(box, k.radius());
        cells.build(x);
        // Cell order in memory, as the solver keeps it after a reorder.
        {
            const auto order = cells.order();
            auto px = x; auto pv = v; auto pp = p;
            for (std::size_t q = 0; q < N; ++q) { x[q] = px[order[q]]; v[q] = pv[order[q]]; p[q] = pp[order[q]]; }
            cells.build(x);
        }
        const Real R = k.radius(), eta2 = 0.01 * h * h, mu2 = 2e-3;
        long long pairs = 0;
        auto pass = [&](long long& count) {
            long long c = 0;
#pragma omp parallel for schedule(static) reduction(+ : c)
            for (long i = 0; i < long(N); ++i) {
                const Vec<2> xi = x[i], vi = v[i];
                const Real pi = p[i] / (rho[i] * rho[i]);
                Vec<2> acc = Vec<2>::Zero();
                Real dr = 0;
                cells.forNeighbours(xi, x, R, [&](std::uint32_t j, const Vec<2>& xij, Real r2) {
                    if (j == std::uint32_t(i)) return;
                    const Real F = k.F(std::sqrt(r2));
                    const Vec<2> vij = vi - v[j];
                    const Real s = -m[j] * (pi + p[j] / (rho[j] * rho[j]));
                    acc += (s * F) * xij + (m[j] * mu2 / (rho[i] * rho[j]) * r2 * F / (r2 + eta2)) * vij;
                    dr += m[j] / rho[j] * vij.dot(xij) * F;
                    ++c;
                });
                a[i] = acc;
                drho[i] = rho[i] * dr;
            }
            count = c;
        };
        pass(pairs);  // warm-up
        const auto t0 = std::chrono::steady_clock::now();
        for (int k2 = 0; k2 < passes; ++k2) pass(pairs);
        const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        const double pps = double(N) * passes / s;
        std::printf("threads %d particles %zu neighbours/particle %.1f particle-steps/s %.4g ns/interaction %.3f\n",
                    omp_get_max_threads(), N, double(pairs) / double(N), pps, 1e9 * s / (double(pairs) * passes));
        return 0;
    });
}
