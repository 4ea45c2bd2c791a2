// Tests for the function objects (probes, lineSample, surgeFront,
// freeSurfaceHeight, particleCount) and the sphPostProcess utility, on a
// hand-built hydrostatic block of liquid whose answers are known exactly.
#include "../support/ErrorOf.hpp"
#include "../support/ScratchDir.hpp"
#include "sph/dictionary/Dictionary.hpp"
#include "sph/dictionary/InputError.hpp"
#include "sph/functionObjects/FunctionObject.hpp"
#include "sph/functionObjects/types/FreeSurfaceHeight.hpp"
#include "sph/functionObjects/types/SurgeFront.hpp"
#include "sph/io/ParticleFile.hpp"
#include "sph/kernels/WendlandC2.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using namespace sph;
using Catch::Matchers::Contains;

namespace {

constexpr Real dp = 0.01, rho0 = 1000, gAcc = 9.81;
constexpr int nx = 40, ny = 20;  // block 0.4 m x 0.2 m, particle centres at (i + 1/2) dp
constexpr Real H = ny * dp;

using sph::testsupport::TempDir;

void addLiquid(Particles<2>& p, const Vec<2>& x, const Vec<2>& v) {
    auto& L = p.liquid;
    const std::size_t n = L.size();
    L.resize(n + 1);
    L.id[n] = Label(n);
    L.x[n] = x;
    L.v[n] = v;
    L.a[n].setZero();
    L.rho[n] = rho0;
    L.m[n] = rho0 * dp * dp;
    L.p[n] = rho0 * gAcc * (H - x.y());  // hydrostatic, zero at the free surface y = H
}

// The block, at rest except a uniform velocity (0.5, -0.25).
Particles<2> block() {
    Particles<2> p;
    for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i) addLiquid(p, Vec<2>((i + 0.5) * dp, (j + 0.5) * dp), Vec<2>(0.5, -0.25));
    return p;
}

SampleContext<2> context(const Particles<2>& p) {
    const WendlandC2<2> k(1.3 * dp);
    return SampleContext<2>{p, k.h(), k.radius(), dp, rho0, Vec<2>(0, -gAcc), [k](Real r) { return k.W(r); }};
}

std::vector<std::unique_ptr<FunctionObject<2>>> make(const std::string& functions, const std::string& caseDir,
                                                     const std::string& start = "0") {
    const Dictionary d = Dictionary::fromString("functions {\n" + functions + "\n}\n", "system/controlDict");
    return makeFunctionObjects<2>(&d.subDict("functions"), caseDir, start);
}

struct DatFile {
    std::vector<std::string> header;        // the '#' lines
    std::vector<std::vector<double>> rows;  // "nan" read as NaN
};

DatFile readDat(const fs::path& path) {
    REQUIRE(fs::exists(path));
    DatFile f;
    std::ifstream in(path);
    std::string line;
    while (std::getline(in, line)) {
        if (line.empty()) continue;
        if (line[0] == '#') { f.header.push_back(line); continue; }
        std::istringstream ss(line);
        std::vector<double> row;
        std::string tok;
        while (ss >> tok) row.push_back(std::strtod(tok.c_str(), nullptr));
        f.rows.push_back(row);
    }
    return f;
}

using sph::testsupport::errorOf;

}  // namespace

TEST_CASE("probes interpolate the hydrostatic block and write nan at a dry point", "[functionObjects]") {
    TempDir dir;
    const Particles<2> p = block();
    auto fos = make("probes1 { type probes; fields (pressure density velocity);\n"
                    "  probeLocations ((0.2 0.1) (0.123 0.0871) (5 5)); }",
                    dir.str());
    REQUIRE(fos.size() == 1);
    fos[0]->execute(context(p), 0);
    fos[0]->execute(context(p), 0.1);

    const DatFile f = readDat(dir.root / "postProcessing/probes1/0/probes1.dat");
    REQUIRE(!f.header.empty());
    CHECK_THAT(f.header.back(), Contains("# time[s] pressure_0[Pa] pressure_1[Pa] pressure_2[Pa] density_0"));
    CHECK_THAT(f.header.back(), Contains("velocity_y_2[m/s]"));
    REQUIRE(f.rows.size() == 2);
    const auto& r = f.rows[1];
    REQUIRE(r.size() == 1 + 3 + 3 + 2 * 3);
    CHECK(r[0] == 0.1);
    CHECK(r[1] == Approx(rho0 * gAcc * (H - 0.1)).epsilon(0.01));
    CHECK(r[2] == Approx(rho0 * gAcc * (H - 0.0871)).epsilon(0.01));
    CHECK(std::isnan(r[3]));
    CHECK(r[4] == Approx(rho0).epsilon(1e-12));  // a constant field is reproduced exactly (Shepard)
    CHECK(r[5] == Approx(rho0).epsilon(1e-12));
    CHECK(std::isnan(r[6]));
    CHECK(r[7] == Approx(0.5).epsilon(1e-12));    // velocity_x_0
    CHECK(r[10] == Approx(-0.25).epsilon(1e-12)); // velocity_y_0
    CHECK(std::isnan(r[12]));
}

TEST_CASE("probes equal the brute-force Shepard sum on a disordered set", "[functionObjects]") {
    // Jittered positions and random densities at fixed mass, so the volumes m/rho
    // differ: checks the V_j weighting and that the cell list misses no neighbour.
    TempDir dir;
    Particles<2> p = block();
    std::mt19937 rng(7);
    std::uniform_real_distribution<Real> jitter(-0.3 * dp, 0.3 * dp), dens(900, 1100);
    for (std::size_t j = 0; j < p.liquid.size(); ++j) {
        p.liquid.x[j] += Vec<2>(jitter(rng), jitter(rng));
        p.liquid.rho[j] = dens(rng);
    }
    const std::vector<Vec<2>> pts{{0.2, 0.1}, {0.013, 0.191}, {0.333, 0.05}};
    auto fos = make("p { type probes; fields (density pressure); probeLocations ((0.2 0.1) (0.013 0.191) (0.333 0.05)); }", dir.str());
    const SampleContext<2> ctx = context(p);
    fos[0]->execute(ctx, 0);
    const auto row = readDat(dir.root / "postProcessing/p/0/p.dat").rows.at(0);
    for (std::size_t k = 0; k < pts.size(); ++k) {
        Real sw = 0, srho = 0, sp = 0;
        for (std::size_t j = 0; j < p.liquid.size(); ++j) {
            const Real r = (pts[k] - p.liquid.x[j]).norm();
            if (r >= ctx.radius) continue;
            const Real w = ctx.W(r) * p.liquid.m[j] / p.liquid.rho[j];
            sw += w; srho += w * p.liquid.rho[j]; sp += w * p.liquid.p[j];
        }
        CHECK(row.at(1 + k) == Approx(srho / sw).epsilon(1e-12));
        CHECK(row.at(4 + k) == Approx(sp / sw).epsilon(1e-12));
    }
}

TEST_CASE("function objects work in 3D", "[functionObjects]") {
    TempDir dir;
    Particles<3> p;
    for (int k = 0; k < 10; ++k)
        for (int j = 0; j < 10; ++j)
            for (int i = 0; i < 10; ++i) {
                auto& L = p.liquid;
                const std::size_t n = L.size();
                L.resize(n + 1);
                L.x[n] = Vec<3>((i + 0.5) * dp, (j + 0.5) * dp, (k + 0.5) * dp);
                L.v[n] = Vec<3>(1, 2, 3);
                L.rho[n] = rho0;
                L.m[n] = rho0 * dp * dp * dp;
                L.p[n] = rho0 * gAcc * (0.1 - L.x[n].z());
            }
    const WendlandC2<3> k(1.3 * dp);
    const SampleContext<3> ctx{p, k.h(), k.radius(), dp, rho0, Vec<3>(0, 0, -gAcc), [k](Real r) { return k.W(r); }};
    const Dictionary d = Dictionary::fromString(
        "functions {\n p { type probes; fields (velocity pressure); probeLocations ((0.05 0.05 0.05)); }\n"
        " f { type surgeFront; direction (0 1 0); }\n h { type freeSurfaceHeight; positions (0.05); } }\n");
    auto fos = makeFunctionObjects<3>(&d.subDict("functions"), dir.str(), "0");
    for (auto& fo : fos) fo->execute(ctx, 0);
    const auto pr = readDat(dir.root / "postProcessing/p/0/p.dat").rows.at(0);
    REQUIRE(pr.size() == 5);
    CHECK(pr[3] == Approx(3).epsilon(1e-12));
    CHECK(pr[4] == Approx(rho0 * gAcc * 0.05).epsilon(0.01));
    CHECK(readDat(dir.root / "postProcessing/f/0/f.dat").rows.at(0).at(1) == Approx(0.095).epsilon(1e-14));
    CHECK(readDat(dir.root / "postProcessing/h/0/h.dat").rows.at(0).at(1) == Approx(0.1).epsilon(1e-14));  // up = z from g
    const InputError e = errorOf([&] {
        const Dictionary bad = Dictionary::fromString("functions { f { type surgeFront; direction (1 0); } }");
        makeFunctionObjects<3>(&bad.subDict("functions"), dir.str(), "0");
    });
    CHECK_THAT(e.what(), Contains("expected 3 components (the case is 3D), got 2"));
}

TEST_CASE("lineSample writes nPoints rows per time along the line", "[functionObjects]") {
    TempDir dir;
    const Particles<2> p = block();
    auto fos = make("line { type lineSample; start (0.2 0.05); end (0.2 0.15); nPoints 5; fields (pressure); }", dir.str());
    fos[0]->execute(context(p), 0);
    fos[0]->execute(context(p), 0.2);
    const DatFile f = readDat(dir.root / "postProcessing/line/0/line.dat");
    CHECK(f.header.back() == "# time[s] s[m] x[m] y[m] pressure[Pa]");
    REQUIRE(f.rows.size() == 10);
    for (int k = 0; k < 5; ++k) {
        const auto& r = f.rows[5 + k];
        CHECK(r[0] == 0.2);
        CHECK(r[1] == Approx(0.025 * k));
        CHECK(r[3] == Approx(0.05 + 0.025 * k));
        CHECK(r[4] == Approx(rho0 * gAcc * (H - r[3])).epsilon(0.01));
    }
}

TEST_CASE("surgeFront ignores a lone droplet ahead of the block", "[functionObjects]") {
    TempDir dir;
    Particles<2> p = block();
    addLiquid(p, Vec<2>(1.0, 0.005), Vec<2>(2, 0));        // splashed droplet
    addLiquid(p, Vec<2>(0.8, 0.005), Vec<2>(2, 0));        // and a pair that touch: 1 neighbour each
    addLiquid(p, Vec<2>(0.8 + dp, 0.005), Vec<2>(2, 0));
    const Real blockFront = (nx - 0.5) * dp;
    auto fos = make("front { type surgeFront; direction (2 0); origin (0 0); }\n"
                    "raw { type surgeFront; direction (1 0); minNeighbours 0; }\n"
                    "one { type surgeFront; direction (1 0); minNeighbours 1; }\n"
                    "two { type surgeFront; direction (1 0); minNeighbours 2; }\n"
                    "back { type surgeFront; direction (-1 0); origin (0.4 0); }",
                    dir.str());
    for (auto& fo : fos) fo->execute(context(p), 0.05);
    auto front = [&](const std::string& n) { return readDat(dir.root / ("postProcessing/" + n + "/0/" + n + ".dat")).rows.at(0).at(1); };
    CHECK(front("front") == Approx(blockFront).epsilon(1e-14));
    CHECK(front("raw") == 1.0);
    CHECK(front("one") == 0.8 + dp);         // the pair has exactly one neighbour each ...
    CHECK(front("two") == Approx(blockFront).epsilon(1e-14));  // ... a particle is not its own neighbour
    CHECK(readDat(dir.root / "postProcessing/back/0/back.dat").rows.at(0).at(1) == Approx(0.4 - 0.5 * dp).epsilon(1e-14));
    const DatFile f = readDat(dir.root / "postProcessing/front/0/front.dat");
    CHECK(f.header.back() == "# time[s] front[m]");
    CHECK(f.rows.at(0).at(0) == 0.05);
}

TEST_CASE("surgeFront with phase solid gives a moving soil's runout, and refuses an unknown phase", "[functionObjects]") {
    TempDir dir;
    Particles<2> p = block();  // liquid to x = (nx - 0.5) dp
    p.solid = p.liquid;        // the same block as soil, shifted by 0.3 m, and a lone grain ahead of it
    p.solid.phase = Phase::solid;
    for (auto& x : p.solid.x) x.x() += 0.3;
    p.solid.append(p.solid);
    p.solid.resize(p.liquid.size() + 1);
    p.solid.x.back() = Vec<2>(1.5, 0.005);
    auto fos = make("soil { type surgeFront; direction (1 0); phase solid; }\nwater { type surgeFront; direction (1 0); phase liquid; }", dir.str());
    for (auto& fo : fos) fo->execute(context(p), 0.1);
    auto front = [&](const std::string& n) { return readDat(dir.root / ("postProcessing/" + n + "/0/" + n + ".dat")).rows.at(0).at(1); };
    CHECK(front("soil") == Approx((nx - 0.5) * dp + 0.3).epsilon(1e-14));
    CHECK(front("water") == Approx((nx - 0.5) * dp).epsilon(1e-14));
    CHECK(readDat(dir.root / "postProcessing/soil/0/soil.dat").header.at(0).find("solid particles") != std::string::npos);
    try {
        make("f { type surgeFront; direction (1 0); phase soil; }", dir.str());
        FAIL("an unknown phase was accepted");
    } catch (const InputError& e) {
        CHECK_THAT(e.what(), Catch::Matchers::Contains("unknown phase 'soil'") && Catch::Matchers::Contains("valid: liquid, solid") &&
                                 Catch::Matchers::Contains("controlDict"));
    }
}

TEST_CASE("freeSurfaceHeight gives the block height, nan outside the liquid", "[functionObjects]") {
    TempDir dir;
    Particles<2> p = block();
    addLiquid(p, Vec<2>(0.3, 0.5), Vec<2>(0, 0));  // a droplet above x = 0.3
    auto fos = make("h { type freeSurfaceHeight; positions (0.05 0.2 0.3 0.8); }\n"
                    "hClean { type freeSurfaceHeight; positions (0.3); axis x; up y; minNeighbours 3; }",
                    dir.str());
    for (auto& fo : fos) fo->execute(context(p), 0);
    const DatFile f = readDat(dir.root / "postProcessing/h/0/h.dat");
    CHECK(f.header.back() == "# time[s] h(x=0.05)[m] h(x=0.2)[m] h(x=0.3)[m] h(x=0.8)[m]");
    REQUIRE(f.rows.size() == 1);
    REQUIRE(f.rows[0].size() == 5);
    CHECK(f.rows[0][1] == Approx(H).margin(1e-12));
    CHECK(f.rows[0][2] == Approx(H).margin(1e-12));
    CHECK(f.rows[0][3] == Approx(0.5 + dp / 2).margin(1e-12));  // every particle counts by default
    CHECK(std::isnan(f.rows[0][4]));
    CHECK(readDat(dir.root / "postProcessing/hClean/0/hClean.dat").rows.at(0).at(1) == Approx(H).margin(1e-12));
}

TEST_CASE("particleCount counts phases, kinetic energy and mass", "[functionObjects]") {
    TempDir dir;
    Particles<2> p = block();
    p.wall.resize(7);
    auto fos = make("count { type particleCount; writeControl timeStep; writeInterval 10; }", dir.str(), "0.5");
    CHECK(fos[0]->due(0.6, 10, false));
    CHECK_FALSE(fos[0]->due(0.6, 11, false));
    fos[0]->execute(context(p), 0.5);
    const DatFile f = readDat(dir.root / "postProcessing/count/0.5/count.dat");
    CHECK(f.header.back() == "# time[s] nLiquid nSolid nWall kineticEnergy[J/m] liquidMass[kg/m]");
    REQUIRE(f.rows.size() == 1);
    const Real n = nx * ny, m = rho0 * dp * dp;
    CHECK(f.rows[0] == std::vector<double>{0.5, n, 0, 7, f.rows[0][4], f.rows[0][5]});
    CHECK(f.rows[0][4] == Approx(0.5 * m * n * (0.25 + 0.0625)).epsilon(1e-12));
    CHECK(f.rows[0][5] == Approx(m * n).epsilon(1e-12));
}

TEST_CASE("function object input errors name the file, line and valid choices", "[functionObjects]") {
    TempDir dir;
    SECTION("unknown type lists the valid ones") {
        const InputError e = errorOf([&] { make("bad { type probe; }", dir.str()); });
        CHECK(e.file() == "system/controlDict");
        CHECK(e.line() == 2);
        for (const auto& t : {"probes", "lineSample", "surgeFront", "freeSurfaceHeight", "particleCount",
                              "waterContent", "waterLevel", "waterExtent", "wallForces", "mixingIndex"})
            CHECK_THAT(e.what(), Contains(t));
        CHECK(functionObjectTypes().size() == 10);
    }
    SECTION("a probe location with the wrong number of components names its line") {
        const InputError e = errorOf([&] {
            make("p {\n type probes;\n fields (pressure);\n probeLocations\n (\n  (0 0)\n  (1 2 3)\n );\n}", dir.str());
        });
        CHECK(e.line() == 8);  // "functions {" is line 1, so "(1 2 3)" is line 8
        CHECK_THAT(e.what(), Contains("point 1") && Contains("expected 2 components"));
    }
    SECTION("vectors must have D components") {
        const InputError e = errorOf([&] { make("f { type surgeFront; direction (1 0 0); }", dir.str()); });
        CHECK_THAT(e.what(), Contains("system/controlDict:2") && Contains("direction") && Contains("2D"));
    }
    SECTION("a misspelt keyword is an error, not a silent default") {
        const InputError e = errorOf([&] { make("f { type surgeFront; direction (1 0);\n minNeighbors 2; }", dir.str()); });
        CHECK(e.line() == 3);
        CHECK_THAT(e.what(), Contains("did you mean 'minNeighbours'"));
    }
    SECTION("an unknown field fails at the first sample, at the fields line") {
        auto fos = make("p { type probes;\n fields (pressure porosity); probeLocations ((0.1 0.1)); }", dir.str());
        const Particles<2> p = block();
        const InputError e = errorOf([&] { fos[0]->execute(context(p), 0); });
        CHECK(e.line() == 3);
        CHECK_THAT(e.what(), Contains("no field 'porosity'") && Contains("pressure, density, velocity"));
    }
    SECTION("up must differ from axis") {
        const InputError e = errorOf([&] { make("h { type freeSurfaceHeight; positions (0); axis y; up y; }", dir.str()); });
        CHECK_THAT(e.what(), Contains("must differ from axis"));
    }
}

TEST_CASE("sphPostProcess runs the functions on the selected time folders", "[functionObjects][sphPostProcess]") {
    const fs::path exe = fs::path(SPH_BIN_DIR) / "sphPostProcess";
    if (!fs::exists(exe)) {
        WARN("sphPostProcess not built (make sphPostProcess); skipped");
        return;
    }
    TempDir dir;
    dir.write("system/controlDict",
              "application liquidSph;\nstartFrom startTime;\nstartTime 0;\nendTime 1;\ndeltaT 1e-4;\n"
              "writeControl adjustableRunTime;\nwriteInterval 0.1;\n"
              "functions\n{\n    front { type surgeFront; direction (1 0); }\n"
              "    gauge { type probes; fields (pressure); probeLocations ((0.2 0.1)); }\n}\n");
    dir.write("system/sphSchemes", "kernel WendlandC2;\nsmoothingLength 1.3;\n");
    dir.write("constant/g", "dimensions [0 1 -2 0 0 0 0];\nvalue (0 -9.81 0);\n");
    dir.write("constant/liquidProperties", "rho0 1000;\nc0 20;\n");
    for (const std::string t : {"0", "0.1", "0.2"}) {
        Particles<2> p = block();
        for (auto& x : p.liquid.x) x.x() += std::stod(t);  // the block slides: front at 0.395 + t
        fs::create_directories(dir.root / t);
        writeParticleFile<2>((dir.root / t / "liquid").string(), p.liquid, dp, false);
    }
    const std::string log = (dir.root / "log").string();
    auto run = [&](const std::string& opts) {
        return std::system(("\"" + exe.string() + "\" -case \"" + dir.str() + "\" " + opts + " > \"" + log + "\" 2>&1").c_str());
    };
    REQUIRE(run("") == 0);
    const DatFile all = readDat(dir.root / "postProcessing/front/0/front.dat");
    REQUIRE(all.rows.size() == 3);
    for (int k = 0; k < 3; ++k) {
        CHECK(all.rows[k][0] == Approx(0.1 * k));
        CHECK(all.rows[k][1] == Approx(0.1 * k + (nx - 0.5) * dp).epsilon(1e-12));
    }
    CHECK(readDat(dir.root / "postProcessing/gauge/0/gauge.dat").rows.size() == 3);

    REQUIRE(run("-time 0.1: -func gauge") == 0);
    CHECK(readDat(dir.root / "postProcessing/gauge/0.1/gauge.dat").rows.size() == 2);
    CHECK_FALSE(fs::exists(dir.root / "postProcessing/front/0.1"));
    std::ifstream in(log);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    CHECK_THAT(text, Contains("Time = 0.1\n") && Contains("Time = 0.2\n") && Contains("End"));
    CHECK_THAT(text, !Contains("Time = 0\n"));

    CHECK(run("-time :0.05") == 0);
    CHECK(readDat(dir.root / "postProcessing/front/0/front.dat").rows.size() == 1);
    CHECK(run("-time 0.3") != 0);          // no such time: an error listing the available ones
    CHECK(run("-time 0.1:0.2:0.3") != 0);  // malformed range
    CHECK(run("-func nothing") != 0);
}
