// Hydrostatic tank: 0.4 m x 0.4 m of water at rest in a walled tank, started
// from the hydrostatic density and run for 1 s (c0 25 m/s) with a little
// artificial viscosity to settle the acoustic waves. The pressure must follow
// p = rho0 g z, and no particle may leak through the Adami walls.
#include "CaseFixture.hpp"

#include <catch2/catch.hpp>

#include <map>
#include <set>

using namespace sph;
using namespace sph::test;
using Catch::Matchers::Contains;

namespace {

constexpr Real dp = 0.01, rho0 = 1000, c0 = 25, gAcc = 9.81;
constexpr int nx = 40, ny = 40;  // water 0.4 m wide, 0.4 m deep
constexpr Real W = nx * dp, H = ny * dp;

}  // namespace

TEST_CASE("hydrostatic tank: p = rho0 g z and no leaks", "[physics]") {
    // Each built-in equation of state, started from its own hydrostatic density.
    const std::string eos = GENERATE(as<std::string>{}, "tait", "linear");
    INFO("equationOfState " << eos);
    TempDir c("hydrostatic_" + eos);
    ControlDict cd;
    cd.endTime = 1.0;
    cd.writeInterval = 0.5;
    cd.logInterval = 1000;
    c.write("system/controlDict", cd.text());
    c.write("system/sphSchemes",
            header("sphSchemes") +
                "kernel WendlandC2;\nsmoothingLength 1.5;\ndensityMethod continuity;\n"
                "densityDiffusion { type Fourtakas; delta 0.1; }\nviscosity { type laminarArtificial; alpha 0.02; }\n");
    c.write("constant/liquidProperties", liquidProperties(rho0, 1e-3, c0) + "equationOfState { type " + eos + "; }\n");
    c.write("constant/g", gravity(0, -gAcc));
    ParticleSet<2> liquid(Phase::liquid), wall(Phase::wall);
    Label id = 0;
    addLiquidBlock(liquid, id, nx, ny, 0, 0, dp, [&eos](const Vec<2>& x, Real& rho, Real& p) {
        p = rho0 * gAcc * (H - x.y());
        rho = eos == "tait" ? hydrostaticDensity(rho0, c0, p) : rho0 + p / (c0 * c0);
    });
    addTankWalls(wall, id, nx, ny + 4, 3, dp, rho0);
    writeParticles(c, "0", liquid, wall, dp);

    const RunResult r = runLiquidSph(c.path());
    INFO(r.output);
    REQUIRE(r.exitCode == 0);
    REQUIRE(timeFolderNames(c.path()) == std::vector<std::string>{"0", "0.5", "1"});

    Particles<2> p;
    readTimeFolder<2>((c / "1").string(), p);

    // No particle lost, none created, ids intact; walls untouched.
    REQUIRE(p.liquid.size() == liquid.size());
    CHECK(std::set<Label>(p.liquid.id.begin(), p.liquid.id.end()) == std::set<Label>(liquid.id.begin(), liquid.id.end()));
    CHECK(p.wall.size() == wall.size());
    CHECK_THAT(c.read("1/time"), Contains("lost        0;"));

    // Inside the tank: above the floor and between the side walls.
    Real xmin = 1e9, xmax = -1e9, ymin = 1e9, vmax = 0;
    for (std::size_t i = 0; i < p.liquid.size(); ++i) {
        xmin = std::min(xmin, p.liquid.x[i].x());
        xmax = std::max(xmax, p.liquid.x[i].x());
        ymin = std::min(ymin, p.liquid.x[i].y());
        vmax = std::max(vmax, p.liquid.v[i].norm());
    }
    INFO("liquid x in [" << xmin << ", " << xmax << "], y >= " << ymin << ", max|u| = " << vmax);
    CHECK(ymin > 0);
    CHECK(xmin > 0);
    CHECK(xmax < W);
    // The wall keeps the first row near its lattice distance dp/2 (0.46 dp after settling).
    CHECK(ymin > 0.3 * dp);
    CHECK(xmin > 0.3 * dp);
    CHECK(xmax < W - 0.3 * dp);
    // Settled: the residual currents are small next to sqrt(g H) = 2 m/s.
    CHECK(vmax < 0.05);

    // Mean pressure in depth bins of 5 dp, below the top 3 dp. At c0 = 25 m/s the
    // excess over rho0 g z is 0.55 % near the top to 0.96 % in the floor rows; it
    // grows roughly as 1/c0^2 (1.4 % at c0 = 20), hence c0 = 25 for a 1.5 % bound.
    struct Bin { Real depth = 0, p = 0; int n = 0; };
    std::map<int, Bin> bins;
    for (std::size_t i = 0; i < p.liquid.size(); ++i) {
        const Real z = H - p.liquid.x[i].y();
        if (z < 3 * dp) continue;
        Bin& b = bins[int(std::floor((z - 3 * dp) / (5 * dp)))];
        b.depth += z;
        b.p += p.liquid.p[i];
        ++b.n;
    }
    REQUIRE(bins.size() >= 7);
    for (const auto& [k, b] : bins) {
        const Real z = b.depth / b.n, pm = b.p / b.n, exact = rho0 * gAcc * z;
        INFO("depth " << z << " m (" << b.n << " particles): p = " << pm << " Pa, rho0 g z = " << exact << " Pa, error "
                      << 100 * (pm - exact) / exact << " %");
        CHECK(b.n >= 2 * nx);
        CHECK(std::abs(pm - exact) <= 0.015 * exact);
    }
}
