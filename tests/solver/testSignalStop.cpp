// SIGTERM (and SIGINT, same handler) during a run: the solver finishes the
// step, writes the current state as a time folder that a restart can use,
// says so in the log, and ends normally.
#include "CaseFixture.hpp"

#include <catch2/catch.hpp>

using namespace sph;
using namespace sph::test;
using Catch::Matchers::Contains;

TEST_CASE("SIGTERM writes the current state and stops cleanly", "[robustness]") {
    TempDir c("signal");
    constexpr Real dp = 0.01, rho0 = 1000, c0 = 20, g = 9.81;
    ControlDict cd;
    cd.endTime = 100;        // far beyond what the timeout allows
    cd.writeInterval = 50;
    c.write("system/controlDict", cd.text());
    c.write("system/sphSchemes", header("sphSchemes") + "kernel WendlandC2;\nviscosity { type laminarArtificial; alpha 0.02; }\n");
    c.write("constant/liquidProperties", liquidProperties(rho0, 1e-3, c0));
    c.write("constant/g", gravity(0, -g));
    ParticleSet<2> liquid(Phase::liquid), wall(Phase::wall);
    Label id = 0;
    addLiquidBlock(liquid, id, 10, 10, 0, 0, dp, [](const Vec<2>& x, Real& rho, Real& p) {
        p = rho0 * g * (10 * dp - x.y());
        rho = hydrostaticDensity(rho0, c0, p);
    });
    addTankWalls(wall, id, 10, 15, 3, dp, rho0);
    writeParticles(c, "0", liquid, wall, dp);

    const std::string log = (c / "log").string();
    const std::string cmd = "env " + defaultThreads() + " timeout --preserve-status -s TERM 2 '" SPH_BIN_DIR "/liquidSph' -case '" + c.str() +
                            "' > '" + log + "' 2>&1";
    const int status = std::system(cmd.c_str());
    const std::string out = c.read("log");
    INFO(out);
    REQUIRE(WIFEXITED(status));
    CHECK(WEXITSTATUS(status) == 0);  // the solver's own exit code: a clean stop
    CHECK_THAT(out, Contains("Signal 15 received"));
    CHECK_THAT(out, Contains("End"));

    const auto times = timeFolderNames(c.path());
    REQUIRE(times.size() == 2);       // 0 and the state at the signal
    Particles<2> p;
    readTimeFolder<2>((c / times.back()).string(), p);
    CHECK(p.liquid.size() == liquid.size());
    CHECK(std::filesystem::exists(c / times.back() / "time"));

    // That folder is a valid restart point.
    ControlDict more = cd;
    more.endTime = std::stod(times.back()) + 0.002;
    c.write("system/controlDict", more.text());
    const RunResult r = runLiquidSph(c.path(), "log.restart");
    INFO(r.output);
    CHECK(r.exitCode == 0);
    CHECK_THAT(r.output, Contains("(restart)"));
}
