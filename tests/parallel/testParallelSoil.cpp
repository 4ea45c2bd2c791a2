// soilWaterSph -parallel with a fixed skeleton under mpirun (issue 17): a
// water column collapsing over and into a porous bed, decomposed into 1
// subdomain, is the serial run bit for bit; into 2 and 4 it loses and
// duplicates no liquid, soil or wall particle and agrees with the serial run
// (front within 0.5 %, every pressure within 0.1 % of rho0 g H); absorption
// with suction (the waterAbsorption tutorial) keeps its front and its water
// content; a restart equals the uninterrupted run byte for byte; a case
// without soil runs as liquidSph -parallel does; and what has no parallel
// path yet (water in a moving soil) stops clearly; the falling head with its
// outflow buffer keeps the serial run's level history and outflow.
#ifdef SPH_MPIEXEC
#include "ParallelFixture.hpp"

#include <catch2/catch.hpp>

#include <regex>
#include <set>
#include <sstream>

using namespace sph;
using namespace sph::test;
using Catch::Matchers::Contains;

namespace {

constexpr Real rho0 = 1000, gAcc = 9.81, columnHeight = 0.2;

// A tank 0.4 m wide with a porous bed 0.05 m deep (n 0.4, K 1e-2 m/s) and a
// water column 0.1 m wide, 0.2 m high at its left (the bed under it saturated).
// Without soil: the water alone in the same tank, with the liquid's own schemes.
void makeBedCase(const TempDir& c, const ControlDict& cd, bool withSoil = true) {
    c.write("system/controlDict", cd.text());
    c.write("system/sphSchemes", header("sphSchemes") +
                                     "kernel WendlandC2;\nsmoothingLength 1.5;\ndensityMethod continuity;\n"
                                     "densityDiffusion { type Fourtakas; delta 0.1; }\nviscosity { type laminarArtificial; alpha 0.02; }\n" +
                                     (withSoil ? "pressureGradient volume;\nreorderInterval 20;\n" : ""));
    c.write("system/fillDict", header("fillDict") +
                                   "dimension 2;\ndp 0.005;\nregions\n{\n"
                                   "    tank { shape box; min (0 0); max (0.4 0.3); phase wall; mode wallLayers; open (ymax); }\n" +
                                   (withSoil ? "    soil { shape box; min (0 0); max (0.4 0.05); phase solid; mode fill; porosity 0.4; "
                                               "soilDensity 2650; hydraulicConductivity 1e-2; }\n"
                                             : "") +
                                   "    water { shape box; min (0 0); max (0.1 0.2); phase liquid; mode fill; hydrostatic yes; }\n}\n");
    c.write("constant/liquidProperties", liquidProperties(rho0, 1e-3, 20));
    c.write("constant/g", gravity(0, -gAcc));
    c.write("constant/soilProperties", header("soilProperties") + "model improved;\nadaptiveSmoothing yes;\n");
    c.write("constant/domain", header("domain") + "min (-0.05 -0.05);\nmax (0.45 0.4);\n");
    requireOk(shell(c.path(), "'" SPH_BIN_DIR "/sphFill'", "log.sphFill"), "sphFill");
}

Real front(const ParticleSet<2>& L) {
    Real f = 0;
    for (const auto& x : L.x) f = std::max(f, x.x());
    return f;
}

}  // namespace

TEST_CASE("parallel soil: water over a porous bed, 1 subdomain is the serial run, 2 and 4 keep every particle, its front and pressure",
          "[parallel][mpi][soil]") {
    ControlDict cd;
    cd.application = "soilWaterSph";
    cd.endTime = 0.2;
    cd.writeInterval = 0.1;
    cd.writeFormat = "binary";
    TempDir serial("par-bed");
    makeBedCase(serial, cd);
    requireOk(runSoilWaterSph(serial.path(), false), "serial run");
    Particles<2> ref;
    readTimeFolder<2>((serial / "0.2").string(), ref);
    const ParticleSet<2> refL = liquidAt(serial, "0.2");
    const Real refFront = front(refL);
    REQUIRE(refFront > 2.5 * 0.1);  // the column has run out over the bed, across the cuts

    for (int n : {1, 2, 4}) {
        DYNAMIC_SECTION(n << " subdomains") {
            TempDir c("par-bed-" + std::to_string(n));
            copyCase(serial, c);
            runDecomposed(c, n, "soilWaterSph");
            const ParticleSet<2> L = liquidAt(c, "0.2");
            REQUIRE(L.id == refL.id);  // none lost, none duplicated
            // The master keeps the soil near its box only (on 1 process: all of it).
            std::smatch kept;
            const std::string log = c.read("log.soilWaterSph");
            REQUIRE(std::regex_search(log, kept, std::regex("soil kept (\\d+) of (\\d+)")));
            CHECK(std::stoul(kept[2]) == ref.solid.size());
            if (n == 1) CHECK(std::stoul(kept[1]) == ref.solid.size());
            else CHECK(std::stoul(kept[1]) < ref.solid.size());
            Particles<2> all;
            readTimeFolder<2>((c / "0.2").string(), all);
            CHECK(all.solid.size() == ref.solid.size());
            CHECK(std::set<Label>(all.solid.id.begin(), all.solid.id.end()).size() == all.solid.size());
            CHECK(all.wall.size() == ref.wall.size());
            CHECK(std::set<Label>(all.wall.id.begin(), all.wall.id.end()).size() == all.wall.size());
            if (n == 1) {
                CHECK(L.x == refL.x);
                CHECK(L.v == refL.v);
                CHECK(L.rho == refL.rho);
            } else {
                CHECK(front(L) == Approx(refFront).epsilon(0.005));
                Real dx = 0, dpMax = 0;
                for (std::size_t k = 0; k < L.size(); ++k) {
                    dx = std::max(dx, (L.x[k] - refL.x[k]).norm());
                    dpMax = std::max(dpMax, std::abs(L.p[k] - refL.p[k]));
                }
                CHECK(dpMax < 1e-3 * rho0 * gAcc * columnHeight);
                CHECK(dx < 1e-6);  // measured: 4e-11 m (the sums' order differs across the cuts)
            }
        }
    }
}

TEST_CASE("parallel soil: the falling head with its outflow buffer, 1 subdomain is the serial run, 2 and 4 keep its level and outflow",
          "[parallel][mpi][soil]") {
    // The fallingHead tutorial (n 0.4, K 1e-2 m/s, the buffer 0.02 m below the
    // outlet), 0.3 s of it; the cuts run across the column, one through the
    // sample on 4 processes, within the reach of the buffer's mirror points.
    TempDir serial("par-head");
    for (const char* sub : {"system", "constant"})
        fs::copy(fs::path(SPH_SOURCE_DIR) / "tutorials/soilWaterSph/fallingHead" / sub, serial.path() / sub, fs::copy_options::recursive);
    const std::string set = "'" SPH_BIN_DIR "/sphDictionary' ";
    requireOk(shell(serial.path(), set + "system/controlDict -entry endTime -set 0.3 && " + set +
                                       "system/controlDict -entry writeInterval -set 0.3 && '" SPH_BIN_DIR "/sphFill'",
                    "log.fill"),
              "setting up the falling head");
    requireOk(runSoilWaterSph(serial.path(), false), "serial run");
    const auto ref = rows(serial.read("postProcessing/standpipe/0/standpipe.dat"));
    REQUIRE(ref.size() == 61);
    REQUIRE(ref.front()[1] - ref.back()[1] > 0.005);  // the head falls
    const std::string outflow = "outflow     36;";      // particles let out at the outlet, as the serial run's time file says
    REQUIRE(serial.read("0.3/time").find(outflow) != std::string::npos);
    for (int n : {1, 2, 4}) {
        DYNAMIC_SECTION(n << " subdomains") {
            TempDir c("par-head-" + std::to_string(n));
            copyCase(serial, c);
            runDecomposed(c, n, "soilWaterSph", "rebalance 0.1;\n");
            CHECK(c.read("processor0/0.3/time").find(outflow) != std::string::npos);
            const auto level = rows(c.read("postProcessing/standpipe/0/standpipe.dat"));
            REQUIRE(level.size() == ref.size());
            for (std::size_t k = 0; k < ref.size(); ++k) CHECK(std::abs(level[k][1] - ref[k][1]) < 1e-9);  // measured 1.2e-15 m
            if (n == 1) CHECK(liquidAt(c, "0.3").x == liquidAt(serial, "0.3").x);
            else CHECK(c.read("log.soilWaterSph").find("Rebalanced") != std::string::npos);
        }
    }
}

TEST_CASE("parallel soil: absorption with suction on 2 subdomains keeps the serial front and water content", "[parallel][mpi][soil]") {
    // The waterAbsorption tutorial (phase permeability, Hazen suction), 0.4 s of it; its column is cut across.
    TempDir serial("par-absorb"), c("par-absorb-2");
    for (const TempDir* d : {&serial, &c}) {
        for (const char* sub : {"system", "constant"})
            fs::copy(fs::path(SPH_SOURCE_DIR) / "tutorials/soilWaterSph/waterAbsorption" / sub, d->path() / sub, fs::copy_options::recursive);
        const std::string set = "'" SPH_BIN_DIR "/sphDictionary' ";
        requireOk(shell(d->path(), set + "system/controlDict -entry endTime -set 0.4 && " + set +
                                       "system/controlDict -entry writeInterval -set 0.4 && " + set +
                                       "constant/soilProperties -entry permeability/type -set vanGenuchtenMualem && " + set +
                                       "constant/soilProperties -entry suction/type -set Hazen && '" SPH_BIN_DIR "/sphFill'",
                        "log.fill"),
                  "setting up the absorption");
    }
    requireOk(runSoilWaterSph(serial.path(), false), "serial run");
    runDecomposed(c, 2, "soilWaterSph");
    CHECK(liquidAt(c, "0.4").id == liquidAt(serial, "0.4").id);
    // waterExtent (upper and lower end of the water) and the sand's water content at every record.
    for (const char* fo : {"postProcessing/tube/0/tube.dat", "postProcessing/sandWater/0/sandWater.dat"}) {
        INFO(fo);
        const auto a = rows(serial.read(fo)), b = rows(c.read(fo));
        REQUIRE(a.size() == b.size());
        REQUIRE(a.size() >= 8);
        for (std::size_t r = 0; r < a.size(); ++r) {
            REQUIRE(a[r].size() == b[r].size());
            // A record is the first step past its time, and the steps differ by round-off across the cut (dt ~ 4e-5 s).
            CHECK(b[r][0] == Approx(a[r][0]).margin(1e-4));
            for (std::size_t k = 1; k < a[r].size(); ++k) CHECK(b[r][k] == Approx(a[r][k]).epsilon(0.005));
        }
    }
    const auto last = rows(serial.read("postProcessing/tube/0/tube.dat")).back();
    CHECK(last[1] - last[2] > 0.0005);  // the water has entered the sand: a real test of the suction across the cut
}

TEST_CASE("parallel soil restart: stopped and restarted equals the uninterrupted run byte for byte", "[parallel][mpi][soil]") {
    ControlDict cd;
    cd.application = "soilWaterSph";
    cd.endTime = 0.2;
    cd.writeInterval = 0.05;
    cd.writeFormat = "binary";
    TempDir full("par-bed-full"), split("par-bed-split");
    makeBedCase(full, cd);
    copyCase(full, split);
    // A small rebalance threshold: the runs re-decompose as the column spreads.
    for (const TempDir* d : {&full, &split}) {
        decomposeInto(*d, 2, "rebalance 0.05;\n");
        requireOk(shell(d->path(), "'" SPH_BIN_DIR "/decomposeCase'", "log.decomposeCase"), "decomposeCase");
    }
    const RunResult straight = mpirun(full.path(), 2, "log.full", "soilWaterSph");
    requireOk(straight, "uninterrupted run");
    CHECK_THAT(straight.output, Contains("Rebalanced"));
    cd.endTime = 0.1;
    split.write("system/controlDict", cd.text());
    requireOk(mpirun(split.path(), 2, "log.first", "soilWaterSph"), "run to the midpoint");
    cd.endTime = 0.2;
    split.write("system/controlDict", cd.text());
    const RunResult second = mpirun(split.path(), 2, "log.second", "soilWaterSph");
    requireOk(second, "restart");
    CHECK_THAT(second.output, Contains("(restart)"));
    for (const char* t : {"0.1", "0.15", "0.2"})
        for (int q = 0; q < 2; ++q)
            for (const char* f : {"liquid", "solid", "wall", "time", "decomposition"}) {
                const std::string rel = "processor" + std::to_string(q) + "/" + t + "/" + f;
                INFO(rel);
                CHECK(full.read(rel) == split.read(rel));
            }
}

TEST_CASE("parallel soilWaterSph without soil runs the liquid model: the processor folders of liquidSph -parallel, byte for byte",
          "[parallel][mpi][soil]") {
    ControlDict cd;
    cd.endTime = 0.2;
    cd.writeInterval = 0.1;
    cd.writeFormat = "binary";
    TempDir liquid("par-nosoil-liquidSph"), soil("par-nosoil-soilWaterSph");
    makeBedCase(liquid, cd, false);
    REQUIRE(!fs::exists(liquid / "0" / "solid"));
    copyCase(liquid, soil);
    for (const TempDir* d : {&liquid, &soil}) {
        decomposeInto(*d, 2);
        requireOk(shell(d->path(), "'" SPH_BIN_DIR "/decomposeCase'", "log.decomposeCase"), "decomposeCase");
    }
    requireOk(mpirun(liquid.path(), 2, "log.liquidSph"), "liquidSph -parallel");
    const RunResult run = mpirun(soil.path(), 2, "log.soilWaterSph", "soilWaterSph");
    requireOk(run, "soilWaterSph -parallel");
    CHECK_THAT(run.output, Contains("No solid particles: running the liquid model"));
    for (const char* t : {"0.1", "0.2"})
        for (int q = 0; q < 2; ++q)
            for (const char* f : {"liquid", "wall", "decomposition"}) {
                const std::string rel = "processor" + std::to_string(q) + "/" + t + "/" + f;
                INFO(rel);
                CHECK(liquid.read(rel) == soil.read(rel));
            }
}

TEST_CASE("parallel soil input: water in a moving soil stops with a clear error, nothing written", "[parallel][mpi][soil][input]") {
    ControlDict cd;
    cd.application = "soilWaterSph";
    cd.endTime = 0.01;
    TempDir c("par-soil-input");
    makeBedCase(c, cd);
    decomposeInto(c, 2);
    requireOk(shell(c.path(), "'" SPH_BIN_DIR "/decomposeCase'", "log.decomposeCase"), "decomposeCase");
    c.write("constant/soilProperties", header("soilProperties") +
                                           "model improved;\nadaptiveSmoothing yes;\nskeleton elastoplastic;\n"
                                           "constitutiveLaw { type DruckerPrager; E 1e6; nu 0.3; phi 30; c 0; }\n");
    const RunResult moving = mpirun(c.path(), 2, "log.a", "soilWaterSph");
    CHECK(moving.exitCode != 0);
    CHECK_THAT(moving.output, Contains("soilProperties:4") && Contains("water in a moving soil") && Contains("does not run in parallel yet"));
    CHECK(timeFolderNames(c / "processor0") == std::vector<std::string>{"0"});  // nothing written
}
#endif
