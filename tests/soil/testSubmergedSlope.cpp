// A submerged sand bank (issue 13, the saturated slope; the long version is
// tutorials/soilWaterSph/saturatedSlope): a cohesionless bank of phi 30
// degrees under still water, its face at 45 degrees (safety factor
// tan(phi)/tan(beta) = 0.58) fails, at 20 degrees (1.59) it stays. And a
// flat layer at rest between side walls: its pore water stays at rest with
// mobileSoil poreForce conservative too.
#include "../solver/CaseFixture.hpp"

#include "sph/io/ParticleFile.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <map>
#include <sstream>

using namespace sph;
using namespace sph::test;

namespace {

constexpr Real dp = 0.004, bankHeight = 0.04, crest = 0.04;

// The bank's tank (tank: its width, bank: the bank's polygon) under water to 0.07 m.
void writeTankCase(const TempDir& c, Real spacing, Real tank, const std::string& bank, Real K, const std::string& mobileSoil,
                   Real endTime, Real writeInterval) {
    std::ostringstream fill;
    fill.precision(17);
    fill << header("fillDict") << "dimension 2;\ndp " << spacing << ";\nregions\n{\n"
         << "    tank { shape box; min (0 0); max (" << tank << " 0.1); phase wall; mode wallLayers; open (ymax); }\n"
         << "    bank { shape polygon; vertices " << bank << "; phase solid; mode fill; porosity 0.4; soilDensity 2650; hydraulicConductivity "
         << K << "; }\n"
         << "    water { shape box; min (0 0); max (" << tank << " 0.07); phase liquid; mode fill; hydrostatic yes; }\n}\n";
    c.write("system/fillDict", fill.str());
    ControlDict cd;
    cd.endTime = endTime;
    cd.writeInterval = writeInterval;
    cd.logInterval = 100000;
    cd.application = "soilWaterSph";
    c.write("system/controlDict", cd.text());
    c.write("system/sphSchemes", header("sphSchemes") + "kernel WendlandC2;\nsmoothingLength 1.5;\ndensityMethod continuity;\n"
                                     "densityDiffusion { type Fourtakas; delta 0.1; }\nviscosity { type laminarArtificial; alpha 0.02; }\n");
    c.write("constant/g", gravity(0, -9.81));
    c.write("constant/liquidProperties", liquidProperties(1000, 1e-3, 20));
    c.write("constant/soilProperties", header("soilProperties") + "model improved;\nadaptiveSmoothing yes;\nskeleton elastoplastic;\n"
                                           "constitutiveLaw { type DruckerPrager; E 1e6; nu 0.3; phi 30; c 0; psi 0; }\n"
                                           "mobileSoil { alpha 0.1; beta 0.1; artificialStress 0.5; initialStress geostatic; " + mobileSoil + " }\n");
}

void writeBankCase(const TempDir& c, Real betaDeg, Real endTime, Real writeInterval) {
    std::ostringstream bank;
    bank.precision(17);
    const Real toe = crest + bankHeight / std::tan(betaDeg * M_PI / 180);
    bank << "((0 0) (" << toe << " 0) (" << crest << " " << bankHeight << ") (0 " << bankHeight << "))";
    writeTankCase(c, dp, 0.2, bank.str(), 1e-3, "", endTime, writeInterval);
}

// Each soil particle's position at time folder t, by id.
std::map<Label, Vec<2>> soilPositions(const TempDir& c, const std::string& t) {
    ParticleSet<2> s(Phase::solid);
    readParticleFile<2>((c / t / "solid").string(), s);
    std::map<Label, Vec<2>> out;
    for (std::size_t i = 0; i < s.size(); ++i) out[s.id[i]] = s.x[i];
    return out;
}

// The largest displacement of a soil particle between two times.
Real moved(const std::map<Label, Vec<2>>& a, const std::map<Label, Vec<2>>& b) {
    Real most = 0;
    for (const auto& [id, x] : a) most = std::max(most, (b.at(id) - x).norm());
    return most;
}

}  // namespace

TEST_CASE("a submerged bank of phi 30 degrees fails at a 45-degree face and stays at 20 degrees", "[soil][coupled][slope]") {
    // At H/dp = 10 (the tutorial runs 20) the steep face slides on slowly
    // rather than failing at once: told apart by the motion after the start.
    TempDir steep("slope45"), flat("slope20");
    writeBankCase(steep, 45, 0.3, 0.1);
    writeBankCase(flat, 20, 0.3, 0.1);
    for (const TempDir* c : {&steep, &flat}) {
        const auto r = runSoilWaterSph(c->str());
        INFO(r.output);
        REQUIRE(r.exitCode == 0);
    }
    // Both find their shear stress in the start; the flat one then holds, the steep one slides on.
    const auto flatStart = moved(soilPositions(flat, "0"), soilPositions(flat, "0.1"));
    const auto flatAfter = moved(soilPositions(flat, "0.1"), soilPositions(flat, "0.3"));
    const auto steepAfter = moved(soilPositions(steep, "0.1"), soilPositions(steep, "0.3"));
    INFO("20 degrees: " << flatStart/ dp << " dp by 0.1 s, " << flatAfter/ dp << " dp from 0.1 to 0.3 s; 45 degrees: "
                        << steepAfter/ dp << " dp from 0.1 to 0.3 s");
    CHECK(flatStart < 0.25 * dp);
    CHECK(flatAfter < 0.02 * dp);
    CHECK(steepAfter > 0.3 * dp);
}

TEST_CASE("a saturated layer at rest between side walls: with the conservative pore force its pore water stays at rest along the walls",
          "[soil][coupled][walls][physics]") {
    // A coarse sand (K 1e-2 m/s), as saturatedSlope's columnWetCoarse, whose
    // run blew up when the liquid kept 1 - s_i of its pressure force (s_i the
    // soil's interpolated share, CouplingLoops.hpp): next to a side wall 1 - s_i
    // is n_i + 0.04 and one row in n_i - 0.04, so over soil at rest the wall's
    // row of pore water rose and the next sank, 1.3-1.5 mm/s in that run (2.2 mm/s
    // here at 0.05 s).
    TempDir c("layerBetweenWalls");
    const Real spacing = 0.002, width = 0.02, height = 0.02;
    std::ostringstream layer;
    layer << "((0 0) (" << width << " 0) (" << width << " " << height << ") (0 " << height << "))";
    writeTankCase(c, spacing, width, layer.str(), 1e-2, "poreForce conservative;", 0.05, 0.05);
    const auto r = runSoilWaterSph(c.str());
    INFO(r.output);
    REQUIRE(r.exitCode == 0);
    ParticleSet<2> L(Phase::liquid), S(Phase::solid);
    readParticleFile<2>((c / "0.05" / "liquid").string(), L);
    readParticleFile<2>((c / "0.05" / "solid").string(), S);
    // The pore water's mean vertical velocity in the walls' rows and in the next
    // rows in, below the surface's transition (2 dp), against the soil's largest speed.
    Real rows[2] = {0, 0};
    int count[2] = {0, 0};
    for (std::size_t i = 0; i < L.size(); ++i) {
        const Real x = L.x[i][0], fromWall = std::min(x, width - x);
        if (L.x[i][1] > height - 2 * spacing || fromWall > 2 * spacing) continue;
        const int row = fromWall < spacing ? 0 : 1;
        rows[row] += L.v[i][1];
        ++count[row];
    }
    Real soilSpeed = 0;
    for (std::size_t j = 0; j < S.size(); ++j) soilSpeed = std::max(soilSpeed, S.v[j].norm());
    REQUIRE(count[0] >= 12);
    REQUIRE(count[1] >= 12);
    INFO("pore water next to the walls " << rows[0] / count[0] * 1e3 << " mm/s, one row in " << rows[1] / count[1] * 1e3
                                         << " mm/s; the soil's largest speed " << soilSpeed * 1e3 << " mm/s");
    // Before: +2.2 and -2.3 mm/s; now -0.04 and -0.2 mm/s, the start's ringing (the default's to the digit).
    CHECK(std::abs(rows[0] / count[0]) < 5e-4);
    CHECK(std::abs(rows[1] / count[1]) < 5e-4);
    CHECK(std::abs(rows[0] / count[0] - rows[1] / count[1]) < 5e-4);
}
