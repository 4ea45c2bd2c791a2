// Saturated water content in 3D at a low porosity (issue 12, check C2): the
// waterContent tutorial's soil box in 3D, 8 x 8 x 16 dp, periodic in x and
// z, under 16 dp of water, at n = 0.12. On a spread pore lattice 2 dp apart
// a quarter of the free water's first layer sank into the gaps between the
// top pore particles within 0.12 s (theta - n = +0.016); the 3D default of
// maxPoreSpacing, 1.5 dp, keeps it out (docs/theory.md).
#include "../solver/CaseFixture.hpp"

#include <catch2/catch.hpp>

#include <sstream>

using namespace sph;
using namespace sph::test;

namespace {

void writeCase(const TempDir& c, Real n, Real endTime) {
    ControlDict cd;
    cd.application = "soilWaterSph";
    cd.endTime = endTime;
    cd.writeInterval = endTime;
    cd.extra = "functions { water { type waterContent; min (0 0 0); max (0.04 0.08 0.04); writeControl runTime; writeInterval 0.01; } }\n";
    c.write("system/controlDict", cd.text());
    c.write("system/sphSchemes", header("sphSchemes") +
                                     "kernel WendlandC2;\nsmoothingLength 1.5;\ndensityMethod continuity;\n"
                                     "densityDiffusion { type Fourtakas; delta 0.1; }\nviscosity { type laminarArtificial; alpha 0.02; }\n"
                                     "pressureGradient volume;\n");
    std::ostringstream fill;
    fill << header("fillDict") << "dimension 3;\ndp 0.005;\nregions\n{\n"
         << "    floor { shape box; min (0 -0.02 0); max (0.04 0 0.04); phase wall; mode fill; }\n"
         << "    soil { shape box; min (0 0 0); max (0.04 0.08 0.04); phase solid; mode fill; porosity " << n
         << "; soilDensity 2560; hydraulicConductivity 1e-2; }\n"
         << "    water { shape box; min (0 0 0); max (0.04 0.16 0.04); phase liquid; mode fill; hydrostatic yes; poreWater spread; }\n}\n";
    c.write("system/fillDict", fill.str());
    c.write("constant/liquidProperties", liquidProperties(1000, 1e-3, 20));
    c.write("constant/g", header("g") + "value (0 -9.81 0);\n");
    std::ostringstream soil;
    soil << header("soilProperties") << "model improved;\nadaptiveSmoothing yes;\nliquidDensity summation;\n"
         << "waterContent { thetaR 0; thetaS " << n << "; }\n";
    c.write("constant/soilProperties", soil.str());
    c.write("constant/domain", header("domain") + "min (0 -0.02 0);\nmax (0.04 0.3 0.04);\nperiodic (x z);\n");
}

}  // namespace

TEST_CASE("3D saturated soil at n = 0.12: the water content stays n within 0.01 (no free water in the pore lattice's gaps)",
          "[soil][physics][waterContent]") {
    const Real n = 0.12;
    TempDir c("waterContent3D");
    writeCase(c, n, 0.14);
    const RunResult r = runSoilWaterSph(c.path());
    INFO(r.output);
    REQUIRE(r.exitCode == 0);
    std::istringstream in(c.read("postProcessing/water/0/water.dat"));
    int rows = 0;
    Real worst = 0;
    for (std::string line; std::getline(in, line);) {
        if (line.empty() || line[0] == '#') continue;
        std::istringstream row(line);
        Real t, theta;
        row >> t >> theta;
        worst = std::max(worst, std::abs(theta - n));
        ++rows;
    }
    CHECK(rows >= 14);
    CHECK(worst < 0.01);  // measured: 0.0004; with the 2 dp lattice +0.016 from t = 0.12 s
}
