// liquidSph -parallel under mpirun (issue 17): a case decomposed into 1
// subdomain is the serial run bit for bit; 2 and 4 subdomains lose and
// duplicate no particle and agree with the serial run (the dam-break front
// within 0.5 %, the hydrostatic pressure within 0.1 % of rho0 g H); a
// parallel restart equals the uninterrupted parallel run byte for byte; and
// bad parallel input stops with one clear message.
#ifdef SPH_MPIEXEC
#include "ParallelFixture.hpp"

#include <catch2/catch.hpp>

#include <set>

using namespace sph;
using namespace sph::test;
using Catch::Matchers::Contains;

namespace {

constexpr Real dp = 0.01, rho0 = 1000, c0 = 20, gAcc = 9.81;

const char* const schemes =
    "FoamFile { version 2.0; format ascii; class dictionary; object sphSchemes; }\n"
    "kernel WendlandC2;\nsmoothingLength 1.5;\ndensityMethod continuity;\n"
    "densityDiffusion { type Fourtakas; delta 0.1; }\nviscosity { type laminarArtificial; alpha 0.02; }\nreorderInterval 20;\n";

// A column of nx x ny water at the left of a tank nTank wide (a dam break when
// nTank > nx, a still tank when nTank == nx), started hydrostatic.
void makeCase(const TempDir& c, const ControlDict& cd, int nx, int ny, int nTank) {
    TankCase t;
    t.dp = dp, t.rho0 = rho0, t.c0 = c0, t.g = gAcc;
    t.nx = nx, t.ny = ny, t.nTank = nTank, t.nyWall = ny + 6, t.binary = true;
    writeTankCase(c, cd, schemes, t);
}

Real front(const ParticleSet<2>& L) {
    Real f = 0;
    for (const auto& x : L.x) f = std::max(f, x.x());
    return f;
}

}  // namespace

TEST_CASE("parallel dam break: 1 subdomain is the serial run, 2 and 4 keep every particle and its front", "[parallel][mpi]") {
    ControlDict cd;
    cd.endTime = 0.2;
    cd.writeInterval = 0.1;
    cd.writeFormat = "binary";
    cd.extra = "functions { front { type surgeFront; direction (1 0); origin (0 0); writeControl runTime; writeInterval 0.01; } }\n";
    TempDir serial("par-serial");
    makeCase(serial, cd, 20, 20, 60);
    requireOk(runLiquidSph(serial.path()), "serial run");
    const ParticleSet<2> ref = liquidAt(serial, "0.2");
    const Real refFront = front(ref);
    REQUIRE(refFront > 2 * 20 * dp);  // the column has collapsed: a real test of the halo

    for (int n : {1, 2, 4}) {
        DYNAMIC_SECTION(n << " subdomains") {
            TempDir c("par-" + std::to_string(n));
            copyCase(serial, c);
            decomposeInto(c, n);
            requireOk(shell(c.path(), "'" SPH_BIN_DIR "/decomposeCase'", "log.decomposeCase"), "decomposeCase");
            for (int q = 0; q < n; ++q) REQUIRE(fs::exists(c / ("processor" + std::to_string(q)) / "0" / "liquid"));
            const RunResult run = mpirun(c.path(), n, "log.liquidSph");
            requireOk(run, "parallel run");
            CHECK_THAT(run.output, Contains(std::to_string(n) + " processes (MPI)"));
            requireOk(shell(c.path(), "'" SPH_BIN_DIR "/reconstructCase'", "log.reconstructCase"), "reconstructCase");
            const ParticleSet<2> L = liquidAt(c, "0.2");
            REQUIRE(L.size() == ref.size());
            REQUIRE(L.id == ref.id);  // none lost, none duplicated
            Particles<2> all;
            readTimeFolder<2>((c / "0.2").string(), all);
            CHECK(std::set<Label>(all.wall.id.begin(), all.wall.id.end()).size() == all.wall.size());
            CHECK(all.wall.size() == 2 * 3 * 26 + 3 * 66);
            if (n == 1) {
                CHECK(L.x == ref.x);
                CHECK(L.v == ref.v);
                CHECK(L.rho == ref.rho);
                CHECK(c.read("postProcessing/front/0/front.dat") == serial.read("postProcessing/front/0/front.dat"));
            } else {
                CHECK(front(L) == Approx(refFront).epsilon(0.005));
                // The master's function object sees the whole run: the same front at every sample.
                std::istringstream a(serial.read("postProcessing/front/0/front.dat")), b(c.read("postProcessing/front/0/front.dat"));
                std::string la, lb;
                int rows = 0;
                while (std::getline(a, la) && std::getline(b, lb)) {
                    if (la[0] == '#') continue;
                    double ta, fa, tb, fb;
                    std::istringstream(la) >> ta >> fa;
                    std::istringstream(lb) >> tb >> fb;
                    CHECK(tb == Approx(ta).margin(1e-12));
                    CHECK(fb == Approx(fa).epsilon(0.005));
                    ++rows;
                }
                CHECK(rows == 21);
            }
        }
    }
}

TEST_CASE("parallel hydrostatic tank: the pressure of 2 and 4 subdomains within 0.1 % of rho0 g H of the serial run", "[parallel][mpi]") {
    ControlDict cd;
    cd.endTime = 0.3;
    cd.writeInterval = 0.3;
    TempDir serial("par-tank");
    makeCase(serial, cd, 30, 30, 30);
    requireOk(runLiquidSph(serial.path()), "serial run");
    const ParticleSet<2> ref = liquidAt(serial, "0.3");
    for (int n : {2, 4}) {
        DYNAMIC_SECTION(n << " subdomains") {
            TempDir c("par-tank-" + std::to_string(n));
            copyCase(serial, c);
            decomposeInto(c, n);
            requireOk(shell(c.path(), "'" SPH_BIN_DIR "/decomposeCase'", "log.decomposeCase"), "decomposeCase");
            requireOk(mpirun(c.path(), n, "log.liquidSph"), "parallel run");
            requireOk(shell(c.path(), "'" SPH_BIN_DIR "/reconstructCase' -latestTime", "log.reconstructCase"), "reconstructCase");
            const ParticleSet<2> L = liquidAt(c, "0.3");
            REQUIRE(L.id == ref.id);
            Real worst = 0;
            for (std::size_t k = 0; k < L.size(); ++k) worst = std::max(worst, std::abs(L.p[k] - ref.p[k]));
            CHECK(worst < 1e-3 * rho0 * gAcc * 30 * dp);
        }
    }
}

TEST_CASE("parallel stirred tank: a turning paddle's loads and the liquid as in the serial run", "[parallel][mpi]") {
    // The stirredTank tutorial (a paddle turning in a closed tank, wallForces and mixingIndex), 0.2 s of it.
    TempDir serial("par-stirred"), c("par-stirred-4");
    for (const TempDir* d : {&serial, &c}) {
        for (const char* sub : {"system", "constant"})
            fs::copy(fs::path(SPH_SOURCE_DIR) / "tutorials/liquidSph/stirredTank" / sub, d->path() / sub, fs::copy_options::recursive);
        requireOk(shell(d->path(), "'" SPH_BIN_DIR "/sphDictionary' system/controlDict -entry endTime -set 0.2 && '" SPH_BIN_DIR
                                   "/sphDictionary' system/controlDict -entry writeInterval -set 0.2 && '" SPH_BIN_DIR "/sphFill'",
                        "log.fill"),
                  "setting up the stirred tank");
    }
    requireOk(runLiquidSph(serial.path()), "serial run");
    decomposeInto(c, 4);
    requireOk(shell(c.path(), "'" SPH_BIN_DIR "/decomposeCase'", "log.decomposeCase"), "decomposeCase");
    requireOk(mpirun(c.path(), 4, "log.liquidSph"), "parallel run");
    requireOk(shell(c.path(), "'" SPH_BIN_DIR "/reconstructCase' -latestTime", "log.reconstructCase"), "reconstructCase");
    const ParticleSet<2> ref = liquidAt(serial, "0.2"), L = liquidAt(c, "0.2");
    REQUIRE(L.id == ref.id);
    Real worst = 0;
    for (std::size_t k = 0; k < L.size(); ++k) worst = std::max(worst, (L.x[k] - ref.x[k]).norm());
    CHECK(worst < 1e-9);
    // The paddle's torque and power (the last row of wallForces) summed over the processes.
    auto lastRow = [](const std::string& text) {
        std::istringstream in(text);
        std::string line, last;
        while (std::getline(in, line)) if (!line.empty() && line[0] != '#') last = line;
        std::istringstream row(last);
        std::vector<double> v;
        for (double x; row >> x;) v.push_back(x);
        return v;
    };
    const auto a = lastRow(serial.read("postProcessing/loads/0/loads.dat")), b = lastRow(c.read("postProcessing/loads/0/loads.dat"));
    REQUIRE(a.size() == b.size());
    REQUIRE(a.size() > 4);
    Real scale = 0;
    for (double x : a) scale = std::max(scale, std::abs(x));
    for (std::size_t k = 0; k < a.size(); ++k) CHECK(std::abs(a[k] - b[k]) < 1e-6 * scale);
}

TEST_CASE("parallel restart: stopped and restarted equals the uninterrupted run byte for byte", "[parallel][mpi]") {
    ControlDict cd;
    cd.endTime = 0.2;
    cd.writeInterval = 0.05;
    cd.writeFormat = "binary";
    TempDir full("par-full"), split("par-split");
    makeCase(full, cd, 20, 20, 60);
    // A small rebalance threshold: the runs re-decompose as the column spreads.
    decomposeInto(full, 2, "rebalance 0.05;\n");
    copyCase(full, split);
    requireOk(shell(full.path(), "'" SPH_BIN_DIR "/decomposeCase'", "log.decomposeCase"), "decomposeCase");
    requireOk(shell(split.path(), "'" SPH_BIN_DIR "/decomposeCase'", "log.decomposeCase"), "decomposeCase");
    const RunResult straight = mpirun(full.path(), 2, "log.full");
    requireOk(straight, "uninterrupted run");
    CHECK_THAT(straight.output, Contains("Rebalanced"));
    cd.endTime = 0.1;
    split.write("system/controlDict", cd.text());
    requireOk(mpirun(split.path(), 2, "log.first"), "run to the midpoint");
    cd.endTime = 0.2;
    split.write("system/controlDict", cd.text());
    const RunResult second = mpirun(split.path(), 2, "log.second");
    requireOk(second, "restart");
    CHECK_THAT(second.output, Contains("(restart)"));
    for (const char* t : {"0.1", "0.15", "0.2"})
        for (int q = 0; q < 2; ++q)
            for (const char* f : {"liquid", "wall", "time", "decomposition"}) {
                const std::string rel = "processor" + std::to_string(q) + "/" + t + "/" + f;
                INFO(rel);
                CHECK(full.read(rel) == split.read(rel));
            }
}

TEST_CASE("parallel input: clear errors for a wrong process count, a case not decomposed, a solver without -parallel", "[parallel][mpi][input]") {
    ControlDict cd;
    cd.endTime = 0.01;
    TempDir c("par-input");
    makeCase(c, cd, 10, 10, 10);
    decomposeInto(c, 2);
    const RunResult notDecomposed = mpirun(c.path(), 2, "log.a");
    CHECK(notDecomposed.exitCode != 0);
    CHECK_THAT(notDecomposed.output, Contains("decompose the case first"));
    requireOk(shell(c.path(), "'" SPH_BIN_DIR "/decomposeCase'", "log.decomposeCase"), "decomposeCase");
    const RunResult again = shell(c.path(), "'" SPH_BIN_DIR "/decomposeCase'", "log.again");
    CHECK(again.exitCode != 0);
    CHECK_THAT(again.output, Contains("already decomposed") && Contains("-force"));
    const RunResult wrongCount = mpirun(c.path(), 3, "log.b");
    CHECK(wrongCount.exitCode != 0);
    CHECK_THAT(wrongCount.output, Contains("decomposed into 2 processor folders, mpirun started 3 processes"));
    const RunResult seepage = mpirun(c.path(), 2, "log.c", "seepageSph");
    CHECK(seepage.exitCode != 0);
    CHECK_THAT(seepage.output, Contains("only liquidSph and soilWaterSph (a fixed skeleton) run in parallel"));
    CHECK(timeFolderNames(c / "processor0") == std::vector<std::string>{"0"});  // nothing written
}
#endif
