// Hydraulic conductivity against porosity (ConductivityLaw.hpp): constant, the
// default, keeps each particle's filled K; Kozeny-Carman gives K(n) from a
// reference pair, and the solver's drag reads it; bad input is refused.
#include "../solver/CaseFixture.hpp"
#include "../support/ErrorOf.hpp"

#include "sph/dictionary/Dictionary.hpp"
#include "sph/io/ParticleFile.hpp"
#include "sph/soil/SoilProperties.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <sstream>
#include <vector>

using namespace sph;
using namespace sph::test;
using Catch::Matchers::Contains;

namespace {

SoilProperties readSoil(const std::string& text) {
    return SoilProperties::read(Dictionary::fromString(text, "constant/soilProperties"));
}

Real kozenyCarman(Real n, Real n0, Real K0) { return K0 * (n * n * n / ((1 - n) * (1 - n))) / (n0 * n0 * n0 / ((1 - n0) * (1 - n0))); }

}  // namespace

TEST_CASE("conductivity law: constant by default keeps the filled K, Kozeny-Carman follows n^3/(1 - n)^2", "[soil][conductivity]") {
    const std::vector<Real> n{0.2, 0.4, 0.6}, Kfill{1e-3, 2e-3, 3e-3};
    std::vector<Real> K(3);
    for (const std::string text : {"model improved;\n", "conductivity { type constant; }\n"}) {
        const SoilProperties s = readSoil(text);
        REQUIRE(s.conductivity);
        s.conductivity->conductivities(n.data(), Kfill.data(), K.data(), 3);
        CHECK(K == Kfill);
        CHECK_THAT(s.summary(), Contains("conductivity constant (as filled)"));
    }
    const SoilProperties s = readSoil("conductivity { type KozenyCarman; n0 0.4; K0 1e-4; }\n");
    s.conductivity->conductivities(n.data(), Kfill.data(), K.data(), 3);
    CHECK(K[1] == Approx(1e-4).epsilon(1e-12));                    // the reference pair
    CHECK(K[0] == Approx(1e-4 * (0.008 / 0.64) / (0.064 / 0.36)).epsilon(1e-12));  // 14 times less at n 0.2
    CHECK(K[2] == Approx(1e-4 * (0.216 / 0.16) / (0.064 / 0.36)).epsilon(1e-12));  // 7.6 times more at n 0.6
    CHECK_THAT(s.summary(), Contains("Kozeny-Carman (n0 0.4, K0 0.0001 m/s)"));
}

TEST_CASE("conductivity law: bad input names the entry and the choices", "[soil][conductivity][input]") {
    auto message = [](const std::string& text) {
        return std::string(testsupport::errorOf([&] { readSoil(text); }).what());
    };
    CHECK_THAT(message("conductivity { type Kozeny; }\n"), Contains("Kozeny") && Contains("KozenyCarman") && Contains("constant"));
    CHECK_THAT(message("conductivity { type KozenyCarman; n0 1.5; K0 1e-3; }\n"), Contains("n0"));
    CHECK_THAT(message("conductivity { type KozenyCarman; n0 0.4; }\n"), Contains("K0"));
    CHECK_THAT(message("conductivity { type KozenyCarman; n0 0.4; K0 1e-3; k0 2; }\n"), Contains("k0"));
    CHECK_THAT(message("conductivity KozenyCarman;\n"), Contains("sub-dictionary"));
}

TEST_CASE("conductivity law: the solver's drag rate reads K(n)", "[soil][conductivity][physics]") {
    // Two soil layers of one filled K (1e-3 m/s) at n 0.3 and 0.5, saturated:
    // with Kozeny-Carman (n0 0.4, K0 1e-3) the liquid's drag rate n g/K inside
    // each layer is that of K(n), not of the filled K.
    TempDir c("conductivityKozenyCarman");
    std::ostringstream fill;
    fill << header("fillDict") << "dimension 2;\ndp 0.002;\nregions\n{\n"
         << "    floor { shape box; min (0 -0.008); max (0.02 0); phase wall; mode fill; }\n"
         << "    lower { shape box; min (0 0); max (0.02 0.02); phase solid; mode fill; porosity 0.3; soilDensity 2650; hydraulicConductivity 1e-3; }\n"
         << "    upper { shape box; min (0 0.02); max (0.02 0.04); phase solid; mode fill; porosity 0.5; soilDensity 2650; hydraulicConductivity 1e-3; }\n"
         << "    water { shape box; min (0 0); max (0.02 0.05); phase liquid; mode fill; hydrostatic yes; }\n}\n";
    c.write("system/fillDict", fill.str());
    ControlDict cd;
    cd.endTime = 1e-4;
    cd.writeInterval = 1e-4;
    cd.application = "soilWaterSph";
    c.write("system/controlDict", cd.text());
    c.write("system/sphSchemes", header("sphSchemes") + "kernel WendlandC2;\nsmoothingLength 1.5;\ndensityMethod continuity;\n");
    c.write("constant/g", gravity(0, -9.81));
    c.write("constant/liquidProperties", liquidProperties(1000, 1e-3, 20));
    c.write("constant/domain", header("domain") + "min (0 -0.012);\nmax (0.02 0.1);\nperiodic (x);\n");
    c.write("constant/soilProperties", header("soilProperties") + "conductivity { type KozenyCarman; n0 0.4; K0 1e-3; }\n");
    const auto r = runSoilWaterSph(c.str());
    INFO(r.output);
    REQUIRE(r.exitCode == 0);
    CHECK_THAT(r.output, Contains("Kozeny-Carman"));
    ParticleSet<2> L(Phase::liquid);
    readParticleFile<2>((c / "0.0001" / "liquid").string(), L);
    const auto& rate = L.field("dragRate");
    const auto& n = L.field("porosity");
    int checked = 0;
    for (std::size_t i = 0; i < L.size(); ++i) {
        const Real y = L.x[i][1];
        const bool inLower = y > 0.005 && y < 0.015, inUpper = y > 0.025 && y < 0.035;  // 2.5 dp from each layer's faces
        if (!inLower && !inUpper) continue;
        const Real nLayer = inLower ? 0.3 : 0.5;
        INFO("y " << y);
        CHECK(n[i] == Approx(nLayer).margin(0.005));
        CHECK(rate[i] == Approx(nLayer * 9.81 / kozenyCarman(nLayer, 0.4, 1e-3)).epsilon(0.02));
        ++checked;
    }
    CHECK(checked > 40);
}
