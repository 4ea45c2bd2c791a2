// Restart: a dam break run straight to endTime and the same case stopped at the
// midpoint and restarted (startFrom latestTime) must give byte-identical time
// folders, in ascii and in binary. The solver must also refuse to overwrite
// later time folders, and a controlDict typo must stop it with file:line
// before anything is written.
#include "CaseFixture.hpp"

#include <catch2/catch.hpp>

#include <regex>

using namespace sph;
using namespace sph::test;
using Catch::Matchers::Contains;

namespace {

constexpr Real dp = 0.01, rho0 = 1000, c0 = 20, gAcc = 9.81;
constexpr int colN = 20;              // 0.2 m x 0.2 m water column
constexpr int tankN = 50, wallN = 30;  // 0.5 m wide tank, walls 0.3 m high

const char* const schemes =
    "FoamFile { version 2.0; format ascii; class dictionary; object sphSchemes; }\n"
    "kernel WendlandC2;\n"
    "smoothingLength 1.5;\n"
    "densityMethod continuity;\n"
    "densityDiffusion { type Fourtakas; delta 0.1; }\n"
    "viscosity { type laminarArtificial; alpha 0.02; }\n"
    "reorderInterval 20;\n";

// A collapsing water column at the left wall of a tank.
void makeDamBreak(const TempDir& c, const ControlDict& cd) {
    TankCase t;
    t.dp = dp, t.rho0 = rho0, t.c0 = c0, t.g = gAcc;
    t.nx = t.ny = colN, t.nTank = tankN, t.nyWall = wallN;
    writeTankCase(c, cd, schemes, t);
}

ControlDict damBreakControl(const std::string& format, double endTime) {
    ControlDict cd;
    cd.endTime = endTime;
    cd.writeInterval = 0.025;
    cd.writeFormat = format;
    cd.deltaT = 1e-4;
    cd.maxCo = 0.25;
    return cd;
}

void requireRun(const RunResult& r, const std::string& what) {
    INFO(what << " log:\n" << r.output);
    REQUIRE(r.exitCode == 0);
    REQUIRE_THAT(r.output, Contains("\nEnd\n"));
}

// Compares every file of a time folder byte for byte.
void requireSameFolder(const TempDir& a, const TempDir& b, const std::string& folder) {
    for (const char* f : {"liquid", "wall", "time"}) {
        INFO("time folder " << folder << ", file " << f);
        REQUIRE(fs::exists(a / folder / f));
        REQUIRE(fs::exists(b / folder / f));
        const std::string x = readBytes(a / folder / f), y = readBytes(b / folder / f);
        if (x != y) {
            // Say where they first differ, which helps to tell a state from a bookkeeping difference.
            std::size_t k = 0;
            while (k < x.size() && k < y.size() && x[k] == y[k]) ++k;
            const std::size_t line = std::count(x.begin(), x.begin() + std::ptrdiff_t(k), '\n') + 1;
            FAIL("files differ from byte " << k << " (line " << line << ") of " << x.size() << " / " << y.size());
        }
    }
}

std::vector<std::pair<std::string, double>> seriesEntries(const std::string& text) {
    std::vector<std::pair<std::string, double>> out;
    const std::regex e(R"re(\{\s*"name"\s*:\s*"([^"]*)"\s*,\s*"time"\s*:\s*([^\s}]+)\s*\})re");
    for (auto it = std::sregex_iterator(text.begin(), text.end(), e); it != std::sregex_iterator(); ++it)
        out.emplace_back((*it)[1].str(), std::stod((*it)[2].str()));
    return out;
}

// Snapshot of what a run must not touch: time folders and VTK (logs excluded).
std::vector<std::pair<std::string, std::string>> results(const TempDir& c) {
    auto all = snapshot(c.path());
    std::vector<std::pair<std::string, std::string>> out;
    for (auto& e : all)
        if (e.first.rfind("log", 0) != 0 && e.first.rfind("system", 0) != 0) out.push_back(std::move(e));
    return out;
}

}  // namespace

TEST_CASE("restart reproduces an uninterrupted run byte for byte", "[restart]") {
    for (const std::string format : {"ascii", "binary"}) {
        DYNAMIC_SECTION("writeFormat " << format) {
            TempDir full("restart-full"), split("restart-split");
            makeDamBreak(full, damBreakControl(format, 0.05));
            makeDamBreak(split, damBreakControl(format, 0.025));

            requireRun(runLiquidSph(full.path(), "log.full"), "uninterrupted run");
            REQUIRE(timeFolderNames(full.path()) == std::vector<std::string>{"0", "0.025", "0.05"});

            requireRun(runLiquidSph(split.path(), "log.first"), "run to the midpoint");
            REQUIRE(timeFolderNames(split.path()) == std::vector<std::string>{"0", "0.025"});
            requireSameFolder(full, split, "0.025");

            split.write("system/controlDict", damBreakControl(format, 0.05).text());
            const RunResult second = runLiquidSph(split.path(), "log.second");
            requireRun(second, "restarted run");
            CHECK_THAT(second.output, Contains("Starting from time 0.025 (restart)"));
            REQUIRE(timeFolderNames(split.path()) == std::vector<std::string>{"0", "0.025", "0.05"});
            requireSameFolder(full, split, "0.05");

            // The run did something: the column is collapsing, and the format is the one asked for.
            Particles<2> a, b;
            readTimeFolder<2>((full / "0.025").string(), a);
            readTimeFolder<2>((full / "0.05").string(), b);
            REQUIRE(a.liquid.size() == std::size_t(colN * colN));
            REQUIRE(b.liquid.size() == a.liquid.size());
            Real vmax = 0;
            for (const auto& v : b.liquid.v) vmax = std::max(vmax, v.norm());
            CHECK(vmax > 0.2);
            CHECK(readParticleHeader((full / "0.05" / "liquid").string()).format == format);

            // The restarted VTK series continues the first leg's numbering.
            const std::string caseName = split.path().filename().string();
            const auto e = seriesEntries(split.read("VTK/" + caseName + ".vtk.series"));
            REQUIRE(e.size() == 3);
            for (int k = 0; k < 3; ++k) {
                CHECK(e[k].first == caseName + "_" + std::to_string(k) + ".vtk");
                CHECK(e[k].second == Approx(0.025 * k).margin(1e-12));
                CHECK(fs::exists(split / ("VTK/" + e[k].first)));
            }
        }
    }
}

TEST_CASE("restart: the result does not depend on the thread count", "[restart]") {
    TempDir one("threads-1"), two("threads-2");
    makeDamBreak(one, damBreakControl("ascii", 0.025));
    makeDamBreak(two, damBreakControl("ascii", 0.025));
    requireRun(runLiquidSph(one.path(), "log", "OMP_NUM_THREADS=1"), "1 thread");
    requireRun(runLiquidSph(two.path(), "log", "OMP_NUM_THREADS=2"), "2 threads");
    CHECK_THAT(readBytes(one / "log"), Contains("Threads: 1"));
    CHECK_THAT(readBytes(two / "log"), Contains("Threads: 2"));
    requireSameFolder(one, two, "0.025");
}

// The Verlet skin only changes how often the list is built: neighbours are
// summed in index order, and the pairs beyond the support add exact zeros.
TEST_CASE("restart: the neighbour-list skin does not change the result", "[restart]") {
    TempDir rebuilt("skin-0"), kept("skin-0.15");
    makeDamBreak(rebuilt, damBreakControl("ascii", 0.025));
    makeDamBreak(kept, damBreakControl("ascii", 0.025));
    rebuilt.write("system/sphSchemes", std::string(schemes) + "neighbourSkin 0;\n");
    kept.write("system/sphSchemes", std::string(schemes) + "neighbourSkin 0.15;\n");
    requireRun(runLiquidSph(rebuilt.path(), "log"), "skin 0");
    requireRun(runLiquidSph(kept.path(), "log"), "skin 0.15");
    requireSameFolder(rebuilt, kept, "0.025");
    auto builds = [](const std::string& log) {
        std::smatch m;
        REQUIRE(std::regex_search(log, m, std::regex(R"(Steps (\d+),[^\n]*\nNeighbour list: (\d+) builds)")));
        return std::make_pair(std::stol(m[1]), std::stol(m[2]));
    };
    const auto [steps0, builds0] = builds(readBytes(rebuilt / "log"));
    const auto [steps1, builds1] = builds(readBytes(kept / "log"));
    CHECK(steps0 == steps1);
    CHECK(builds0 >= steps0);          // skin 0: every step, plus the start
    CHECK(builds1 * 3 < steps1);       // a 0.15 skin keeps the list for several steps
    // The reordering every 20 steps renumbers the particles (both runs, so the
    // same folder above is also the renumbered list's check); the list follows
    // the numbers without a build, so a 0.15 skin builds less often than that.
    CHECK(builds1 * 20 < steps1);
}

TEST_CASE("solver refuses to overwrite later time folders", "[restart]") {
    TempDir c("refuse");
    ControlDict cd = damBreakControl("ascii", 0.01);
    cd.writeInterval = 0.005;
    makeDamBreak(c, cd);
    requireRun(runLiquidSph(c.path(), "log.first"), "first run");
    REQUIRE(timeFolderNames(c.path()) == std::vector<std::string>{"0", "0.005", "0.01"});
    const auto before = results(c);

    SECTION("startFrom startTime 0 with later folders present") {
        cd.startFrom = "startTime";
        cd.startTime = 0;
        cd.endTime = 0.02;
        c.write("system/controlDict", cd.text());
        const RunResult r = runLiquidSph(c.path(), "log.second");
        INFO(r.output);
        CHECK(r.exitCode != 0);
        CHECK(r.exitCode != 2);  // an input error, not a blow-up
        CHECK_THAT(r.output, Contains("'0.005'"));
        CHECK_THAT(r.output, Contains("system/controlDict"));
        CHECK_THAT(r.output, !Contains("Starting time loop"));
    }
    SECTION("startFrom startTime at the middle folder") {
        cd.startFrom = "startTime";
        cd.startTime = 0.005;
        cd.endTime = 0.02;
        c.write("system/controlDict", cd.text());
        const RunResult r = runLiquidSph(c.path(), "log.second");
        INFO(r.output);
        CHECK(r.exitCode == 1);
        CHECK_THAT(r.output, Contains("'0.01'"));
    }
    SECTION("a controlDict typo stops the run with file and line") {
        cd.endTime = 0.02;
        std::string text = cd.text();
        const std::string good = "endTime 0.02";
        const std::size_t at = text.find(good);
        REQUIRE(at != std::string::npos);
        text.replace(at, good.size(), "endTim 1");
        const int line = int(std::count(text.begin(), text.begin() + std::ptrdiff_t(at), '\n')) + 1;
        c.write("system/controlDict", text);
        const RunResult r = runLiquidSph(c.path(), "log.second");
        INFO(r.output);
        CHECK(r.exitCode == 1);
        CHECK_THAT(r.output, Contains("system/controlDict:" + std::to_string(line) + ":"));
        CHECK_THAT(r.output, Contains("'endTim'"));
        CHECK_THAT(r.output, Contains("endTime"));  // the suggestion
    }
    // Nothing written, nothing removed.
    CHECK(timeFolderNames(c.path()) == std::vector<std::string>{"0", "0.005", "0.01"});
    const auto after = results(c);
    REQUIRE(after.size() == before.size());
    for (std::size_t k = 0; k < after.size(); ++k) {
        INFO(after[k].first);
        CHECK(after[k].first == before[k].first);
        CHECK(after[k].second == before[k].second);
    }
    for (const auto& e : fs::directory_iterator(c.path())) CHECK(e.path().filename().string().find(".writing") == std::string::npos);
}
