// A moving soil's pore water against walls (issue 14, soil/WallContact.hpp):
// a paddle that sweeps saturated sand close to the floor dilates it and puts
// its pore water in tension; the Adami walls take that tension and pulled
// liquid particles into the floor and the paddle. The soil's wall contact
// now holds its pore water out too.
#include "CoupledCase.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <sstream>

using namespace sph;
using namespace sph::test;
using namespace sph::test::coupled;

namespace {

// The closest any liquid particle comes to a wall particle in the time folder t, in dp.
Real closestToWalls(const TempDir& c, const std::string& t, Real dp) {
    ParticleSet<2> L(Phase::liquid), W(Phase::wall);
    readParticleFile<2>((c / t / "liquid").string(), L);
    readParticleFile<2>((c / t / "wall").string(), W);
    Real closest = 1e9;
    for (const auto& x : L.x)
        for (const auto& y : W.x) closest = std::min(closest, (x - y).norm());
    return closest / dp;
}

}  // namespace

TEST_CASE("water in a moving soil: a paddle sweeping sand near the floor does not pull the pore water into the walls", "[soil][coupled][walls][physics]") {
    // Tips 3 dp from the floor at 0.18 m/s, as the paddle mixer's at 1.5 cm
    // clearance. Without the liquid's contact (mobileSoil wallContact 0,
    // which turns off the soil's too) a liquid particle came within 0.05 dp
    // of a wall particle, inside the wall; with it, 0.72 dp. A particle
    // resting on a wall is dp from its first row.
    CoupledCase k;
    k.law = "type DruckerPrager; E 1e6; nu 0.3; phi 30; c 0;";
    k.mobileSoil = "initialStress geostatic;";
    k.paddle = "min (0.004 0.010); max (0.016 0.014);";
    k.wallMotion = "paddle { body 1; type rotating; origin (0.01 0.012); omega 30; }\n";
    k.endTime = 0.1;
    k.writeInterval = 0.01;
    TempDir c("poreWaterContact");
    writeCoupledCase(c, k);
    const auto r = run(c);
    INFO(r.output);
    REQUIRE(r.exitCode == 0);
    Real closest = 1e9;
    for (int i = 1; i <= 10; ++i) {
        std::ostringstream t;
        t << i * 0.01;
        closest = std::min(closest, closestToWalls(c, t.str(), k.dp));
    }
    INFO("closest liquid-wall distance " << closest << " dp");
    CHECK(closest > 0.6);
}
