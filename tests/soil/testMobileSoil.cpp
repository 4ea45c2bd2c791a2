// The moving soil skeleton (issue 13): a dry soil alone in soilWaterSph
// (skeleton elastoplastic). A layer at rest carries its weight and K0, a
// geostatic start stays put, a block slides on a floor at its wall friction
// angle, a paddle close to the trough does not push the soil into it, a
// surcharge on the surface is carried down, a restart equals an
// uninterrupted run, and bad input is refused.
#include "../solver/CaseFixture.hpp"
#include "../support/ErrorOf.hpp"

#include "sph/io/ParticleFile.hpp"
#include "sph/soil/SkeletonProperties.hpp"
#include "sph/dictionary/Dictionary.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <sstream>

using namespace sph;
using namespace sph::test;
using Catch::Matchers::Contains;

namespace {

constexpr Real g0 = 9.81;

struct LayerCase {
    Real dp = 0.002, width = 0.02, height = 0.04;
    Real rhoDry = 1600;                 // porosity 0.4, rho_s 2666.7
    Real gravityAngle = 0;              // degrees from the vertical, towards +x
    Real endTime = 0.05, writeInterval = 0;
    std::string law = "type linearElastic; E 1e6; nu 0.3;";
    std::string mobileSoil = "initialStress zero; damping 1000;";
    std::string startFrom = "latestTime";
};

void writeLayerCase(const TempDir& c, const LayerCase& k) {
    std::ostringstream fill;
    fill.precision(17);
    fill << header("fillDict") << "dimension 2;\ndp " << k.dp << ";\nregions\n{\n"
         << "    floor { shape box; min (0 " << -4 * k.dp << "); max (" << k.width << " 0); phase wall; mode fill; }\n"
         << "    layer { shape box; min (0 0); max (" << k.width << " " << k.height << "); phase solid; mode fill; porosity 0.4; soilDensity "
         << k.rhoDry / 0.6 << "; }\n}\n";
    c.write("system/fillDict", fill.str());
    ControlDict cd;
    cd.endTime = k.endTime;
    cd.writeInterval = k.writeInterval > 0 ? k.writeInterval : k.endTime;
    cd.logInterval = 100000;
    cd.startFrom = k.startFrom;
    cd.application = "soilWaterSph";
    c.write("system/controlDict", cd.text());
    c.write("system/sphSchemes", header("sphSchemes") + "kernel WendlandC2;\nsmoothingLength 1.5;\n");
    const Real a = k.gravityAngle * M_PI / 180;
    c.write("constant/g", gravity(g0 * std::sin(a), -g0 * std::cos(a)));
    std::ostringstream dom;
    dom << header("domain") << "min (0 " << -6 * k.dp << ");\nmax (" << k.width << " " << 2 * k.height << ");\nperiodic (x);\n";
    c.write("constant/domain", dom.str());
    c.write("constant/soilProperties", header("soilProperties") + "skeleton elastoplastic;\nconstitutiveLaw { " + k.law +
                                           " }\nmobileSoil { " + k.mobileSoil + " }\n");
}

RunResult run(const TempDir& c, bool fill = true) { return runSoilWaterSph(c.str(), fill); }

ParticleSet<2> soilAt(const TempDir& c, const std::string& time) {
    ParticleSet<2> s(Phase::solid);
    readParticleFile<2>((c / time / "solid").string(), s);
    return s;
}

std::string timeName(Real t) {
    std::ostringstream o;
    o << t;
    return o.str();
}

// The largest displacement of a layer's particles (matched by id) between
// two time folders, periodic in x over the layer's width.
Real largestMove(const TempDir& c, const LayerCase& k) {
    const auto s0 = soilAt(c, "0"), s = soilAt(c, timeName(k.endTime));
    REQUIRE(s.size() == s0.size());
    Real move = 0;
    for (std::size_t i = 0; i < s.size(); ++i)
        for (std::size_t j = 0; j < s0.size(); ++j)
            if (s0.id[j] == s.id[i]) {
                Vec<2> d = s.x[i] - s0.x[j];
                d[0] -= k.width * std::round(d[0] / k.width);  // periodic in x
                move = std::max(move, d.norm());
            }
    return move;
}

}  // namespace

TEST_CASE("mobile soil: a dry layer settles to sigma_v = rho_d g z and sigma_h = K0 sigma_v", "[soil][mobile][physics]") {
    // From zero stress, damped: the weight alone loads it, in 1D (periodic in x)
    // compression, so K0 = nu/(1 - nu) comes from the elasticity, not from a start value.
    TempDir c("soilLayerK0");
    LayerCase k;
    writeLayerCase(c, k);
    const auto r = run(c);
    INFO(r.output);
    REQUIRE(r.exitCode == 0);
    CHECK_THAT(r.output, Contains("limited by soil P-wave"));
    auto s = soilAt(c, timeName(k.endTime));
    const auto& sxx = s.field("stressXX");
    const auto& syy = s.field("stressYY");
    const auto& szz = s.field("stressZZ");
    Real top = 0;
    for (const auto& x : s.x) top = std::max(top, x[1]);
    top += k.dp / 2;
    int checked = 0;
    for (std::size_t i = 0; i < s.size(); ++i) {
        const Real z = top - s.x[i][1];
        if (z < 0.25 * k.height || z > 0.85 * k.height) continue;  // away from the surface's and the floor's kernel
        const Real sv = -k.rhoDry * g0 * z;
        INFO("depth " << z);
        CHECK(syy[i] == Approx(sv).epsilon(0.02));
        CHECK(sxx[i] / syy[i] == Approx(0.3 / 0.7).epsilon(0.02));
        CHECK(szz[i] / syy[i] == Approx(0.3 / 0.7).epsilon(0.02));  // plane strain
        ++checked;
    }
    CHECK(checked > 50);
}

TEST_CASE("mobile soil: a Drucker-Prager layer started geostatic stays put, with and without a surcharge", "[soil][mobile][physics]") {
    // With q 2000 Pa the load is three times the layer's weight at the floor:
    // without it in the start's stress the top rows would be driven down.
    for (const Real q : {0.0, 2000.0}) {
        DYNAMIC_SECTION("surcharge " << q << " Pa") {
            TempDir c("soilLayerGeostatic");
            LayerCase k;
            // phi 40: the K0 state (nu 0.3) lies inside the cone (at phi 30 it does not, and the start returns onto it).
            k.law = "type DruckerPrager; E 1e6; nu 0.3; phi 40; c 0;";
            k.mobileSoil = "initialStress geostatic; surcharge " + std::to_string(q) + ";";
            k.endTime = 0.1;
            writeLayerCase(c, k);
            const auto r = run(c);
            INFO(r.output);
            REQUIRE(r.exitCode == 0);
            CHECK(largestMove(c, k) < 0.1 * k.dp);
            const auto s = soilAt(c, timeName(k.endTime));
            const auto& syy = s.extra.at("stressYY");
            for (std::size_t i = 0; i < s.size(); ++i) {
                const Real z = k.height - s.x[i][1];
                if (z < 0.25 * k.height || z > 0.85 * k.height) continue;
                CHECK(syy[i] == Approx(-(q + k.rhoDry * g0 * z)).epsilon(0.02));
            }
        }
    }
}

TEST_CASE("mobile soil: a block on a tilted floor slides freely on a smooth wall and sticks to a rough one", "[soil][mobile][physics]") {
    // Gravity tilted by theta: on a smooth (freeSlip) floor a rigid block accelerates
    // at g sin theta; a rough (noSlip) floor holds it. The block is elastic, so only the wall lets it slip.
    struct Slide { Real acceleration, creep; };
    auto slide = [&](Real theta, const std::string& wall) {
        TempDir c("soilBlockSlide");
        LayerCase k;
        k.height = 0.02;
        k.gravityAngle = theta;
        k.endTime = 0.1;
        k.mobileSoil = "initialStress zero; " + wall;
        writeLayerCase(c, k);
        const auto r = run(c);
        INFO(r.output);
        REQUIRE(r.exitCode == 0);
        auto s0 = soilAt(c, "0"), s = soilAt(c, timeName(k.endTime));
        Slide out{0, 0};
        for (const auto& v : s.v) out.acceleration += v[0];
        out.acceleration /= Real(s.size()) * k.endTime;  // mean velocity along the floor over t
        for (std::size_t i = 0; i < s.size(); ++i)
            for (std::size_t j = 0; j < s0.size(); ++j)
                if (s0.id[j] == s.id[i]) {
                    Vec<2> d = s.x[i] - s0.x[j];
                    d[0] -= k.width * std::round(d[0] / k.width);  // periodic in x
                    out.creep = std::max(out.creep, d.norm());
                }
        return out;
    };
    const Real t = 30 * M_PI / 180;
    CHECK(slide(30, "wall noSlip;").creep < 0.05 * 0.002);
    CHECK(slide(30, "wall freeSlip;").acceleration == Approx(g0 * std::sin(t)).epsilon(0.02));
}

namespace {

// A Drucker-Prager block (phi 45) settled on a Coulomb floor under upright
// gravity (damped, 0.05 s), then tilted by theta and let go for 0.1 s. Returns
// the mean velocity along the floor at 0.075 and 0.15 s and the largest
// displacement over the tilted run, in dp.
struct Tilted { Real v1, v2, move; };
Tilted tiltedBlock(const TempDir& c, Real delta, Real theta, Real restartAt = 0) {
    LayerCase k;
    k.height = 0.02;
    k.law = "type DruckerPrager; E 1e6; nu 0.3; phi 45; c 0;";
    k.endTime = 0.05;
    k.mobileSoil = "initialStress zero; damping 1000; wall Coulomb; delta " + std::to_string(delta) + ";";
    writeLayerCase(c, k);
    REQUIRE(run(c).exitCode == 0);
    k.gravityAngle = theta;
    k.mobileSoil = "initialStress zero; wall Coulomb; delta " + std::to_string(delta) + ";";
    k.writeInterval = 0.025;
    if (restartAt > 0) {
        k.endTime = restartAt;
        writeLayerCase(c, k);
        REQUIRE(run(c, false).exitCode == 0);
    }
    k.endTime = 0.15;
    writeLayerCase(c, k);
    const auto r = run(c, false);
    INFO(r.output);
    REQUIRE(r.exitCode == 0);
    CHECK_THAT(r.output, Contains("Coulomb (delta " + timeName(delta) + " deg)"));
    const auto s0 = soilAt(c, "0.05");
    Tilted out{0, 0, 0};
    for (const char* t : {"0.075", "0.1", "0.125", "0.15"}) {
        const auto s = soilAt(c, t);
        for (std::size_t i = 0; i < s.size(); ++i)
            for (std::size_t j = 0; j < s0.size(); ++j)
                if (s0.id[j] == s.id[i]) {
                    Vec<2> d = s.x[i] - s0.x[j];
                    d[0] -= k.width * std::round(d[0] / k.width);  // periodic in x
                    out.move = std::max(out.move, d.norm() / k.dp);
                }
        Real v = 0;
        for (const auto& u : s.v) v += u[0] / Real(s.size());
        if (std::string(t) == "0.075") out.v1 = v;
        if (std::string(t) == "0.15") out.v2 = v;
    }
    return out;
}

Real slideAcceleration(Real delta, Real theta) {
    const Real d = delta * M_PI / 180, t = theta * M_PI / 180;
    return g0 * (std::sin(t) - std::cos(t) * std::tan(d));
}

}  // namespace

TEST_CASE("mobile soil: a block on a Coulomb floor slides at g (sin theta - cos theta tan delta) and sticks below delta", "[soil][mobile][physics]") {
    // Measured (docs/validation.md, "Soil on a Coulomb wall"): within 0.1 % for
    // delta 10-30 at theta delta + 5 and + 15, and the block held to 0.015 dp
    // at theta = delta - 3. The friction is a spring-slider per wall particle
    // held to tan(delta) times the push of its pairs.
    for (Real delta : {20.0, 30.0}) {
        INFO("delta " << delta);
        const auto slide = tiltedBlock(TempDir("soilCoulombSlide"), delta, delta + 5);
        CHECK((slide.v2 - slide.v1) / 0.075 == Approx(slideAcceleration(delta, delta + 5)).epsilon(0.02));
        CHECK(tiltedBlock(TempDir("soilCoulombStick"), delta, delta - 3).move < 0.05);
    }
    // delta 0 is a smooth floor: g sin theta.
    const auto smooth = tiltedBlock(TempDir("soilCoulombSmooth"), 0, 10);
    CHECK((smooth.v2 - smooth.v1) / 0.075 == Approx(g0 * std::sin(10 * M_PI / 180)).epsilon(0.01));
}

TEST_CASE("mobile soil: a restart on a Coulomb floor equals an uninterrupted run", "[soil][mobile][restart]") {
    // The spring-sliders are restart state (the walls' soilFriction fields).
    TempDir whole("soilCoulombWhole"), parts("soilCoulombParts");
    tiltedBlock(whole, 20, 25);
    tiltedBlock(parts, 20, 25, 0.1);
    CHECK(parts.read("0.15/solid") == whole.read("0.15/solid"));
    CHECK(parts.read("0.15/wall") == whole.read("0.15/wall"));
}

TEST_CASE("mobile soil: a paddle turning close to the trough does not push the soil into its walls", "[soil][mobile][physics]") {
    // A covered trough 0.2 m wide, a dry bed 0.1 m deep and one shaft with two
    // crossed paddles whose tips pass 3 dp from the floor and the sides. The
    // walls' extrapolated stress alone let grains creep into the side walls
    // (0.19 dp deep by 1.2 s, 0.56 dp by 2 s); the wall contact holds every
    // soil centre outside the trough's surface.
    TempDir c("soilPaddleClearance");
    const Real dp = 0.005, W = 0.2;
    c.write("system/fillDict", header("fillDict") + "dimension 2;\ndp 0.005;\nwallLayers 3;\nregions\n{\n"
            "    soil   { shape box; min (0 0); max (0.2 0.1); phase solid; mode fill; porosity 0.4; soilDensity 2650; }\n"
            "    trough { shape box; min (0 0); max (0.2 0.2); phase wall; mode wallLayers; fields { body 0; } }\n"
            "    hub    { shape cylinder; centre (0.1 0.1); radius 0.015; phase wall; mode fill; fields { body 1; } }\n"
            "    blade1 { shape rotatedBox; centre (0.1 0.1); size (0.17 0.01); angle 45; phase wall; mode fill; fields { body 1; } }\n"
            "    blade2 { shape rotatedBox; centre (0.1 0.1); size (0.17 0.01); angle -45; phase wall; mode fill; fields { body 1; } }\n}\n");
    ControlDict cd;
    cd.endTime = 1.2;
    cd.writeInterval = 0.1;
    cd.logInterval = 100000;
    cd.writeFormat = "binary";
    cd.application = "soilWaterSph";
    c.write("system/controlDict", cd.text());
    c.write("system/sphSchemes", header("sphSchemes") + "kernel WendlandC2;\nsmoothingLength 1.5;\n");
    c.write("constant/g", gravity(0, -g0));
    c.write("constant/domain", header("domain") + "min (-0.03 -0.03);\nmax (0.23 0.23);\n");
    c.write("constant/wallMotion", header("wallMotion") + "shaft { body 1; type rotating; origin (0.1 0.1); omega 3; }\n");
    c.write("constant/soilProperties", header("soilProperties") + "skeleton elastoplastic;\n"
            "constitutiveLaw { type DruckerPrager; E 1e5; nu 0.3; phi 30; c 0; psi 0; }\n"
            "mobileSoil { beta 0.1; initialStress geostatic; }\n");
    const auto r = run(c);
    INFO(r.output);
    REQUIRE(r.exitCode == 0);
    CHECK_THAT(r.output, Contains("contact within 0.75 dp"));
    int times = 0;
    for (int k = 1; k <= 12; ++k) {
        const auto s = soilAt(c, timeName(0.1 * k));
        Real gap = 1;  // the least distance of a soil centre to the floor or a side, in dp
        for (const auto& x : s.x) gap = std::min({gap, x[1] / dp, x[0] / dp, (W - x[0]) / dp});
        INFO("t = " << 0.1 * k);
        CHECK(gap > 0.05);
        ++times;
    }
    CHECK(times == 12);
}

TEST_CASE("mobile soil: a restart equals an uninterrupted run, also during a surcharge's ramp", "[soil][mobile][restart]") {
    // Settling from zero stress (every field changes), and a load still rising at the restart.
    for (const char* start : {"initialStress zero;", "initialStress geostatic; surcharge 2000; surchargeRamp 0.015;"}) {
        DYNAMIC_SECTION(start) {
            LayerCase k;
            k.law = "type DruckerPrager; E 1e6; nu 0.3; phi 30; c 0;";
            k.mobileSoil = start;
            k.endTime = 0.02;
            k.writeInterval = 0.01;
            TempDir whole("soilRestartWhole"), parts("soilRestartParts");
            writeLayerCase(whole, k);
            REQUIRE(run(whole).exitCode == 0);
            LayerCase first = k;
            first.endTime = 0.01;
            writeLayerCase(parts, first);
            REQUIRE(run(parts).exitCode == 0);
            writeLayerCase(parts, k);
            const auto r = run(parts, false);
            INFO(r.output);
            REQUIRE(r.exitCode == 0);
            CHECK_THAT(r.output, Contains("(restart)"));
            CHECK(parts.read("0.02/solid") == whole.read("0.02/solid"));
            CHECK(whole.read("0.02/solid") != whole.read("0/solid"));
        }
    }
}

TEST_CASE("mobile soil: a surcharge on the surface is carried at every depth, sigma_v = q + rho_d g z", "[soil][mobile][physics]") {
    // From zero stress, damped, as the weight alone above: the stress below
    // comes from the top row's load only, through the stress divergence.
    TempDir c("soilSurcharge");
    LayerCase k;
    const Real q = 2000;  // three times the layer's own weight at the floor
    k.mobileSoil = "initialStress zero; damping 1000; surcharge 2000;";
    k.endTime = 0.2;
    writeLayerCase(c, k);
    const auto r = run(c);
    INFO(r.output);
    REQUIRE(r.exitCode == 0);
    CHECK_THAT(r.output, Contains("surcharge 2000 Pa"));
    auto s = soilAt(c, timeName(k.endTime));
    const auto& syy = s.field("stressYY");
    const auto& load = s.field("surcharge");
    Real top = 0;
    for (const auto& x : s.x) top = std::max(top, x[1]);
    top += k.dp / 2;
    int checked = 0;
    Real force = 0, deepest = 0;
    for (std::size_t i = 0; i < s.size(); ++i) {
        force += s.m[i] * load[i];
        if (load[i] > 0) deepest = std::max(deepest, top - s.x[i][1]);
        const Real z = top - s.x[i][1];
        if (z < 0.25 * k.height || z > 0.85 * k.height) continue;
        INFO("depth " << z);
        CHECK(syy[i] == Approx(-(q + k.rhoDry * g0 * z)).epsilon(0.02));
        ++checked;
    }
    CHECK(force == Approx(q * k.width));  // q over the surface, per unit depth
    CHECK(deepest < 3 * k.dp);            // spread over the top rows only
    CHECK(checked > 50);
}

TEST_CASE("mobile soil: bad input names the file, the entry and the choices", "[soil][mobile][input]") {
    auto err = [](const std::string& text) {
        return std::string(testsupport::errorOf([&] { SkeletonProperties::read(Dictionary::fromString(text, "constant/soilProperties")); }).what());
    };
    CHECK_THAT(err("skeleton elastoplastic;"), Contains("constitutiveLaw") && Contains("soilProperties"));
    CHECK_THAT(err("skeleton moving;"), Contains("fixed") && Contains("elastoplastic"));
    CHECK_THAT(err("skeleton elastoplastic; constitutiveLaw { type MohrCoulomb; }"), Contains("DruckerPrager") && Contains("linearElastic"));
    CHECK_THAT(err("constitutiveLaw { type DruckerPrager; E 1e6; nu 0.3; phi 30; c 0; }"), Contains("skeleton elastoplastic"));
    const std::string law = "skeleton elastoplastic; constitutiveLaw { type linearElastic; E 1e6; nu 0.3; }";
    CHECK_THAT(err(law + " mobileSoil { alpa 0.1; }"), Contains("alpa"));
    CHECK_THAT(err(law + " mobileSoil { wall sticky; }"), Contains("noSlip") && Contains("freeSlip") && Contains("Coulomb"));
    CHECK_THAT(err(law + " mobileSoil { wall Coulomb; }"), Contains("delta") && Contains("degrees"));
    CHECK_THAT(err(law + " mobileSoil { wall Coulomb; delta 95; }"), Contains("delta") && Contains("89"));
    CHECK_THAT(err(law + " mobileSoil { wall noSlip; delta 20; }"), Contains("delta") && Contains("Coulomb"));
    CHECK(SkeletonProperties::read(Dictionary::fromString(law + " mobileSoil { wall Coulomb; delta 20; }")).wallFriction == 20);
    CHECK_THAT(err(law + " mobileSoil { wallFrictionAngle 10; }"), Contains("wallFrictionAngle"));
    CHECK_THAT(err(law + " mobileSoil { artificialStress 2; }"), Contains("artificialStress"));
    CHECK_THAT(err(law + " mobileSoil { wallContact 1.5; }"), Contains("wallContact") && Contains("0.95"));
    CHECK_THAT(err(law + " mobileSoil { initialStress zero; K0 0.5; }"), Contains("geostatic"));
    CHECK_THAT(err(law + " mobileSoil { initialStress wet; }"), Contains("geostatic") && Contains("zero") && Contains("undrained"));
    CHECK_THAT(err(law + " mobileSoil 3;"), Contains("sub-dictionary"));
    CHECK_THAT(err(law + " mobileSoil { poreForce exact; }"), Contains("poreForce") && Contains("conservative") && Contains("interpolated"));
    CHECK_FALSE(SkeletonProperties::read(Dictionary::fromString(law)).conservativePoreForce);
    CHECK(SkeletonProperties::read(Dictionary::fromString(law + " mobileSoil { poreForce conservative; }")).conservativePoreForce);
    CHECK_THAT(err(law + " mobileSoil { surcharge -5; }"), Contains("surcharge"));
    CHECK_THAT(err(law + " mobileSoil { surchargeRamp 0.1; }"), Contains("surchargeRamp") && Contains("surcharge q;"));
    {  // the rise is half a cosine: its rate starts and ends at zero (a linear rise's kinks ring the layer)
        const auto sk = SkeletonProperties::read(Dictionary::fromString(law + " mobileSoil { surcharge 500; surchargeRamp 0.1; }"));
        CHECK(sk.surchargeFactor(0.05) == Approx(0.5));
        CHECK(sk.surchargeFactor(0.025) == Approx(0.5 * (1 - std::cos(M_PI / 4))));
        CHECK(sk.surchargeFactor(0.001) < 1e-3);  // linear: 0.01
        CHECK(1 - sk.surchargeFactor(0.099) < 1e-3);
        CHECK(sk.surchargeFactor(-1) == 0);
        CHECK(sk.surchargeFactor(0.2) == 1);
    }
    CHECK(SkeletonProperties::read(Dictionary::fromString("model improved;")).mobile == false);

    // An undrained start shares the weight with pore water: a dry soil has none.
    {
        TempDir c("dryUndrained");
        LayerCase k;
        k.mobileSoil = "initialStress undrained;";
        writeLayerCase(c, k);
        const auto r = run(c);
        CHECK(r.exitCode != 0);
        CHECK_THAT(r.output, Contains("soilProperties") && Contains("undrained") && Contains("pore water"));
    }
    // A surcharge acts along gravity: none in a case without it.
    {
        TempDir c("surchargeNoGravity");
        LayerCase k;
        k.mobileSoil = "initialStress zero; surcharge 100;";
        writeLayerCase(c, k);
        c.write("constant/g", gravity(0, 0));
        const auto r = run(c);
        CHECK(r.exitCode != 0);
        CHECK_THAT(r.output, Contains("soilProperties") && Contains("surcharge") && Contains("g = 0"));
    }
    // A misspelt key of the dry case's soilProperties stops the solver, naming it.
    {
        TempDir c("soilMobileTypo");
        LayerCase k;
        writeLayerCase(c, k);
        c.write("constant/soilProperties", c.read("constant/soilProperties") + "mobilSoil { damping 1; }\n");
        const auto r = run(c);
        CHECK(r.exitCode != 0);
        CHECK_THAT(r.output, Contains("mobilSoil") && Contains("soilProperties"));
    }
}
