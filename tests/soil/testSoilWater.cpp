// Two-phase model (MODEL.md §4-§5): porosity field, seepage drag, and a
// saturated soil layer under still water (check C2), "improved" vs "previous".
#include "../solver/CaseFixture.hpp"

#include "sph/kernels/WendlandC2.hpp"
#include "sph/soil/SoilLoops.hpp"

#include <catch2/catch.hpp>

#include <array>
#include <map>

using namespace sph;
using namespace sph::test;

namespace {

constexpr Real rhoS = 2560, rho0 = 1000, g = 9.81;

void addSoilBlock(ParticleSet<2>& s, Label& id, int nx, int ny, Real dp, Real n, Real K) {
    for (const char* f : {"porosity", "soilDensity", "conductivity"}) s.addField(f);
    for (int i = 0; i < nx; ++i)
        for (int j = 0; j < ny; ++j) {
            const Real rd = rhoS * (1 - n);
            addParticle(s, id++, Vec<2>((i + 0.5) * dp, (j + 0.5) * dp), rd, rd * dp * dp, 0);
            s.field("porosity").back() = n;
            s.field("soilDensity").back() = rhoS;
            s.field("conductivity").back() = K;
        }
}

struct SoilFieldAt {
    Real porosity, dragRate, soilPorosity;
};

// Porosity and drag rate at one probe liquid particle in a soil block.
SoilFieldAt probe(const Vec<2>& x, Real n, Real K, bool correction, bool withFloorWall) {
    const Real dp = 0.01, h = 1.5 * dp;
    ParticleSet<2> solid(Phase::solid), liq(Phase::liquid), wall(Phase::wall);
    Label id = 0;
    addSoilBlock(solid, id, 30, 30, dp, n, K);
    if (withFloorWall)
        for (int i = 0; i < 30; ++i)
            for (int j = -4; j < 0; ++j) addParticle(wall, id++, Vec<2>((i + 0.5) * dp, (j + 0.5) * dp), rho0, rho0 * dp * dp, 0);
    addParticle(liq, id++, x, n * rho0, n * rho0 * dp * dp, 0);
    Box<2> box;
    box.lo = Vec<2>(-0.1, -0.1);
    box.hi = Vec<2>(0.4, 0.4);
    CellList<2> sc, wc;
    sc.setGrid(box, 2 * h);
    wc.setGrid(box, 2 * h);
    sc.build(solid.x);
    wc.build(wall.x);
    soil::SolidConstants c;
    for (std::size_t j = 0; j < solid.size(); ++j) {
        c.trueVolume.push_back(solid.m[j] / rhoS);
        c.bulkVolume.push_back(c.trueVolume.back() / (1 - n));
        c.dragVolume.push_back(c.bulkVolume.back() * (g / K));
    }
    std::vector<Real> wallVolume(wall.size(), dp * dp);
    soil::LiquidWork<2> w;
    w.h = {h};
    w.nEff = {0};
    w.porosity = {0};
    w.wallOpen = {0};
    w.soilPorosity = {0};
    std::vector<Real> drag(1);
    CrossList<2> liqSolid, liqWall;
    liqSolid.build(liq.x, solid.x, sc, 2 * h);
    liqWall.build(liq.x, wall.x, wc, 2 * h);
    soil::porosityAndDrag<2, WendlandC2<2>>(liq, w, solid, liqSolid, c, wall, wallVolume, liqWall, h, 0.02, correction, drag);
    return {w.porosity[0], drag[0], w.soilPorosity[0]};
}

// system/controlDict for soilWaterSph, written once at endTime (or every writeInterval).
void writeSoilWaterControlDict(const TempDir& c, Real endTime, Real writeInterval = 0) {
    ControlDict cd;
    cd.endTime = endTime;
    cd.writeInterval = writeInterval > 0 ? writeInterval : endTime;
    cd.application = "soilWaterSph";
    c.write("system/controlDict", cd.text());
}

}  // namespace

TEST_CASE("porosity field inside a uniform soil block equals the input porosity", "[soil]") {
    for (Real n : {0.1, 0.3, 0.5, 0.7, 0.9}) {
        const auto f = probe(Vec<2>(0.153, 0.147), n, 1e-3, true, false);
        // The lattice sum of V W at h = 1.5 dp is exact to 0.5 %, on (1 - n).
        CHECK(f.porosity == Approx(n).margin(0.005 * (1 - n) + 1e-9));
    }
}

TEST_CASE("porosity of soil packed against a wall is its own n, not rising towards 1", "[soil]") {
    const Real n = 0.4;
    const auto f = probe(Vec<2>(0.15, 0.005), n, 1e-3, true, true);
    CHECK(f.porosity == Approx(n).margin(0.02));
    // Without the wall the same point sits at the block's edge: the field is smeared there.
    const auto open = probe(Vec<2>(0.15, 0.005), n, 1e-3, true, false);
    CHECK(open.porosity > n + 0.1);
}

TEST_CASE("Hazen's h_c reads the soil's own porosity, not the field smoothed at the soil surface", "[soil][unsaturated]") {
    const Real n = 0.485;
    // 0.2 dp inside the block's top face (the block spans 0 ... 0.3 m): the field is smeared there.
    const auto edge = probe(Vec<2>(0.15, 0.298), n, 1e-3, true, false);
    CHECK(edge.porosity > n + 0.1);
    CHECK(edge.soilPorosity == Approx(n).epsilon(1e-12));
    const auto inside = probe(Vec<2>(0.153, 0.147), n, 1e-3, true, false);
    CHECK(inside.soilPorosity == Approx(n).epsilon(1e-12));
    const auto away = probe(Vec<2>(0.15, 0.36), n, 1e-3, true, false);  // 6 dp above the block: no soil in the support
    CHECK(away.soilPorosity == 1);
    CHECK(away.porosity == 1);
}

TEST_CASE("seepage drag rate is n g/K (Darcy) and does not change with modification 1", "[soil]") {
    for (Real n : {0.2, 0.5, 0.8}) {
        const Real K = 2e-3;
        const auto on = probe(Vec<2>(0.15, 0.15), n, K, true, false);
        const auto off = probe(Vec<2>(0.15, 0.15), n, K, false, false);
        CHECK(on.dragRate == Approx(n * g / K).epsilon(0.01));
        CHECK(on.dragRate == Approx(off.dragRate).epsilon(1e-12));  // eq. 8 compensation
    }
}

TEST_CASE("seepage drag on one liquid particle beside one solid particle: the analytic solution", "[soil][physics]") {
    // dv/dt = g - beta v with beta = n_i (g/K)_i from the kernel sums of the one
    // solid particle: v_x = v0 e^{-beta t}, v_y = -(g/beta)(1 - e^{-beta t}).
    // The step (CFL, 0.375 ms) is 0.66/beta: an explicit drag would need < 2/beta
    // and be off by O(beta dt); the exact integration is exact for constant beta
    // (it moves 0.6 um away from the solid one and 11 um across: beta stays constant to 1e-4).
    TempDir c("twoParticleDrag");
    const Real dp = 0.01, h = 1.5 * dp, n = 0.5, K = 1e-3, v0 = 1e-3, c0 = 10, endTime = 0.002;
    ParticleSet<2> liq(Phase::liquid), solid(Phase::solid);
    Label id = 0;
    addSoilBlock(solid, id, 1, 1, dp, n, K);  // one solid particle at (dp/2, dp/2)
    addParticle(liq, id++, Vec<2>(dp, 0.5 * dp), rho0, rho0 * dp * dp, 0);
    liq.v[0] = Vec<2>(v0, 0);
    fs::create_directories(c / "0");
    writeParticleFile<2>((c / "0/liquid").string(), liq, dp, false);
    writeParticleFile<2>((c / "0/solid").string(), solid, dp, false);
    writeSoilWaterControlDict(c, endTime);
    c.write("system/sphSchemes", header("sphSchemes") + "kernel WendlandC2;\nsmoothingLength 1.5;\nviscosity { type laminar; }\n");
    c.write("constant/liquidProperties", liquidProperties(rho0, 1e-3, c0));
    c.write("constant/g", gravity(0, -g));
    c.write("constant/soilProperties", header("soilProperties") + "model improved;\nadaptiveSmoothing no;\n");
    c.write("constant/domain", header("domain") + "min (-0.1 -0.1);\nmax (0.1 0.1);\n");
    const std::string cmd = "env " + defaultThreads() + " '" SPH_BIN_DIR "/soilWaterSph' -case '" + c.str() + "' > '" + (c / "log").string() + "' 2>&1";
    const int status = std::system(cmd.c_str());
    INFO(c.read("log"));
    REQUIRE(WIFEXITED(status));
    REQUIRE(WEXITSTATUS(status) == 0);
    Particles<2> p;
    std::ostringstream t;
    t << endTime;
    readTimeFolder<2>((c / t.str()).string(), p);
    REQUIRE(p.liquid.size() == 1);
    // The two sums at r = dp/2 (docs/theory.md): V_s = (1 - n) dp^2, V_b = dp^2, open = max(1, V_b W).
    const Real W = WendlandC2<2>::W(0.5 * dp, h), Vb = dp * dp, open = std::max(Real(1), Vb * W);
    const Real ni = 1 - (1 - n) * Vb * W / open, beta = ni * Vb * W * (g / K) / open;
    INFO("beta = " << beta << " 1/s, beta dt ~ " << beta * 0.25 * h / c0);
    REQUIRE(beta * 0.25 * h / c0 > 0.5);  // the step is not small against the drag time
    const Real e = std::exp(-beta * endTime);
    CHECK(p.liquid.v[0][0] == Approx(v0 * e).epsilon(1e-3));
    CHECK(p.liquid.v[0][1] == Approx(-(g / beta) * (1 - e)).epsilon(1e-3));
}

namespace {

// One liquid particle at rest at `fallStart`, deep in a uniform soil block
// (the probe's: 30 x 30 particles, dp 0.01 m), falling under gravity. Alone it
// has no pressure or viscous force: dv/dt = g - beta v. `drag` is appended to
// constant/soilProperties.
const Vec<2> fallStart(0.153, 0.147);

void writeFallCase(const TempDir& c, Real n, Real K, const std::string& drag, Real endTime, Real writeInterval = 0) {
    const Real dp = 0.01;
    ParticleSet<2> liq(Phase::liquid), solid(Phase::solid);
    Label id = 0;
    addSoilBlock(solid, id, 30, 30, dp, n, K);
    addParticle(liq, id++, fallStart, n * rho0, n * rho0 * dp * dp, 0);
    fs::create_directories(c / "0");
    writeParticleFile<2>((c / "0/liquid").string(), liq, dp, false);
    writeParticleFile<2>((c / "0/solid").string(), solid, dp, false);
    writeSoilWaterControlDict(c, endTime, writeInterval);
    c.write("system/sphSchemes", header("sphSchemes") + "kernel WendlandC2;\nsmoothingLength 1.5;\nviscosity { type laminar; }\n");
    c.write("constant/liquidProperties", liquidProperties(rho0, 1e-3, 10));
    c.write("constant/g", gravity(0, -g));
    c.write("constant/soilProperties", header("soilProperties") + "model improved;\nadaptiveSmoothing no;\n" + drag);
    c.write("constant/domain", header("domain") + "min (-0.1 -0.1);\nmax (0.4 0.4);\n");
}

void runSoilWater(const TempDir& c) {
    const std::string cmd = "env " + defaultThreads() + " '" SPH_BIN_DIR "/soilWaterSph' -case '" + c.str() + "' >> '" + (c / "log").string() + "' 2>&1";
    const int status = std::system(cmd.c_str());
    INFO(c.read("log"));
    REQUIRE(WIFEXITED(status));
    REQUIRE(WEXITSTATUS(status) == 0);
}

std::string timeName(Real t) {
    std::ostringstream o;
    o << t;
    return o.str();
}

}  // namespace

TEST_CASE("drag darcy, named or not, gives bit-identical results, and forchheimer changes them", "[soil][drag]") {
    const Real n = 0.4, K = 1e-2, endTime = 0.01;
    std::map<std::string, std::string> liquid;  // soilProperties' drag entry -> the liquid file at endTime
    for (const std::string drag : {"", "drag { type darcy; }\n", "drag { type forchheimer; b 1e3; }\n"}) {
        TempDir c("dragIdentity");
        writeFallCase(c, n, K, drag, endTime);
        runSoilWater(c);
        liquid[drag] = c.read(timeName(endTime) + "/liquid");
        if (drag.empty()) CHECK_THAT(c.read("log"), Catch::Matchers::Contains("seepage drag Darcy"));
    }
    CHECK(liquid.at("drag { type darcy; }\n") == liquid.at(""));
    CHECK(liquid.at("drag { type forchheimer; b 1e3; }\n") != liquid.at(""));  // the entry is read and acts
}

TEST_CASE("forchheimer drag: terminal speed of a liquid particle in soil solves n (g/K) v + g b n^2 v^2 = g", "[soil][drag][physics]") {
    // Steady fall: beta(|v|) |v| = g with beta = n (g/K) + g b n^2 |v|. n and
    // n (g/K) are the solver's kernel sums at the final position (probe); Darcy
    // alone would give g/(n g/K) = 0.025 m/s, 8 % (b 1e3) and 62 % (b 1e4) faster.
    // The rate is lagged half a step, but steady: the fall converges to the root.
    const Real n = 0.4, K = 1e-2, endTime = 0.1;  // 40 drag times
    for (Real b : {1e3, 1e4}) {
        INFO("b = " << b);
        TempDir c("forchheimerFall");
        std::ostringstream drag;
        drag << "drag { type forchheimer; b " << b << "; }\n";
        writeFallCase(c, n, K, drag.str(), endTime);
        runSoilWater(c);
        Particles<2> p;
        readTimeFolder<2>((c / timeName(endTime)).string(), p);
        REQUIRE(p.liquid.size() == 1);
        const Vec<2> x = p.liquid.x[0], v = p.liquid.v[0];
        REQUIRE((x - fallStart).norm() < 0.01);  // still deep in the block
        const auto f = probe(x, n, K, true, false);
        const Real ni = f.porosity, darcy = f.dragRate;  // n_i, n_i (g/K)_i
        const Real A = g * b * ni * ni, terminal = (-darcy + std::sqrt(darcy * darcy + 4 * A * g)) / (2 * A);
        INFO("n_i = " << ni << ", Darcy rate " << darcy << " 1/s, v = " << v.transpose() << ", root " << terminal);
        CHECK(-v[1] == Approx(terminal).epsilon(1e-3));
        CHECK(std::abs(v[0]) < 1e-3 * terminal);
        CHECK(-v[1] < 0.99 * g / darcy);  // slower than Darcy
        // The stored rate is the law's: beta |v| = g.
        CHECK(p.liquid.field("dragRate")[0] * -v[1] == Approx(g).epsilon(1e-3));
    }
}

TEST_CASE("forchheimer drag: a restart reproduces the uninterrupted run byte for byte", "[soil][drag][restart]") {
    // The rate depends on the speed: the restart keeps the file's rate (that of
    // the last half kick) instead of recomputing it from the end-of-step velocity.
    const Real n = 0.4, K = 1e-2, endTime = 0.02, half = 0.01;
    const std::string drag = "drag { type forchheimer; grainDiameter 5e-4; }\n";
    TempDir straight("forchheimerStraight"), restarted("forchheimerRestart");
    writeFallCase(straight, n, K, drag, endTime, half);
    runSoilWater(straight);
    writeFallCase(restarted, n, K, drag, half, half);
    runSoilWater(restarted);
    writeSoilWaterControlDict(restarted, endTime, half);
    runSoilWater(restarted);
    REQUIRE(timeFolderNames(restarted.path()) == timeFolderNames(straight.path()));
    for (const char* f : {"liquid", "time"}) {
        INFO(f);
        CHECK(restarted.read(timeName(endTime) + "/" + f) == straight.read(timeName(endTime) + "/" + f));
    }
}

namespace {

struct SaturatedResult {
    Real theta;            // liquid volume fraction in the soil box
    Real worstPressure;    // max |<p>/(rho0 g z) - 1| over 2-dp layers inside the soil (a piezometer reading)
    Real vmax;
    int exitCode;
};

// A soil layer (n, 0.08 m) saturated under 0.08 m of still water, periodic in x.
SaturatedResult saturatedSoil(Real n, const std::string& model, Real endTime) {
    TempDir c("saturatedSoil");
    const Real dp = 0.005, c0 = 20, Hs = 0.08, Hw = 0.16, W = 0.04;
    const int nx = int(W / dp + 0.5), ns = int(Hs / dp + 0.5), nw = int(Hw / dp + 0.5);
    ParticleSet<2> liq(Phase::liquid), solid(Phase::solid), wall(Phase::wall);
    Label id = 0;
    for (int i = 0; i < nx; ++i)
        for (int j = 0; j < nw; ++j) {
            const Real y = (j + 0.5) * dp, p = rho0 * g * (Hw - y), rho = hydrostaticDensity(rho0, c0, p);
            const Real f = y < Hs ? n : 1;
            addParticle(liq, id++, Vec<2>((i + 0.5) * dp, y), f * rho, f * rho * dp * dp, p);
        }
    addSoilBlock(solid, id, nx, ns, dp, n, 1e-2);
    for (int i = 0; i < nx; ++i)
        for (int j = -4; j < 0; ++j) addParticle(wall, id++, Vec<2>((i + 0.5) * dp, (j + 0.5) * dp), rho0, rho0 * dp * dp, 0);
    fs::create_directories(c / "0");
    writeParticleFile<2>((c / "0/liquid").string(), liq, dp, false);
    writeParticleFile<2>((c / "0/solid").string(), solid, dp, false);
    writeParticleFile<2>((c / "0/wall").string(), wall, dp, false);
    writeSoilWaterControlDict(c, endTime);
    c.write("system/sphSchemes", header("sphSchemes") + "kernel WendlandC2;\ndensityDiffusion { type Fourtakas; delta 0.1; }\n"
                                 "viscosity { type laminarArtificial; alpha 0.02; }\n");
    c.write("constant/liquidProperties", liquidProperties(rho0, 1e-3, c0));
    c.write("constant/g", gravity(0, -g));
    c.write("constant/soilProperties", header("soilProperties") + "model " + model + ";\n");
    std::ostringstream dom;
    dom << "min (0 " << -5 * dp << ");\nmax (" << W << " 0.3);\nperiodic (x);\n";
    c.write("constant/domain", dom.str());
    const std::string cmd = "env " + defaultThreads() + " '" SPH_BIN_DIR "/soilWaterSph' -case '" + c.str() + "' > '" +
                            (c / "log").string() + "' 2>&1";
    const int status = std::system(cmd.c_str());
    SaturatedResult r{};
    r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    if (r.exitCode != 0) { UNSCOPED_INFO(c.read("log")); return r; }
    Particles<2> p;
    std::ostringstream t;
    t << endTime;
    readTimeFolder<2>((c / t.str()).string(), p);
    Real vol = 0;
    std::map<int, std::array<Real, 3>> layers;  // sum p, sum depth, count
    for (std::size_t i = 0; i < p.liquid.size(); ++i) {
        const Real y = p.liquid.x[i][1];
        if (y < Hs) vol += p.liquid.m[i] / rho0;
        r.vmax = std::max(r.vmax, p.liquid.v[i].norm());
        // Interior of the layer: the soil surface is smeared over the support (2h = 3 dp)
        // and its transition zone deviates by up to 10 % at n = 0.2 (issue 3 note).
        if (y > 3 * dp && y < Hs - 4 * dp) {
            auto& l = layers[int(y / (2 * dp))];
            l[0] += p.liquid.p[i];
            l[1] += Hw - y;
            l[2] += 1;
        }
    }
    for (const auto& [k, l] : layers) r.worstPressure = std::max(r.worstPressure, std::abs(l[0] / (rho0 * g * l[1]) - 1));
    r.theta = vol / (W * Hs);
    return r;
}

}  // namespace

TEST_CASE("saturated soil under still water: pore pressure and water content (check C2)", "[soil][physics]") {
    for (Real n : {0.2, 0.5}) {
        const auto r = saturatedSoil(n, "improved", 0.3);
        REQUIRE(r.exitCode == 0);
        INFO("n = " << n);
        CHECK(std::abs(r.theta - n) <= 0.01);
        CHECK(r.worstPressure <= 0.02);
        CHECK(r.vmax < 0.01);
    }
}

TEST_CASE("without modification 1 the liquid packs into the soil (the paper's 'previous' model)", "[soil][physics]") {
    // EOS on the bulk density n rho: a tension that draws the water above into
    // the pores until the liquid is at rho0 in bulk (theta -> 1). At n <= 0.5
    // that tension blows the run up; at n = 0.7 it runs.
    const Real n = 0.7;
    const auto r = saturatedSoil(n, "previous", 0.2);
    REQUIRE(r.exitCode == 0);
    CHECK(r.theta > n + 0.1);
}
