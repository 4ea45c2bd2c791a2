// Water in a moving soil (issue 13): soilWaterSph with liquid and skeleton
// elastoplastic. The drag conserves momentum to round-off and relaxes the two
// phases at the mixture's rate; a saturated layer under still water carries
// its buoyant weight and puts its whole weight on the floor; a paddle turns
// through it and restarts to the byte; bad input is refused.
#include "CoupledCase.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <initializer_list>
#include <map>
#include <regex>
#include <sstream>

using namespace sph;
using namespace sph::test;
using namespace sph::test::coupled;
using Catch::Matchers::Contains;

namespace {

// Runs k to its endTime in `whole`, and in `parts` to `split` and then on
// from that time folder: the restart must say so, and `files` match byte for byte.
void checkRestart(const TempDir& whole, const TempDir& parts, CoupledCase k, Real split, std::initializer_list<const char*> files) {
    writeCoupledCase(whole, k);
    const auto w = run(whole);
    INFO(w.output);
    REQUIRE(w.exitCode == 0);
    const Real end = k.endTime;
    k.endTime = split;
    writeCoupledCase(parts, k);
    REQUIRE(run(parts).exitCode == 0);
    k.endTime = end;
    writeCoupledCase(parts, k);
    const auto r = run(parts, false);
    INFO(r.output);
    REQUIRE(r.exitCode == 0);
    CHECK_THAT(r.output, Contains("(restart)"));
    for (const char* f : files) {
        INFO(f);
        CHECK(parts.read(f) == whole.read(f));
    }
}

// Runs k with the particles renumbered every 5 steps, in `rebuilt` with no
// neighbour-list skin (every list built every step) and in `kept` with a skin
// of 0.2 of the support; returns the second run.
RunResult runTwoSkins(CoupledCase k, const TempDir& rebuilt, const TempDir& kept) {
    k.schemes = "reorderInterval 5;\nneighbourSkin 0;\n";
    writeCoupledCase(rebuilt, k);
    k.schemes = "reorderInterval 5;\nneighbourSkin 0.2;\n";
    writeCoupledCase(kept, k);
    const auto r0 = run(rebuilt), r1 = run(kept);
    INFO(r0.output);
    REQUIRE(r0.exitCode == 0);
    INFO(r1.output);
    REQUIRE(r1.exitCode == 0);
    return r1;
}

Vec<2> momentum(const ParticleSet<2>& a, const ParticleSet<2>& b) {
    Vec<2> P = Vec<2>::Zero();
    for (const auto* s : {&a, &b})
        for (std::size_t i = 0; i < s->size(); ++i) P += s->m[i] * s->v[i];
    return P;
}
Real totalMass(const ParticleSet<2>& a, const ParticleSet<2>& b) {
    Real M = 0;
    for (const auto* s : {&a, &b})
        for (Real m : s->m) M += m;
    return M;
}
Vec<2> meanVelocity(const ParticleSet<2>& s) {
    Vec<2> v = Vec<2>::Zero();
    for (const auto& vi : s.v) v += vi;
    return v / Real(s.size());
}

}  // namespace

TEST_CASE("water in a moving soil: the drag conserves momentum and relaxes the phases at beta (1 + mu)", "[soil][coupled][physics]") {
    // A uniform mixture, periodic both ways: water streaming through a soil at
    // rest. Pressure and stress stay uniform, so only the drag acts between the
    // phases: u = v_L - v_S decays as exp(-beta (1 + mu) t), beta = n g/K,
    // mu = n rho_w/((1 - n) rho_s), while the total momentum is m g t away from its start.
    struct Sand { Real n, K, t; };
    // Second: the water outweighs the soil (mu = 1.51) and beta dt is about 7.
    for (const Sand sand : {Sand{0.4, 0.1, 0.02}, Sand{0.8, 1e-4, 0.005}}) {
        DYNAMIC_SECTION("n " << sand.n << ", K " << sand.K) {
            TempDir c("coupledDrag");
            CoupledCase k;
            k.periodicY = true;
            k.soilHeight = k.waterHeight = 0.02;
            k.n = sand.n;
            k.K = sand.K;
            k.waterVelocity = "(0.01 0.002)";
            k.mobileSoil = "initialStress zero;";
            k.law = "type linearElastic; E 1e5; nu 0.3;";
            k.endTime = sand.t;
            k.writeInterval = sand.t / 2;
            writeCoupledCase(c, k);
            const auto r = run(c);
            INFO(r.output);
            REQUIRE(r.exitCode == 0);
            const auto L0 = liquidAt(c, "0"), S0 = soilAt(c, "0");
            const Vec<2> P0 = momentum(L0, S0), u0 = meanVelocity(L0) - meanVelocity(S0);
            const Real M = totalMass(L0, S0);
            const Real beta = sand.n * g0 / sand.K, mu = sand.n * rhoW / ((1 - sand.n) * rhoS);
            for (const Real t : {sand.t / 2, sand.t}) {
                std::ostringstream name;
                name << t;
                const auto L = liquidAt(c, name.str()), S = soilAt(c, name.str());
                const Vec<2> P = momentum(L, S);
                INFO("t " << t << ", P " << P.transpose() << ", P0 " << P0.transpose());
                CHECK(std::abs(P[0] - P0[0]) < 1e-12 * std::abs(P0[0]));
                CHECK(std::abs(P[1] - (P0[1] - M * g0 * t)) < 1e-12 * M * g0 * t);
                const Vec<2> u = meanVelocity(L) - meanVelocity(S);
                const Real decay = std::exp(-beta * (1 + mu) * t);
                if (decay > 1e-6) {
                    CHECK(u[0] / u0[0] == Approx(decay).epsilon(0.01));
                    CHECK(u[1] / u0[1] == Approx(decay).epsilon(0.01));
                } else {
                    CHECK(u.norm() < 1e-6 * u0.norm());  // relaxed, not oscillating
                }
                for (std::size_t i = 0; i < L.size(); ++i) CHECK((L.v[i] - L.v[0]).norm() < 1e-12);  // still uniform
            }
        }
    }
}

TEST_CASE("water in a moving soil: a saturated layer carries its buoyant weight", "[soil][coupled][physics]") {
    // From zero stress, damped: sigma'_v = (1 - n)(rho_s - rho_w) g z, the
    // lateral stress K0 sigma'_v, the pore water hydrostatic. Without the pore
    // pressure's force on the soil the layer would carry its dry weight,
    // (1 - n) rho_s g z, 61 % more. The top rows carry a few Pa more, from the liquid's transition zone at the soil
    // surface, less at finer dp (n 0.3: 3.5 Pa at dp 2 mm, 1.2 Pa at 1 mm),
    // so rows deeper than 8 dp are checked, at dp 1 mm.
    for (const Real n : {0.3, 0.5}) {
        DYNAMIC_SECTION("n " << n) {
            TempDir c("coupledBuoyancy");
            CoupledCase k;
            k.n = n;
            k.dp = 0.001;
            k.width = 0.01;
            k.soilHeight = 0.02;
            k.waterHeight = 0.03;
            k.endTime = 0.05;
            writeCoupledCase(c, k);
            const auto r = run(c);
            INFO(r.output);
            REQUIRE(r.exitCode == 0);
            std::ostringstream name;
            name << k.endTime;
            auto S = soilAt(c, name.str()), L = liquidAt(c, name.str());
            const auto& sxx = S.field("stressXX");
            const auto& syy = S.field("stressYY");
            const auto& nS = S.field("porosity");
            int checked = 0;
            for (std::size_t i = 0; i < S.size(); ++i) {
                const Real z = k.soilHeight - S.x[i][1];
                CHECK(nS[i] == Approx(n).margin(0.002));
                if (z < 8 * k.dp) continue;  // the surface rows carry a few Pa more
                INFO("depth " << z);
                CHECK(-syy[i] == Approx((1 - n) * (rhoS - rhoW) * g0 * z).epsilon(0.02));
                CHECK(sxx[i] / syy[i] == Approx(0.3 / 0.7).epsilon(0.02));
                ++checked;
            }
            CHECK(checked > 80);
            Real top = 0;
            for (const auto& x : L.x) top = std::max(top, x[1]);
            top += k.dp / 2;
            for (std::size_t i = 0; i < L.size(); ++i) {
                if (L.x[i][1] > k.soilHeight - 4 * k.dp) continue;  // the soil surface's transition zone
                INFO("liquid at y " << L.x[i][1]);
                CHECK(L.p[i] == Approx(rhoW * g0 * (top - L.x[i][1])).epsilon(0.02));
            }
        }
    }
}

TEST_CASE("water in a moving soil: an undrained start shares the buoyant weight by Skempton's B and starts at rest", "[soil][coupled][physics]") {
    // initialStress undrained: the pore water takes B = 1/(1 + n E_oed/K_w) of
    // the buoyant weight as an excess pressure B gamma' z, the skeleton the
    // rest. E 1 MPa against the model water's K_w = rho c0^2 = 0.4 MPa: B =
    // 0.426, so a start that put all of it on either phase would be far off.
    // K 1e-5 m/s: T = c_v t/H^2 = 0.004 in the run, which drains the
    // checked band (deeper than H/4) by less than 1 %. Measured after the first
    // step: 0.4262 / 0.5738 of the buoyant weight; over the run the shares swing
    // by about 3 % (0.440 / 0.593 at 2 ms, 0.413 / 0.575 at 10 ms), and the
    // largest speed stays under 1e-3 m/s (a start out of balance rang at
    // 0.1-0.2 m/s within 1e-4 s in the consolidation tutorial).
    TempDir c("coupledUndrained");
    CoupledCase k;
    k.K = 1e-5;
    k.endTime = 0.01;
    k.mobileSoil = "initialStress undrained;";
    writeCoupledCase(c, k);
    const auto r = run(c);
    INFO(r.output);
    REQUIRE(r.exitCode == 0);
    CHECK_THAT(r.output, Contains("initial stress undrained"));
    const Real Eoed = 1e6 * 0.7 / (1.3 * 0.4), Kw = rhoW * 20 * 20;
    const Real B = 1 / (1 + k.n * Eoed / Kw), gammaB = (1 - k.n) * (rhoS - rhoW) * g0;
    std::ostringstream tn;
    tn << k.endTime;
    auto S = soilAt(c, tn.str()), L = liquidAt(c, tn.str());
    const auto& syy = S.field("stressYY");
    Real shareSoil = 0, shareWater = 0, vmax = 0;
    int ns = 0, nl = 0;
    for (std::size_t i = 0; i < S.size(); ++i) {
        const Real z = k.soilHeight - S.x[i][1];
        vmax = std::max(vmax, S.v[i].norm());
        if (z < 0.25 * k.soilHeight || z > 0.85 * k.soilHeight) continue;
        shareSoil += -syy[i] / (gammaB * z);
        ++ns;
    }
    Real top = 0;
    for (const auto& x : L.x) top = std::max(top, x[1]);
    top += k.dp / 2;
    for (std::size_t i = 0; i < L.size(); ++i) {
        const Real z = k.soilHeight - L.x[i][1];
        vmax = std::max(vmax, L.v[i].norm());
        if (z < 0.25 * k.soilHeight || z > 0.85 * k.soilHeight) continue;
        shareWater += (L.p[i] - rhoW * g0 * (top - L.x[i][1])) / (gammaB * z);
        ++nl;
    }
    REQUIRE(ns > 50);
    REQUIRE(nl > 50);
    INFO("B " << B << ", skeleton " << shareSoil / ns << ", water " << shareWater / nl << ", largest speed " << vmax);
    CHECK(shareWater / nl == Approx(B).epsilon(0.05));
    CHECK(shareSoil / ns == Approx(1 - B).epsilon(0.05));
    CHECK(vmax < 0.01);
}

TEST_CASE("soil under still water starts at rest at its surface with an adaptive smoothing length", "[soil][coupled][physics]") {
    // The fill's pore water is rebased on the smooth porosity field, and an
    // adaptive h follows the density: until the two agree (the solver's first
    // rounds), the liquid at the soil surface started at +-2000 m/s^2 (0.2 m/s
    // after 1e-4 s), with a fixed skeleton as with a moving one.
    for (const bool mobile : {false, true}) {
        DYNAMIC_SECTION((mobile ? "moving skeleton" : "fixed skeleton")) {
            TempDir c("surfaceAtRest");
            CoupledCase k;
            k.endTime = 0.001;
            k.mobileSoil = "initialStress geostatic;";
            writeCoupledCase(c, k);
            if (!mobile) c.write("constant/soilProperties", header("soilProperties") + "model improved;\nadaptiveSmoothing yes;\n");
            const auto r = run(c);
            INFO(r.output);
            REQUIRE(r.exitCode == 0);
            const auto L = liquidAt(c, "0.001");
            Real vmax = 0;
            for (const auto& v : L.v) vmax = std::max(vmax, v.norm());
            CHECK(vmax < 0.005);
        }
    }
}

TEST_CASE("water in a moving soil: a restart equals an uninterrupted run", "[soil][coupled][restart]") {
    CoupledCase k;
    k.endTime = 0.01;
    k.writeInterval = 0.005;
    k.mobileSoil = "initialStress geostatic;";
    TempDir whole("coupledWhole"), parts("coupledParts");
    checkRestart(whole, parts, k, 0.005, {"0.01/solid", "0.01/liquid"});
}

TEST_CASE("water in a moving soil: the floor carries the weight of the soil and the water", "[soil][coupled][walls][physics]") {
    // The floor's load is the soil's stress on it plus the water's pressure
    // (each the exact reaction of its wall pairs); at rest they carry all the
    // weight, whatever share the pore pressure passes from the water to the soil.
    // At n 0.3 the soil alone would put 43 % of the weight on the floor, and with the water's n share of its pressure 61 %.
    for (const Real n : {0.3, 0.5}) {
        DYNAMIC_SECTION("n " << n) {
            TempDir c("coupledFloorLoad");
            CoupledCase k;
            k.n = n;
            k.endTime = 0.1;
            k.wallMotion = "floor { body 0; type fixed; origin (0 0); }\n";
            k.functions = "floorLoad { type wallForces; writeControl timeStep; writeInterval 50; }";
            writeCoupledCase(c, k);
            const auto r = run(c);
            INFO(r.output);
            REQUIRE(r.exitCode == 0);
            const auto S = soilAt(c, "0.1"), L = liquidAt(c, "0.1");
            const Real weight = g0 * totalMass(S, L);
            const auto load = lastLoads(c, "floorLoad");
            REQUIRE(load.count("floor_Fy[N]"));
            CHECK(-load.at("floor_Fy[N]") == Approx(weight).epsilon(0.01));
            CHECK(std::abs(load.at("floor_Fx[N]")) < 1e-3 * weight);
        }
    }
}

// The rows of a postProcessing file (time first), comments skipped.
std::vector<std::vector<Real>> rowsOf(const std::string& text) {
    std::vector<std::vector<Real>> rows;
    std::istringstream in(text);
    std::string line;
    while (std::getline(in, line)) {
        if (line.empty() || line[0] == '#') continue;
        std::istringstream l(line);
        std::vector<Real> row;
        for (Real v; l >> v;) row.push_back(v);
        rows.push_back(row);
    }
    return rows;
}

TEST_CASE("water in a moving soil: with the conservative pore force an undrained surcharge reaches the floor whole, and the pore water takes Skempton's B of it", "[soil][coupled][walls][physics]") {
    // K 1e-7: no water drains in the run, so the load, raised over 0.04 s,
    // is shared as at once: B = 1/(1 + n M/K_w). The rise spans about four
    // periods of the layer's undrained wave (about 10 ms at c0 20), so little
    // rings (over one period, the cosine rise left 1.6 % off the floor's
    // load); the means over the last 28 ms are the state it rings about. With the liquid keeping n_i of its pressure
    // force (mobileSoil poreForce interpolated) the floor carried 0.9 % less
    // than the load (1.1 % at c0 40, E 1e5, where B is 0.967).
    TempDir c("coupledSurcharge");
    CoupledCase k;
    k.dp = 0.0025;
    k.width = 0.025;
    k.soilHeight = 0.05;
    k.waterHeight = 0.07;
    k.K = 1e-7;
    k.law = "type linearElastic; E 1e5; nu 0.3;";
    const Real q = 2000, ramp = 0.04;
    k.mobileSoil = "initialStress geostatic; surcharge 2000; surchargeRamp 0.04; damping 100; poreForce conservative;";
    k.endTime = 0.07;
    k.wallMotion = "floor { body 0; type fixed; origin (0 0); }\n";
    k.functions = "floorLoad { type wallForces; writeControl timeStep; writeInterval 5; }\n"
                  "pore { type probes; fields (pressure); probeLocations ((0.0125 0.01) (0.0125 0.025)); writeControl timeStep; writeInterval 5; }";
    writeCoupledCase(c, k);
    const auto r = run(c);
    INFO(r.output);
    REQUIRE(r.exitCode == 0);
    const auto S = soilAt(c, "0"), L = liquidAt(c, "0");
    const Real weight = g0 * totalMass(S, L);
    const Real M = 1e5 * 0.7 / (1.3 * 0.4), Kw = rhoW * 20 * 20, B = 1 / (1 + k.n * M / Kw);
    Real load = 0, expected = 0;
    int n = 0;
    for (const auto& row : rowsOf(c.read("postProcessing/floorLoad/0/floorLoad.dat")))
        if (row[0] >= ramp + 0.002) {
            load += -row[2];
            expected += weight + q * k.width;
            ++n;
        }
    REQUIRE(n > 20);
    CHECK(load / expected == Approx(1).epsilon(0.005));
    for (int probe : {0, 1}) {
        const Real y = probe == 0 ? 0.01 : 0.025;
        Real u = 0;
        int m = 0;
        for (const auto& row : rowsOf(c.read("postProcessing/pore/0/pore.dat")))
            if (row[0] >= ramp + 0.002) {
                u += row[1 + probe] - rhoW * g0 * (k.waterHeight - y);
                ++m;
            }
        INFO("probe at y " << y);
        CHECK(u / m / (B * q) == Approx(1).epsilon(0.01));
    }
}

TEST_CASE("water in a moving soil: a paddle turns through saturated soil, and a restart equals an uninterrupted run", "[soil][coupled][walls][restart]") {
    CoupledCase k;
    k.law = "type DruckerPrager; E 1e6; nu 0.3; phi 30; c 0;";
    k.mobileSoil = "initialStress geostatic;";
    k.paddle = "min (0.006 0.018); max (0.014 0.022);";
    k.wallMotion = "paddle { body 1; type rotating; origin (0.01 0.02); omega 20; }\n"
                   "floor { body 0; type fixed; origin (0.01 0.02); }\n";
    k.functions = "loads { type wallForces; writeControl timeStep; writeInterval 10; }";
    k.endTime = 0.01;
    k.writeInterval = 0.005;
    TempDir whole("coupledPaddleWhole"), parts("coupledPaddleParts");
    checkRestart(whole, parts, k, 0.005, {"0.01/solid", "0.01/liquid", "0.01/wall"});
    // The paddle drives the mixture: it gives up power (the liquid's and the soil's loads on it oppose its turn).
    const auto load = lastLoads(whole, "loads");
    REQUIRE(load.count("paddle_Tz[N.m]"));
    CHECK(load.at("paddle_Tz[N.m]") < 0);
    CHECK(load.at("paddle_power[W]") < 0);
}

TEST_CASE("water in a moving soil: a restart equals an uninterrupted run in a column narrower than twice the lists' radius", "[soil][coupled][walls][restart]") {
    // 6 dp wide, periodic: rows hold two images of one neighbour (the lists'
    // radius is 3.3 dp with the default skin). Before their order was fixed and
    // the soil-liquid link told them apart, the restart differed by round-off.
    CoupledCase k;
    k.width = 0.012;
    k.law = "type DruckerPrager; E 1e6; nu 0.3; phi 30; c 0;";
    k.mobileSoil = "initialStress geostatic;";
    k.paddle = "min (0.002 0.018); max (0.01 0.022);";
    k.wallMotion = "paddle { body 1; type rotating; origin (0.006 0.02); omega 20; }\n";
    k.endTime = 0.01;
    k.writeInterval = 0.005;
    TempDir whole("coupledNarrowWhole"), parts("coupledNarrowParts");
    checkRestart(whole, parts, k, 0.005, {"0.01/solid", "0.01/liquid", "0.01/wall"});
}

TEST_CASE("water in a moving soil: a restart equals an uninterrupted run while the soil spreads over walls it did not touch", "[soil][coupled][walls][restart]") {
    // A saturated column 16 mm wide slumps under water along a fixed floor 40
    // mm wide. The walls' porosity is taken each step from the soil near them,
    // with the walls' own cover kept while they stand: a cover kept only for
    // the walls that had soil near at the first step left the floor ahead of
    // the slump with none, which a restart (that takes every wall afresh) did not.
    CoupledCase k;
    k.width = 0.04;
    k.soilWidth = 0.016;
    k.soilHeight = 0.03;
    k.waterHeight = 0.04;
    k.law = "type DruckerPrager; E 1e6; nu 0.3; phi 20; c 0;";
    k.mobileSoil = "initialStress geostatic;";
    k.endTime = 0.12;
    k.writeInterval = 0.04;
    TempDir whole("coupledSlumpWhole"), parts("coupledSlumpParts");
    checkRestart(whole, parts, k, 0.08, {"0.12/solid", "0.12/liquid", "0.12/wall"});
    // By the restart the toe has moved out by more than the floor's spacing:
    // floor particles that had no soil within their support now have.
    auto farthest = [](const ParticleSet<2>& S) {
        Real d = 0;  // from the column's middle, x = 8 mm, across the periodic width
        for (const auto& x : S.x) d = std::max(d, std::abs(std::remainder(x[0] - 0.008, 0.04)));
        return d;
    };
    CHECK(farthest(soilAt(parts, "0.08")) > 0.008 - k.dp / 2 + k.dp);
}

TEST_CASE("water in a moving soil in 3D: a paddle turns about x through saturated soil, and the skin does not change the result", "[soil][coupled][walls]") {
    // The 3D path of the coupled model (drumMixer3D's): a column periodic in x
    // and y, a paddle across x turning about the x axis inside the soil, both
    // phases renumbered every 5 steps; a list kept over several steps gives the
    // same bytes as lists built every step. The column is 6 dp wide, less than
    // twice the lists' radius with the skin (3.6 dp), so rows hold two images
    // of one neighbour: they must be ordered, and the soil's side of each
    // liquid-soil pair linked to the same image (the run differed by round-off
    // from the third step when they were not, and a restart too).
    CoupledCase k;
    k.threeD = true;
    k.waterVelocity = "(0 0 0)";
    k.width = 0.012;
    k.soilHeight = 0.02;
    k.waterHeight = 0.03;
    k.law = "type DruckerPrager; E 1e6; nu 0.3; phi 30; c 0;";
    k.mobileSoil = "initialStress geostatic;";
    k.paddle = "min (0.002 0.002 0.008); max (0.01 0.01 0.012);";
    k.wallMotion = "paddle { body 1; type rotating; origin (0.006 0.006 0.01); axis (1 0 0); omega 20; }\n"
                   "floor { body 0; type fixed; origin (0.006 0.006 0.01); }\n";
    k.functions = "loads { type wallForces; writeControl timeStep; writeInterval 10; }";
    k.endTime = 0.004;
    TempDir rebuilt("coupled3DSkin0"), kept("coupled3DSkin");
    const RunResult r1 = runTwoSkins(k, rebuilt, kept);
    for (const char* f : {"0.004/solid", "0.004/liquid", "0.004/wall"}) {
        INFO(f);
        CHECK(kept.read(f) == rebuilt.read(f));
    }
    const auto load = lastLoads(kept, "loads");
    REQUIRE(load.count("paddle_Tx[N.m]"));
    CHECK(load.at("paddle_Tx[N.m]") < 0);  // the mixture resists the turn about +x
    CHECK(load.at("paddle_power[W]") < 0);
    CHECK_THAT(r1.output, Contains("particles lost 0"));
}

TEST_CASE("water in a moving soil: renumbered lists follow the particles, and the skin does not change the result", "[soil][coupled][walls]") {
    // Every 5 steps both phases are renumbered in cell order. The lists follow
    // the new numbers instead of being built again (the soil's pairs, the
    // liquid's, and the soil-liquid lists both ways, with their link); a wrong
    // entry would show against the run with no skin, which builds every step.
    CoupledCase k;
    k.law = "type DruckerPrager; E 1e6; nu 0.3; phi 30; c 0;";
    k.mobileSoil = "initialStress geostatic;";
    k.paddle = "min (0.006 0.018); max (0.014 0.022);";
    k.wallMotion = "paddle { body 1; type rotating; origin (0.01 0.02); omega 20; }\n";
    k.endTime = 0.01;
    TempDir rebuilt("coupledSkin0"), kept("coupledSkin");
    const RunResult r1 = runTwoSkins(k, rebuilt, kept);
    for (const char* f : {"0.01/solid", "0.01/liquid", "0.01/wall"}) {
        INFO(f);
        CHECK(kept.read(f) == rebuilt.read(f));
    }
    std::smatch m;
    REQUIRE(std::regex_search(r1.output, m, std::regex(R"(Steps (\d+),[^\n]*\nNeighbour list: (\d+) builds[^\n]*, (\d+) of the solid and wall neighbours\nNeighbour list: (\d+) builds)")));
    const long renumberings = std::stol(m[1]) / 5;
    INFO("renumberings " << renumberings << ", builds: liquid " << m[2] << ", soil-liquid " << m[3] << ", soil " << m[4]);
    CHECK(renumberings > 30);
    for (int g = 2; g <= 4; ++g) CHECK(3 * std::stol(m[g]) < renumberings);
}

TEST_CASE("water in a moving soil: what it cannot run is refused, naming the file and the entry", "[soil][coupled][input]") {
    SECTION("the previous model: its EOS does not read the moving porosity") {
        TempDir c("coupledPrevious");
        CoupledCase k;
        k.model = "previous";
        writeCoupledCase(c, k);
        const auto r = run(c);
        CHECK(r.exitCode != 0);
        CHECK_THAT(r.output, Contains("soilProperties") && Contains("model improved"));
    }
    SECTION("a moving wall through a fixed skeleton") {
        TempDir c("coupledFixedPaddle");
        CoupledCase k;
        k.paddle = "min (0.006 0.018); max (0.014 0.022);";
        k.wallMotion = "paddle { body 1; type rotating; origin (0.01 0.02); omega 20; }\n";
        writeCoupledCase(c, k);
        c.write("constant/soilProperties", header("soilProperties") + "model improved;\n");
        const auto r = run(c);
        CHECK(r.exitCode != 0);
        CHECK_THAT(r.output, Contains("wallMotion") && Contains("skeleton elastoplastic"));
    }
    SECTION("an outflow buffer") {
        TempDir c("coupledBuffer");
        CoupledCase k;
        writeCoupledCase(c, k);
        c.write("constant/domain", c.read("constant/domain") + "outflow (ymin);\noutflowBuffer 0.006;\n");
        const auto r = run(c);
        CHECK(r.exitCode != 0);
        CHECK_THAT(r.output, Contains("domain") && Contains("moving soil"));
    }
}
