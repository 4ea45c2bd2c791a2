// A submerged sand bank (issue 13, the saturated slope; the long version is
// tutorials/soilWaterSph/saturatedSlope): a cohesionless bank of phi 30
// degrees under still water, its face at 45 degrees (safety factor
// tan(phi)/tan(beta) = 0.58) fails, at 20 degrees (1.59) it stays.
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

void writeBankCase(const TempDir& c, Real betaDeg, Real endTime, Real writeInterval) {
    std::ostringstream fill;
    fill.precision(17);
    const Real toe = crest + bankHeight / std::tan(betaDeg * M_PI / 180);
    fill << header("fillDict") << "dimension 2;\ndp " << dp << ";\nregions\n{\n"
         << "    tank { shape box; min (0 0); max (0.2 0.1); phase wall; mode wallLayers; open (ymax); }\n"
         << "    bank { shape polygon; vertices ((0 0) (" << toe << " 0) (" << crest << " " << bankHeight << ") (0 " << bankHeight
         << ")); phase solid; mode fill; porosity 0.4; soilDensity 2650; hydraulicConductivity 1e-3; }\n"
         << "    water { shape box; min (0 0); max (0.2 0.07); phase liquid; mode fill; hydrostatic yes; }\n}\n";
    c.write("system/fillDict", fill.str());
    ControlDict cd;
    cd.endTime = endTime;
    cd.writeInterval = writeInterval;
    cd.logInterval = 100000;
    std::string text = cd.text();
    text.replace(text.find("liquidSph"), 9, "soilWaterSph");
    c.write("system/controlDict", text);
    c.write("system/sphSchemes", header("sphSchemes") + "kernel WendlandC2;\nsmoothingLength 1.5;\ndensityMethod continuity;\n"
                                     "densityDiffusion { type Fourtakas; delta 0.1; }\nviscosity { type laminarArtificial; alpha 0.02; }\n");
    c.write("constant/g", gravity(0, -9.81));
    c.write("constant/liquidProperties", liquidProperties(1000, 1e-3, 20));
    c.write("constant/soilProperties", header("soilProperties") + "model improved;\nadaptiveSmoothing yes;\nskeleton elastoplastic;\n"
                                           "constitutiveLaw { type DruckerPrager; E 1e6; nu 0.3; phi 30; c 0; psi 0; }\n"
                                           "mobileSoil { alpha 0.1; beta 0.1; artificialStress 0.5; initialStress geostatic; }\n");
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
