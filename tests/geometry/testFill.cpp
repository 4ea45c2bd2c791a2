// Tests for the sphFill geometry (lattice, shapes, region filler) and, through
// their binaries, the case utilities sphFill, sphDictionary and sphListTimes.
#include "../support/FillEnvironment.hpp"
#include "../support/ScratchDir.hpp"
#include "sph/dictionary/Dictionary.hpp"
#include "sph/geometry/RegionFiller.hpp"
#include "sph/io/ParticleFile.hpp"

#include <Eigen/Geometry>
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <regex>
#include <set>
#include <sstream>
#include <string>

namespace fs = std::filesystem;
using Catch::Matchers::Contains;
using sph::InputError;
using sph::Real;

namespace {

const std::string header = "FoamFile { version 2.0; format ascii; class dictionary; object fillDict; }\n";

sph::FillSpec specOf(const std::string& body, Real smoothingLength = 1.3) {
    return sph::readFillSpec(sph::Dictionary::fromString(header + body, "fillDict"), smoothingLength);
}

std::shared_ptr<const sph::EquationOfState> water() { return sph::testsupport::fillWater(); }

template <int D>
sph::FillEnvironment<D> envOf(const std::string& caseDir = ".") {
    sph::FillEnvironment<D> env;
    env.caseDir = caseDir;
    env.eos = water();
    sph::Vec<D> g = sph::Vec<D>::Zero();
    g[1] = -9.81;
    env.g = g;
    return env;
}

template <int D>
sph::FillResult<D> fill(const std::string& body, const std::string& caseDir = ".") {
    return sph::fillRegions<D>(specOf(body), envOf<D>(caseDir));
}

// Distance from x to the box [lo, hi] (0 inside).
template <int D>
Real distanceToBox(const sph::Vec<D>& x, const sph::Vec<D>& lo, const sph::Vec<D>& hi) {
    return (lo - x).cwiseMax(x - hi).cwiseMax(sph::Vec<D>::Zero()).norm();
}

using sph::testsupport::TempDir;

// An ASCII STL of the box [lo, hi]^3, triangles facing out (or in, if `flip`).
std::string cubeStl(Real lo, Real hi, bool flip = false) {
    std::ostringstream s;
    s << "solid cube\n";
    using V = Eigen::Vector3d;
    for (int d = 0; d < 3; ++d)
        for (int side = 0; side < 2; ++side) {
            const int u = (d + 1) % 3, w = (d + 2) % 3;
            V c[4];
            for (int k = 0; k < 4; ++k) {
                c[k] = V::Zero();
                c[k][d] = side ? hi : lo;
                c[k][u] = (k == 1 || k == 2) ? hi : lo;
                c[k][w] = (k >= 2) ? hi : lo;
            }
            V n = V::Zero();
            n[d] = side ? 1 : -1;
            const bool outward = (c[1] - c[0]).cross(c[2] - c[0]).dot(n) > 0;
            for (const auto& t : {std::array<int, 3>{0, 1, 2}, std::array<int, 3>{0, 2, 3}}) {
                std::array<int, 3> o = t;
                if (outward == flip) std::swap(o[1], o[2]);
                s << "facet normal 0 0 0\n outer loop\n";
                for (int k : o) s << "  vertex " << c[k].transpose() << "\n";
                s << " endloop\nendfacet\n";
            }
        }
    s << "endsolid cube\n";
    return s.str();
}

int run(const std::string& cmd) {
    const int rc = std::system(cmd.c_str());
    return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

std::string readText(const std::string& path) {
    std::ifstream in(path);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

}  // namespace

TEST_CASE("fill: a 1x2 box at dp 0.1 gives 10x20 particles at the lattice centres", "[geometry]") {
    const auto r = fill<2>("dimension 2; dp 0.1; regions { c { shape box; min (0 0); max (1 2); phase liquid; mode fill; } }");
    const auto& L = r.particles.liquid;
    REQUIRE(L.size() == 200);
    std::set<std::pair<long, long>> cells;
    for (std::size_t k = 0; k < L.size(); ++k) {
        const Real i = L.x[k][0] / 0.1 - 0.5, j = L.x[k][1] / 0.1 - 0.5;
        CHECK(std::abs(i - std::round(i)) < 1e-9);
        CHECK(std::abs(j - std::round(j)) < 1e-9);
        cells.insert({std::lround(i), std::lround(j)});
        CHECK(L.rho[k] == 1000);
        CHECK(L.p[k] == 0);
        CHECK(L.m[k] == Approx(1000 * 0.01).epsilon(1e-12));
        CHECK(L.v[k].norm() == 0);
        CHECK(L.a[k].norm() == 0);
    }
    CHECK(cells.size() == 200);
    CHECK(cells.begin()->first == 0);
    CHECK(cells.rbegin()->first == 9);
    CHECK(cells.rbegin()->second == 19);
}

TEST_CASE("fill: wall layers of a box open at ymax", "[geometry]") {
    const auto r = fill<2>("dimension 2; dp 0.1; wallLayers 3; regions { t { shape box; min (0 0); max (1 2); "
                           "phase wall; mode wallLayers; open (ymax); } }");
    const auto& W = r.particles.wall;
    // (10 + 2*3) columns x (20 + 3) rows, minus the 10 x 20 inside.
    REQUIRE(W.size() == 16 * 23 - 200);
    Real dmin = 1e9, ymax = -1e9;
    for (const auto& x : W.x) {
        dmin = std::min(dmin, distanceToBox<2>(x, {0, 0}, {1, 2}));
        ymax = std::max(ymax, x[1]);
    }
    CHECK(dmin == Approx(0.05).epsilon(1e-9));
    CHECK(ymax < 2);
    CHECK(W.p[0] == 0);
    CHECK(W.rho[0] == 1000);
}

TEST_CASE("fill: the default wallLayers covers the kernel support 2h", "[geometry]") {
    CHECK(specOf("dimension 2; dp 0.1; regions { c { shape box; min (0 0); max (1 1); phase liquid; mode fill; } }").wallLayers == 3);
    CHECK(sph::defaultWallLayers(1.5) == 3);
    CHECK(sph::defaultWallLayers(2.0) == 4);
    CHECK(sph::defaultWallLayers(1.2) == 3);
}

TEST_CASE("fill: hydrostatic pressure and density", "[geometry]") {
    const Real H = 2, dp = 0.1;
    const auto r = fill<2>("dimension 2; dp 0.1; regions { c { shape box; min (0 0); max (1 2); phase liquid; mode fill; "
                           "hydrostatic yes; velocity (0 0); } }");
    const auto& L = r.particles.liquid;
    const auto bottom = std::min_element(L.x.begin(), L.x.end(), [](auto& a, auto& b) { return a[1] < b[1]; }) - L.x.begin();
    const Real expected = 1000 * 9.81 * (H - dp / 2);
    CHECK(std::abs(L.p[bottom] - expected) <= 1e-9 * expected);
    const auto e = water();
    for (std::size_t k = 0; k < L.size(); ++k) {
        CHECK(e->pressure(L.rho[k]) == Approx(L.p[k]).epsilon(1e-9).margin(1e-6));
        CHECK(L.m[k] == Approx(L.rho[k] * dp * dp).epsilon(1e-12));
    }
    // Top particles sit dp/2 below the surface.
    const Real pTop = *std::min_element(L.p.begin(), L.p.end());
    CHECK(pTop == Approx(1000 * 9.81 * dp / 2).epsilon(1e-9));
}

TEST_CASE("fill: ids are unique across phases, and overlaps replace unless keep", "[geometry]") {
    // The soil shares the water's points (mixture); the dye replaces water (same phase).
    const std::string tank = "dimension 2; dp 0.1; regions { tank { shape box; min (0 0); max (2 1); phase wall; mode wallLayers; } "
                             "water { shape box; min (0 0); max (2 0.5); phase liquid; mode fill; } "
                             "soil { shape box; min (0 0); max (1 0.5); phase solid; mode fill; porosity 0.4; soilDensity 2000; "
                             "hydraulicConductivity 1e-3; fields { tag 3; } } "
                             "dye { shape box; min (1.5 0); max (2 0.5); phase liquid; mode fill; velocity (1 0); KEEP } }";
    auto replaced = fill<2>(std::regex_replace(tank, std::regex("KEEP"), ""));
    const auto& P = replaced.particles;
    std::set<sph::Label> ids;
    for (sph::Phase ph : sph::allPhases) ids.insert(P[ph].id.begin(), P[ph].id.end());
    REQUIRE(ids.size() == P.total());
    CHECK(*ids.begin() == 0);
    CHECK(*ids.rbegin() == sph::Label(P.total() - 1));
    CHECK(P.solid.size() == 50);
    CHECK(P.liquid.size() == 100);
    CHECK(replaced.regions[2].replaced == 0);   // soil removes no water ...
    CHECK(replaced.regions[1].inSoil == 50);    // ... it shares 50 points with it
    CHECK(replaced.regions[3].replaced == 25);  // the dye replaces the water under it
    CHECK(replaced.regions[1].final == 75);
    REQUIRE(P.solid.hasField("porosity"));
    CHECK(P.solid.extra.at("porosity")[0] == 0.4);
    CHECK(P.solid.extra.at("soilDensity")[0] == 2000);
    CHECK(P.solid.extra.at("conductivity")[0] == 1e-3);
    CHECK(P.solid.extra.at("tag")[0] == 3);
    CHECK(P.solid.rho[0] == Approx(1200).epsilon(1e-14));  // rho_s (1 - n)
    CHECK(P.solid.m[0] == Approx(12).epsilon(1e-14));
    std::size_t moving = 0;
    for (std::size_t k = 0; k < P.liquid.size(); ++k) {
        moving += P.liquid.v[k][0] == 1;
        CHECK(P.liquid.rho[k] == (P.liquid.x[k][0] < 1 ? Approx(400) : Approx(1000)));  // n rho0 in the soil
    }
    CHECK(moving == 25);

    // keep yes: the dye yields, so it only takes the free points above the water.
    const std::string keepTank = std::regex_replace(tank, std::regex("KEEP"), "keep yes;");
    CHECK_THROWS_WITH(fill<2>(keepTank), Contains("region 'dye'") && Contains("taken by earlier regions"));
    auto kept = fill<2>(std::regex_replace(keepTank, std::regex("max \\(2 0.5\\); phase liquid; mode fill; velocity"),
                                           "max (2 1); phase liquid; mode fill; velocity"));
    CHECK(kept.particles.liquid.size() == 125);
    CHECK(kept.regions[3].final == 25);
    for (std::size_t k = 0; k < kept.particles.liquid.size(); ++k)
        if (kept.particles.liquid.v[k][0] == 1) CHECK(kept.particles.liquid.x[k][1] > 0.5);
}

TEST_CASE("fill: a 3D box fill and its wall layers", "[geometry]") {
    const auto r = fill<3>("dimension 3; dp 0.1; wallLayers 2; regions { "
                           "t { shape box; min (0 0 0); max (1 0.5 0.8); phase wall; mode wallLayers; open (zmax); } "
                           "c { shape box; min (0 0 0); max (1 0.5 0.8); phase liquid; mode fill; } }");
    CHECK(r.particles.liquid.size() == 10 * 5 * 8);
    CHECK(r.particles.wall.size() == 14 * 9 * 10 - 10 * 5 * 8);
}

TEST_CASE("fill: cylinders", "[geometry]") {
    // 2D disk: exactly the lattice points strictly inside the circle.
    const auto d = fill<2>("dimension 2; dp 0.05; regions { d { shape cylinder; centre (0.5 0.5); radius 0.2; phase liquid; mode fill; } }");
    std::size_t expected = 0;
    for (int i = -10; i < 30; ++i)
        for (int j = -10; j < 30; ++j)
            if (std::hypot((i + 0.5) * 0.05 - 0.5, (j + 0.5) * 0.05 - 0.5) < 0.2) ++expected;
    CHECK(d.particles.liquid.size() == expected);
    CHECK(double(expected) == Approx(M_PI * 0.04 / 0.0025).epsilon(0.05));

    // 2D ring of wall layers: between r and r + layers*dp.
    const auto ring = fill<2>("dimension 2; dp 0.05; wallLayers 2; regions { d { shape cylinder; centre (0.5 0.5); radius 0.2; phase wall; mode wallLayers; } }");
    for (const auto& x : ring.particles.wall.x) {
        const Real rr = (x - sph::Vec<2>(0.5, 0.5)).norm();
        CHECK(rr >= 0.2);
        CHECK(rr < 0.3);
    }

    // 3D cylinder along z from its base centre: layers of the 2D disk.
    const auto c = fill<3>("dimension 3; dp 0.05; regions { c { shape cylinder; centre (0.5 0.5 0); axis (0 0 1); length 0.3; "
                           "radius 0.2; phase liquid; mode fill; } }");
    CHECK(c.particles.liquid.size() == 6 * expected);
    // Closed caps get layers, the open top none.
    const auto s = fill<3>("dimension 3; dp 0.05; wallLayers 2; regions { c { shape cylinder; centre (0.5 0.5 0); axis (0 0 1); "
                           "length 0.3; radius 0.2; phase wall; mode wallLayers; open (top); } }");
    Real zmin = 1e9, zmax = -1e9;
    for (const auto& x : s.particles.wall.x) { zmin = std::min(zmin, x[2]); zmax = std::max(zmax, x[2]); }
    CHECK(zmin == Approx(-0.075));
    CHECK(zmax == Approx(0.275));
}

TEST_CASE("fill: rotated boxes (a blade at any angle)", "[geometry]") {
    // At angle 0 it is the axis-aligned box; at 90 degrees the box with its edges swapped.
    const auto plain = fill<2>("dimension 2; dp 0.05; regions { b { shape box; min (0.2 0.4); max (0.8 0.6); phase wall; mode fill; } }");
    const auto r0 = fill<2>("dimension 2; dp 0.05; regions { b { shape rotatedBox; centre (0.5 0.5); size (0.6 0.2); angle 0; phase wall; mode fill; } }");
    const auto r90 = fill<2>("dimension 2; dp 0.05; regions { b { shape rotatedBox; centre (0.5 0.5); size (0.2 0.6); angle 90; phase wall; mode fill; } }");
    REQUIRE(r0.particles.wall.size() == plain.particles.wall.size());
    CHECK(r0.particles.wall.x == plain.particles.wall.x);
    CHECK(r90.particles.wall.size() == plain.particles.wall.size());
    // At 30 degrees: exactly the lattice points inside in the box's own frame, about area/dp^2 of them.
    const auto r30 = fill<2>("dimension 2; dp 0.05; regions { b { shape rotatedBox; centre (0.5 0.5); size (0.6 0.2); angle 30; phase wall; mode fill; } }");
    const Real c = std::cos(M_PI / 6), sn = std::sin(M_PI / 6);
    std::size_t expected = 0;
    for (int i = -10; i < 30; ++i)
        for (int j = -10; j < 30; ++j) {
            const Real x = (i + 0.5) * 0.05 - 0.5, y = (j + 0.5) * 0.05 - 0.5;
            const Real u = c * x + sn * y, v = -sn * x + c * y;
            if (u >= -0.3 && u < 0.3 && v >= -0.1 && v < 0.1) ++expected;
        }
    CHECK(r30.particles.wall.size() == expected);
    CHECK(double(expected) == Approx(0.12 / 0.0025).epsilon(0.1));
    // Wall layers: a band outside the turned faces, 2 dp thick.
    const auto band = fill<2>("dimension 2; dp 0.05; wallLayers 2; regions { b { shape rotatedBox; centre (0.5 0.5); size (0.6 0.2); angle 30; phase wall; mode wallLayers; } }");
    for (const auto& x : band.particles.wall.x) {
        const Real u = c * (x[0] - 0.5) + sn * (x[1] - 0.5), v = -sn * (x[0] - 0.5) + c * (x[1] - 0.5);
        CHECK((std::abs(u) >= 0.3 - 1e-9 || std::abs(v) >= 0.1 - 1e-9));
        CHECK(std::abs(u) < 0.4 + 1e-9);
        CHECK(std::abs(v) < 0.2 + 1e-9);
    }
    // 3D: turned about z, its layers are the 2D ones.
    const auto r3 = fill<3>("dimension 3; dp 0.05; regions { b { shape rotatedBox; centre (0.5 0.5 0.15); size (0.6 0.2 0.3); "
                            "axis (0 0 1); angle 30; phase wall; mode fill; } }");
    CHECK(r3.particles.wall.size() == 6 * expected);
    CHECK_THROWS_WITH(fill<2>("dimension 2; dp 0.05; regions { b { shape rotatedBox; centre (0.5 0.5); size (0.6 0); angle 3; phase wall; mode fill; } }"),
                      Contains("every edge length must be positive"));
    CHECK_THROWS_WITH(fill<2>("dimension 2; dp 0.05; regions { b { shape rotatedBox; centre (0.5 0.5); size (0.6 0.2); angle 3; axis (1 0 0); phase wall; mode fill; } }"),
                      Contains("turns about z"));
}

TEST_CASE("fill: polygons (a slope or an embankment in 2D)", "[geometry]") {
    // A rectangle given as a polygon takes exactly the box's points, either way round.
    const auto plain = fill<2>("dimension 2; dp 0.05; regions { b { shape box; min (0.2 0.4); max (0.8 0.6); phase solid; mode fill; porosity 0.4; soilDensity 2650; } }");
    for (const char* v : {"((0.2 0.4) (0.8 0.4) (0.8 0.6) (0.2 0.6))", "((0.2 0.6) (0.8 0.6) (0.8 0.4) (0.2 0.4))"}) {
        const auto p = fill<2>(std::string("dimension 2; dp 0.05; regions { b { shape polygon; vertices ") + v +
                               "; phase solid; mode fill; porosity 0.4; soilDensity 2650; } }");
        CHECK(p.particles.solid.x == plain.particles.solid.x);
    }
    // A bank with a 1:2 slope and one at 45 degrees whose face runs through
    // lattice points: exactly the points below the face. A face whose outward
    // normal points up or along +x leaves its own points out, as a box's max faces do.
    struct Bank { Real run; } banks[] = {{0.4}, {0.2}};
    for (const auto& b : banks) {
        std::ostringstream v;
        v << "((0 0) (" << 0.3 + b.run << " 0) (0.3 0.2) (0 0.2))";
        const auto p = fill<2>("dimension 2; dp 0.05; regions { b { shape polygon; vertices " + v.str() +
                               "; phase solid; mode fill; porosity 0.4; soilDensity 2650; } }");
        std::size_t expected = 0;
        for (int i = 0; i < 40; ++i)
            for (int j = 0; j < 40; ++j) {
                const Real x = (i + 0.5) * 0.05, y = (j + 0.5) * 0.05;
                const Real face = 0.2 * (0.3 + b.run - x) / b.run;  // the slope's height at x
                if (y < 0.2 - 1e-9 && x < 0.3 + b.run && (x <= 0.3 || y < face - 1e-9)) ++expected;
            }
        INFO("run " << b.run);
        CHECK(p.particles.solid.size() == expected);
        CHECK(double(expected) == Approx((0.3 + b.run / 2) * 0.2 / 0.0025).epsilon(0.1));
    }
    // Wall layers: the band outside the edges, 2 dp thick.
    const auto band = fill<2>("dimension 2; dp 0.05; wallLayers 2; regions { b { shape polygon; vertices ((0 0) (1 0) (0 1)); phase wall; mode wallLayers; } }");
    REQUIRE(band.particles.wall.size() > 0);
    for (const auto& x : band.particles.wall.x) {
        CHECK((x[0] < 0 || x[1] < 0 || x[0] + x[1] > 1 - 1e-9));
        CHECK(x[0] > -0.1);
        CHECK(x[1] > -0.1);
        CHECK((x[0] + x[1] - 1) / std::sqrt(2.0) < 0.1);
    }
    const std::string solid = "; phase solid; mode fill; porosity 0.4; soilDensity 2650; } }";
    CHECK_THROWS_WITH(fill<2>("dimension 2; dp 0.05; regions { b { shape polygon; vertices ((0 0) (1 0))" + solid),
                      Contains("at least 3 vertices"));
    CHECK_THROWS_WITH(fill<2>("dimension 2; dp 0.05; regions { b { shape polygon; vertices ((0 0) (1 1) (1 0) (0 1))" + solid),
                      Contains("edges 1 and 3 cross"));
    CHECK_THROWS_WITH(fill<2>("dimension 2; dp 0.05; regions { b { shape polygon; vertices ((0 0) (1 0) (2 0))" + solid),
                      Contains("encloses no area"));
    CHECK_THROWS_WITH(fill<2>("dimension 2; dp 0.05; regions { b { shape polygon; vertices ((0 0) (1 0 0) (0 1))" + solid),
                      Contains("vertex 2 has 3 components"));
    CHECK_THROWS_WITH(fill<3>("dimension 3; dp 0.05; regions { b { shape polygon; vertices ((0 0) (1 0) (0 1))" + solid),
                      Contains("polygon is a 2D shape"));
}

TEST_CASE("fill: STL bodies (3D) via VTK", "[geometry]") {
    TempDir t;
    t.write("constant/geometry/cube.stl", cubeStl(0, 1));
    t.write("constant/geometry/inward.stl", cubeStl(0, 1, true));
    const std::string caseDir = t.root.string();
    const auto f = fill<3>("dimension 3; dp 0.1; regions { b { shape stl; file \"constant/geometry/cube.stl\"; phase wall; mode fill; } }", caseDir);
    CHECK(f.particles.wall.size() == 1000);
    // Wall layers lie inside the surface: the 4^3 core deeper than 3 dp stays empty.
    const auto w = fill<3>("dimension 3; dp 0.1; wallLayers 3; regions { b { shape stl; file \"constant/geometry/cube.stl\"; phase wall; mode wallLayers; } }", caseDir);
    CHECK(w.particles.wall.size() == 1000 - 64);
    // A body in water: no liquid is left inside it, its core included.
    const auto sub = fill<3>("dimension 3; dp 0.1; wallLayers 3; regions { w { shape box; min (-1 -1 -1); max (2 2 2); phase liquid; mode fill; } "
                             "b { shape stl; file \"constant/geometry/cube.stl\"; phase wall; mode wallLayers; } }", caseDir);
    CHECK(sub.particles.liquid.size() == 27000 - 1000);
    CHECK(sub.regions[1].replaced == 1000);
    CHECK_THROWS_WITH(fill<3>("dimension 3; dp 0.1; regions { b { shape stl; file \"constant/geometry/inward.stl\"; phase wall; mode fill; } }", caseDir),
                      Contains("face inwards"));
    CHECK_THROWS_WITH(fill<3>("dimension 3; dp 0.1; regions { b { shape stl; file \"constant/geometry/none.stl\"; phase wall; mode fill; } }", caseDir),
                      Contains("fillDict:") && Contains("cannot open STL file"));
    CHECK_THROWS_WITH(fill<2>("dimension 2; dp 0.1; regions { b { shape stl; file \"constant/geometry/cube.stl\"; phase wall; mode fill; } }", caseDir),
                      Contains("needs a 3D case"));
}

TEST_CASE("fill: jitter moves each particle inside its lattice cell and is reproducible", "[geometry]") {
    const std::string box = "dimension 2; dp 0.1; regions { w { shape box; min (0 0); max (1 2); phase liquid; mode fill; ";
    const auto lattice = fill<2>(box + "} }").particles.liquid;
    const auto a = fill<2>(box + "jitter 0.2; } }").particles.liquid;
    const auto b = fill<2>(box + "jitter 0.2; } }").particles.liquid;
    const auto c = fill<2>(box + "jitter 0.2; jitterSeed 5; } }").particles.liquid;
    REQUIRE(a.size() == lattice.size());
    Real maxShift = 0, meanShift = 0, sameAsC = 0;
    sph::Vec<2> meanOffset = sph::Vec<2>::Zero();
    for (std::size_t k = 0; k < a.size(); ++k) {
        const sph::Vec<2> d = a.x[k] - lattice.x[k];
        maxShift = std::max(maxShift, d.cwiseAbs().maxCoeff());
        meanShift += d.cwiseAbs().sum() / (2 * a.size());
        meanOffset += d / a.size();
        CHECK(a.x[k] == b.x[k]);             // the same seed gives the same particles
        if (a.x[k] == c.x[k]) ++sameAsC;
        CHECK(a.m[k] == lattice.m[k]);       // mass and state are the lattice point's
        CHECK(a.p[k] == lattice.p[k]);
    }
    CHECK(maxShift <= 0.2 * 0.1);
    CHECK(maxShift > 0.19 * 0.1);             // uniform in [-0.2 dp, 0.2 dp]: 400 draws reach its end
    CHECK(meanShift == Approx(0.1 * 0.1).epsilon(0.1));  // mean |u| of U(-a, a) is a/2
    CHECK(meanOffset.norm() < 0.2 * 0.1 * 0.1);          // no drift of the region as a whole
    CHECK(sameAsC == 0);                      // another seed gives other positions
}

TEST_CASE("fill: input errors name the line and the choices", "[geometry]") {
    auto err = [](const std::string& body, int dim = 2) -> std::string {
        try {
            if (dim == 2) fill<2>(body); else fill<3>(body);
        } catch (const InputError& e) {
            return e.what();
        }
        return "no error";
    };
    const std::string unknown = err("dimension 2; dp 0.1; regions { a { shape sphere; phase liquid; mode fill; } }");
    CHECK_THAT(unknown, Contains("unknown shape 'sphere'") && Contains("box") && Contains("cylinder") && Contains("stl"));
    CHECK_THROWS_AS(fill<2>("dimension 2; dp 0.1; regions { a { shape sphere; phase liquid; mode fill; } }"), InputError);
    CHECK_THAT(err("dimension 2; dp 0.1; regions { a { shape box; min (0 0); max (1 1); phase gas; mode fill; } }"),
               Contains("valid choices are: liquid, solid, wall"));
    CHECK_THAT(err("dimension 2; dp 0.1; regions { a { shape box; min (0 0); max (1 1); phase liquid; mode pack; } }"),
               Contains("valid choices are: fill, wallLayers"));
    CHECK_THAT(err("dimension 2;\ndp 0.1;\nregions\n{\n a { shape box;\n min (0 0 0);\n max (1 1); phase liquid; mode fill; }\n}"),
               Contains("fillDict:7:") && Contains("expected 2 components"));
    CHECK_THAT(err("dimension 2; dp 0.1; regions { a { shape box; min (0 0); max (1 1); phase liquid; mode fill; velocity (1 0 0); } }"),
               Contains("velocity") && Contains("expected 2 components"));
    CHECK_THAT(err("dimension 2; dp 0.1; regions { tiny { shape box; min (0.01 0.01); max (0.02 0.02); phase liquid; mode fill; } }"),
               Contains("region 'tiny'") && Contains("no lattice point"));
    CHECK_THAT(err("dimension 2; dp 0; regions { a { shape box; min (0 0); max (1 1); phase liquid; mode fill; } }"),
               Contains("dp") && Contains("positive"));
    CHECK_THAT(err("dimension 4; dp 0.1; regions { }"), Contains("must be 2 or 3"));
    CHECK_THAT(err("dimension 2; dp 0.1; regions { }"), Contains("at least one region"));
    CHECK_THAT(err("dimension 2; dp 0.1; regions { a { shape box; min (0 0); max (1 1); phase solid; mode fill; } }"),
               Contains("porosity"));
    CHECK_THAT(err("dimension 2; dp 0.1; regions { a { shape box; min (0 0); max (1 1); phase liquid; mode fill; radius 2; } }"),
               Contains("unknown keyword 'radius'"));
    CHECK_THAT(err("dimension 2; dp 0.1; regions { a { shape box; min (0 0); max (1 1); phase liquid; mode fill; open (ymax); } }"),
               Contains("only used with mode wallLayers"));
    CHECK_THAT(err("dimension 2; dp 0.1; regions { a { shape box; min (0 0); max (1 1); phase wall; mode wallLayers; open (zmax); } }"),
               Contains("unknown face 'zmax'"));
    CHECK_THAT(err("dimension 2; dp 0.1; regions { a { shape box; min (0 0); max (1 1); phase wall; mode fill; hydrostatic yes; } }"),
               Contains("only for liquid"));
    const std::string soil = "porosity 0.4; soilDensity 2560; hydraulicConductivity 1e-4;";
    CHECK_THAT(err("dimension 2; dp 0.1; regions { a { shape box; min (0 0); max (1 1); phase solid; " + soil + " mode fill; fields { tag 1; } } "
                   "b { shape box; min (2 0); max (3 1); phase solid; " + soil + " mode fill; } }"),
               Contains("region 'b'") && Contains("same fields"));
    CHECK_THAT(err("dimension 2; dp 0.1; regions { a { shape box; min (0 0); max (1 1); phase liquid; mode fill; jitter 0.5; } }"),
               Contains("jitter") && Contains("[0, 0.5)"));
    CHECK_THAT(err("dimension 2; dp 0.1; regions { a { shape box; min (0 0); max (1 1); phase wall; mode fill; jitter 0.1; } }"),
               Contains("only for liquid and solid"));
    CHECK_THAT(err("dimension 2; dp 0.1; regions { a { shape box; min (0 0); max (1 1); phase liquid; mode fill; jitterSeed 3; } }"),
               Contains("needs jitter"));
    CHECK_THAT(err("dimension 3; dp 0.1; regions { a { shape cylinder; centre (0 0 0); radius 1; length 1; phase liquid; mode fill; } }", 3),
               Contains("axis"));
}

// ---------------------------------------------------------------- the binaries

TEST_CASE("sphFill writes 0/ and refuses to overwrite results", "[geometry][apps]") {
    const std::string bin = std::string(SPH_BIN_DIR) + "/sphFill";
    REQUIRE(fs::exists(bin));
    TempDir t;
    t.write("system/fillDict", header + "dimension 2; dp 0.1; regions { t { shape box; min (0 0); max (1 1); phase wall; "
                                        "mode wallLayers; open (ymax); } w { shape box; min (0 0); max (1 0.5); phase liquid; "
                                        "mode fill; hydrostatic yes; } }");
    t.write("constant/liquidProperties", "FoamFile { object liquidProperties; }\nrho0 1000; c0 20;\n");
    t.write("constant/g", "FoamFile { object g; }\nvalue (0 -9.81 0);\n");
    t.write("0/solid", "stale");
    const std::string c = t.root.string();
    REQUIRE(run(bin + " -case " + c + " > " + c + "/log 2>&1") == 0);
    CHECK_THAT(readText(c + "/log"), Contains("Total: liquid 50, solid 0, wall 108"));
    CHECK(!fs::exists(t.root / "0/solid"));
    sph::ParticleSet<2> w;
    CHECK(sph::readParticleFile<2>(c + "/0/liquid", w).count == 50);
    CHECK(w.p[0] > 0);

    t.write("0.1/liquid", "results");
    CHECK(run(bin + " -case " + c + " > " + c + "/log 2>&1") == 1);
    CHECK_THAT(readText(c + "/log"), Contains("holds results") && Contains("-overwrite"));
    CHECK(run(bin + " -case " + c + " -overwrite > " + c + "/log 2>&1") == 0);
}

TEST_CASE("sphDictionary prints, queries and edits entries", "[geometry][apps]") {
    const std::string bin = std::string(SPH_BIN_DIR) + "/sphDictionary";
    REQUIRE(fs::exists(bin));
    TempDir t;
    const std::string f = t.write("controlDict", "FoamFile { object controlDict; }\nendTime 1;\nfunctions { probe { type probes; } }\n");
    const std::string out = (t.root / "out").string();
    REQUIRE(run(bin + " " + f + " -entry endTime > " + out) == 0);
    CHECK(readText(out) == "endTime 1;\n");
    REQUIRE(run(bin + " " + f + " -entry functions/probe/type -value > " + out) == 0);
    CHECK(readText(out) == "probes\n");
    REQUIRE(run(bin + " " + f + " -entry functions -keywords > " + out) == 0);
    CHECK(readText(out) == "probe\n");
    REQUIRE(run(bin + " " + f + " -entry endTime -set 2.5") == 0);
    REQUIRE(run(bin + " " + f + " -entry functions/probe -remove") == 0);
    const sph::Dictionary d = sph::Dictionary::fromFile(f);
    CHECK(d.get<double>("endTime") == 2.5);
    CHECK(d.subDict("functions").keys().empty());
    CHECK(run(bin + " " + f + " -entry endTme > " + out + " 2>&1") == 1);
    CHECK_THAT(readText(out), Contains("endTme") && Contains("endTime, functions"));
}

TEST_CASE("sphListTimes lists and removes results", "[geometry][apps]") {
    const std::string bin = std::string(SPH_BIN_DIR) + "/sphListTimes";
    REQUIRE(fs::exists(bin));
    TempDir t;
    t.write("0/liquid", "x");
    for (const char* n : {"0.1", "0.2"}) { t.write(std::string(n) + "/liquid", "x"); t.write(std::string(n) + "/time", "x"); }
    t.write("VTK/a.vtk", "x");
    t.write("postProcessing/p/0/p.dat", "x");
    const std::string c = t.root.string(), out = (t.root / "out.txt").string();
    REQUIRE(run(bin + " -case " + c + " > " + out) == 0);
    CHECK(readText(out) == "0.1\n0.2\n");
    REQUIRE(run(bin + " -case " + c + " -withZero > " + out) == 0);
    CHECK(readText(out) == "0\n0.1\n0.2\n");
    REQUIRE(run(bin + " -case " + c + " -latestTime > " + out) == 0);
    CHECK(readText(out) == "0.2\n");
    REQUIRE(run(bin + " -case " + c + " -withZero -rm > " + out) == 0);
    CHECK(fs::exists(t.root / "0/liquid"));
    CHECK(!fs::exists(t.root / "0.1"));
    CHECK(!fs::exists(t.root / "0.2"));
    CHECK(!fs::exists(t.root / "VTK"));
    CHECK(!fs::exists(t.root / "postProcessing"));
    CHECK_THAT(readText(out), Contains("Kept 0") && Contains("Removed VTK/"));
}
