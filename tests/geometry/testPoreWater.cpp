// Pore water spread by sphFill (`poreWater spread`): the water in a soil region
// is n rho V of that region for every porosity and region size, in 2D and 3D,
// and the free water above it is the plain fill's (issue 12).
#include "../support/FillEnvironment.hpp"
#include "sph/dictionary/Dictionary.hpp"
#include "sph/geometry/RegionFiller.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>

using sph::Real;

namespace {

constexpr Real rho0 = 1000, dp = 0.005;  // rho0 as fillWater()'s

std::shared_ptr<const sph::EquationOfState> eos() { return sph::testsupport::fillWater(); }

template <int D>
sph::FillResult<D> fill(const std::string& body) {
    const std::string header = "FoamFile { version 2.0; format ascii; class dictionary; object fillDict; }\n";
    return sph::fillRegions<D>(sph::readFillSpec(sph::Dictionary::fromString(header + body, "fillDict")),
                               sph::testsupport::fillEnvironment<D>());
}

std::string vec(int D, Real x, Real y, Real z) {
    std::ostringstream s;
    s.precision(17);
    s << '(' << x << ' ' << y;
    if (D == 3) s << ' ' << z;
    s << ')';
    return s.str();
}

// A soil box (width w, height h, depth w in 3D) on a floor, under a liquid
// region twice as high; pore water on the lattice or spread.
template <int D>
sph::FillResult<D> soilUnderWater(Real n, Real w, Real h, bool hydrostatic, bool spread, const std::string& extra = "") {
    char por[32];
    std::snprintf(por, sizeof por, "%.2f", n);
    std::ostringstream b;
    b << "dimension " << D << "; dp " << dp << "; regions { "
      << "floor { shape box; min " << vec(D, 0, -3 * dp, 0) << "; max " << vec(D, w, 0, w) << "; phase wall; mode fill; } "
      << "soil { shape box; min " << vec(D, 0, 0, 0) << "; max " << vec(D, w, h, w)
      << "; phase solid; mode fill; porosity " << por << "; soilDensity 2560; hydraulicConductivity 1e-2; } "
      << "water { shape box; min " << vec(D, 0, 0, 0) << "; max " << vec(D, w, 2 * h, w)
      << "; phase liquid; mode fill; hydrostatic " << (hydrostatic ? "yes" : "no") << ';'
      << (spread ? " poreWater spread;" : "") << extra << " } }";
    return fill<D>(b.str());
}

template <int D>
bool inBox(const sph::Vec<D>& x, Real w, Real h) {
    for (int d = 0; d < D; ++d)
        if (x[d] < 0 || x[d] >= (d == 1 ? h : w)) return false;
    return true;
}

// Over n = 0.05 ... 0.95 in steps of 0.01 and three heights (on the lattice, and
// faces 0.3 dp past and 0.42 dp short of it): the spread water in the soil box
// is n V at its own density (rho0 without hydrostatics: theta = n to round-off),
// each particle at bulk density n rho(p), and the free water is the lattice fill's.
template <int D>
void sweep(Real w) {
    const auto e = eos();
    for (Real h : {16 * dp, 16.3 * dp, 15.58 * dp}) {
        Real worstTheta = 0, worstVolume = 0, worstDensity = 0;
        std::size_t freeMismatch = 0;
        for (int percent = 5; percent <= 95; ++percent) {
            const Real n = percent / Real(100);
            const Real V = (D == 3 ? w * w : w) * h;
            const auto still = soilUnderWater<D>(n, w, h, false, true);
            Real theta = 0;
            for (std::size_t k = 0; k < still.particles.liquid.size(); ++k)
                if (inBox<D>(still.particles.liquid.x[k], w, h)) theta += still.particles.liquid.m[k] / rho0 / V;
            worstTheta = std::max(worstTheta, std::abs(theta - n));

            const auto spread = soilUnderWater<D>(n, w, h, true, true);
            const auto lattice = soilUnderWater<D>(n, w, h, true, false);
            const auto& L = spread.particles.liquid;
            Real volume = 0;  // water volume at its own pressure: sum m / rho(p)
            std::size_t freeCount = 0;
            for (std::size_t k = 0; k < L.size(); ++k) {
                if (inBox<D>(L.x[k], w, h)) {
                    volume += L.m[k] / e->density(L.p[k]);
                    worstDensity = std::max(worstDensity, std::abs(L.rho[k] / (n * e->density(L.p[k])) - 1));
                } else {
                    ++freeCount;
                }
            }
            worstVolume = std::max(worstVolume, std::abs(volume / (n * V) - 1));
            // The free water: the plain fill's particles above the soil, in the same order.
            const auto& F = lattice.particles.liquid;
            std::size_t f = 0, matched = 0;
            for (std::size_t k = 0; k < F.size(); ++k) {
                if (inBox<D>(F.x[k], w, h)) continue;
                while (f < L.size() && inBox<D>(L.x[f], w, h)) ++f;
                if (f < L.size() && (L.x[f] - F.x[k]).norm() < 1e-12 && L.m[f] == F.m[k] && L.p[f] == F.p[k]) ++matched;
                ++f;
            }
            if (matched != freeCount) ++freeMismatch;
        }
        INFO("D = " << D << ", soil height " << h / dp << " dp");
        CHECK(worstTheta < 1e-12);
        CHECK(worstVolume < 1e-9);
        CHECK(worstDensity < 1e-12);
        CHECK(freeMismatch == 0);
    }
}

}  // namespace

TEST_CASE("pore water spread: theta = n for every porosity and region size, free water unchanged",
          "[geometry][soil]") {
    sweep<2>(8 * dp);
    sweep<2>(8.6 * dp);  // a width off the lattice too
    sweep<3>(6 * dp);
}

TEST_CASE("pore water spread: a soil face off the lattice gets no extra or missing row", "[geometry][soil]") {
    // A soil box 15.58 dp high holds 16 rows of dp-cells, 0.42 dp past its top
    // face: the old fill spread those cells' mass, 2.7 % more than n rho V.
    const Real n = 0.12, w = 8 * dp, h = 15.58 * dp;
    const auto r = soilUnderWater<2>(n, w, h, false, true);
    Real inSoil = 0, above = 0;
    for (std::size_t k = 0; k < r.particles.liquid.size(); ++k) {
        const auto& x = r.particles.liquid.x[k];
        if (x[1] < h) {
            inSoil += r.particles.liquid.m[k];
            CHECK(x[1] > 0);
        } else {
            above += r.particles.liquid.m[k];
        }
    }
    CHECK(inSoil == Approx(n * rho0 * w * h).epsilon(1e-12));
    // The free water keeps the dp-cells above the soil's: rows 16.5 ... 30.5 dp.
    CHECK(above == Approx(rho0 * dp * dp * 8 * 15).epsilon(1e-12));
}

TEST_CASE("pore water spread: the pore lattice is at most maxPoreSpacing dp apart, lighter below n = maxPoreSpacing^-D",
          "[geometry][soil]") {
    // Spread over n^(-1/D) alone, the pore water at n = 0.05 would be 4.5 dp
    // apart in 2D: the free water sank into its gaps and the soil box gained
    // whole particles (theta - n up to +0.03 after 0.3 s, issue 12).
    const Real w = 16 * dp, h = 16 * dp;
    auto poreLattice = [&](Real n, const std::string& extra) {
        const auto r = soilUnderWater<2>(n, w, h, false, true, extra);
        std::vector<Real> xs;
        Real mass = -1;
        for (std::size_t k = 0; k < r.particles.liquid.size(); ++k) {
            const auto& x = r.particles.liquid.x[k];
            if (!inBox<2>(x, w, h)) continue;
            if (mass < 0) mass = r.particles.liquid.m[k];
            CHECK(r.particles.liquid.m[k] == Approx(mass).epsilon(1e-12));
            if (std::find_if(xs.begin(), xs.end(), [&](Real v) { return std::abs(v - x[0]) < 1e-9; }) == xs.end()) xs.push_back(x[0]);
        }
        return std::make_pair(w / Real(xs.size()), mass);  // spacing across the box, particle mass
    };
    for (Real n : {0.05, 0.1, 0.2, 0.25, 0.3, 0.5}) {
        INFO("n = " << n);
        const auto [spacing, mass] = poreLattice(n, "");
        // n^(-1/2) dp rounded to whole counts across the box, never coarser than 2 dp
        CHECK(spacing == Approx(w / std::round(16 * std::max(std::sqrt(n), Real(0.5)))).epsilon(1e-9));
        CHECK(spacing <= 2 * dp * (1 + 1e-12));
        CHECK(mass == Approx(n * rho0 * spacing * spacing).epsilon(1e-12));  // n rho V of its cell
    }
    // 2 dp is the default; 1 puts the pore water on the soil's own lattice.
    const auto [s1, m1] = poreLattice(0.1, " maxPoreSpacing 1;");
    CHECK(s1 == Approx(dp).epsilon(1e-9));
    CHECK(m1 == Approx(0.1 * rho0 * dp * dp).epsilon(1e-12));
    const auto [s4, m4] = poreLattice(0.05, " maxPoreSpacing 4;");
    CHECK(s4 == Approx(4 * dp).epsilon(1e-9));
    CHECK(m4 == Approx(0.05 * rho0 * 16 * dp * dp).epsilon(1e-12));
    // In 3D the default is 1.5 dp: the gaps of a square lattice of pores are
    // deeper than a row's, and at 2 dp the free water sank into them (issue 12).
    for (Real n : {0.05, 0.12, 0.2}) {
        INFO("3D, n = " << n);
        const Real w3 = 12 * dp;
        const auto r = soilUnderWater<3>(n, w3, w3, false, true);
        std::vector<Real> xs;
        for (std::size_t k = 0; k < r.particles.liquid.size(); ++k) {
            const auto& x = r.particles.liquid.x[k];
            if (inBox<3>(x, w3, w3) && std::find_if(xs.begin(), xs.end(), [&](Real v) { return std::abs(v - x[0]) < 1e-9; }) == xs.end())
                xs.push_back(x[0]);
        }
        CHECK(w3 / Real(xs.size()) == Approx(w3 / std::round(12 * std::max(std::cbrt(n), Real(1) / Real(1.5)))).epsilon(1e-9));
        CHECK(w3 / Real(xs.size()) <= 1.5 * dp * (1 + 1e-12));
    }
}

TEST_CASE("pore water spread: a wrong maxPoreSpacing names the entry", "[geometry][soil][input]") {
    CHECK_THROWS_WITH(soilUnderWater<2>(0.3, 8 * dp, 8 * dp, false, true, " maxPoreSpacing 0.5;"),
                      Catch::Matchers::Contains("maxPoreSpacing") && Catch::Matchers::Contains("[1, 10]"));
    CHECK_THROWS_WITH(soilUnderWater<2>(0.3, 8 * dp, 8 * dp, false, false, " maxPoreSpacing 2;"),
                      Catch::Matchers::Contains("maxPoreSpacing") && Catch::Matchers::Contains("needs poreWater spread"));
}

TEST_CASE("moist soil (saturation < 1): the pore water is S n rho V at p = 0, the free water unchanged",
          "[geometry][soil]") {
    const Real w = 8 * dp, h = 16 * dp;
    const auto full = soilUnderWater<2>(0.4, w, h, false, false);
    for (bool spread : {false, true})
        for (Real n : {0.3, 0.4})
            for (Real S : {0.2, 0.5, 0.8}) {
                INFO((spread ? "spread" : "lattice") << ", n = " << n << ", saturation " << S);
                std::ostringstream extra;
                extra << " saturation " << S << ';';
                const auto r = soilUnderWater<2>(n, w, h, false, spread, extra.str());
                const auto& L = r.particles.liquid;
                Real inSoil = 0, above = 0;
                std::size_t freeCount = 0;
                for (std::size_t k = 0; k < L.size(); ++k) {
                    if (inBox<2>(L.x[k], w, h)) {
                        inSoil += L.m[k];
                        CHECK(L.rho[k] == Approx(S * n * rho0).epsilon(1e-12));  // its bulk density: m/rho is its cell
                        CHECK(L.p[k] == 0);
                    } else {
                        above += L.m[k];
                        ++freeCount;
                        CHECK(L.rho[k] == rho0);
                    }
                }
                CHECK(inSoil == Approx(S * n * rho0 * w * h).epsilon(1e-12));
                CHECK(above == Approx(rho0 * w * h).epsilon(1e-12));
                std::size_t fullFree = 0;
                for (std::size_t k = 0; k < full.particles.liquid.size(); ++k) fullFree += !inBox<2>(full.particles.liquid.x[k], w, h);
                CHECK(freeCount == fullFree);
            }
}

TEST_CASE("moist soil: a wrong saturation names the entry and the valid range", "[geometry][soil][input]") {
    for (const char* bad : {" saturation 0;", " saturation 1.2;", " saturation -0.5;"})
        CHECK_THROWS_WITH(soilUnderWater<2>(0.3, 8 * dp, 8 * dp, false, false, bad),
                          Catch::Matchers::Contains("saturation") && Catch::Matchers::Contains("(0, 1]"));
    CHECK_THROWS_WITH(soilUnderWater<2>(0.3, 8 * dp, 8 * dp, true, false, " saturation 0.5;"),
                      Catch::Matchers::Contains("saturation") && Catch::Matchers::Contains("hydrostatic no"));
    CHECK_NOTHROW(soilUnderWater<2>(0.3, 8 * dp, 8 * dp, true, false, " saturation 1;"));
}
