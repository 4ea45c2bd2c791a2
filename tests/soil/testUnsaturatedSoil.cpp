// Partly saturated soil (MODEL.md §5-§6, issue 4): the laws of phase
// permeability and suction, their input errors, and a short absorption run
// into dry sand (the front advances; suction speeds it, phase permeability slows it).
#include "../solver/CaseFixture.hpp"
#include "../support/ErrorOf.hpp"

#include "sph/dictionary/Dictionary.hpp"
#include "sph/dictionary/InputError.hpp"
#include "sph/soil/UnsaturatedSoil.hpp"

#include <catch2/catch.hpp>

#include <map>
#include <regex>

using namespace sph;
using namespace sph::test;
using Catch::Matchers::Contains;

namespace {

// The paper's sand (MODEL.md §10), read as a case gives it.
UnsaturatedSoil paperSand() {
    return UnsaturatedSoil::read(Dictionary::fromString(
        "waterContent { thetaR 0.045; thetaS 0.43; }\npermeability { type vanGenuchtenMualem; psi 2.68; xi 0.5; }\n"
        "suction { type Hazen; C 1.5e-5; D10 3.84e-5; }\n", "constant/soilProperties"));
}

}  // namespace

TEST_CASE("normalised water content is clamped to [0, 1]", "[soil][unsaturated]") {
    const WaterRetention r{0.045, 0.430};
    CHECK(r.normalised(0.0) == 0);
    CHECK(r.normalised(0.045) == 0);
    CHECK(r.normalised(0.2375) == Approx(0.5).epsilon(1e-12));
    CHECK(r.normalised(0.430) == Approx(1));
    CHECK(r.normalised(0.485) == 1);  // saturated soil packs to n > thetaS
    CHECK(r.normalised(1.2) == 1);
}

TEST_CASE("van Genuchten-Mualem phase permeability", "[soil][unsaturated]") {
    const UnsaturatedSoil sand = paperSand();
    const PermeabilityLaw& k = *sand.permeability;
    CHECK(k.reducesFlow());
    CHECK(k.relative(1) == Approx(1).epsilon(1e-12));
    // Theta = 0.5: m = 1 - 1/2.68 = 0.626866; 0.5^(1/m) = 0.330968;
    // (1 - 0.330968)^m = 0.777282; 0.5^0.5 (1 - 0.777282)^2 = 0.0350747.
    CHECK(k.relative(0.5) == Approx(0.0350747).epsilon(1e-5));
    // Small Theta: k_r -> m^2 Theta^(xi + 2/m).
    const Real m = 1 - 1 / 2.68, T = 0.01;
    CHECK(k.relative(T) == Approx(m * m * std::pow(T, 0.5 + 2 / m)).epsilon(1e-3));
    // Monotone, and floored at minRelative's default 1e-9 (the drag rate stays finite as Theta -> 0).
    Real last = 0;
    for (Real T2 = 0.01; T2 <= 1; T2 += 0.01) {
        CHECK(k.relative(T2) > last);
        last = k.relative(T2);
    }
    CHECK(k.relative(0) == 1e-9);
    CHECK(std::isfinite(1 / k.relative(0)));
    // The loop the solver calls (on each thread's share) divides each rate by k_r of its own Theta.
    const std::vector<Real> Theta{0, 0.5, 1};
    std::vector<Real> rate{2, 2, 2};
    k.divideRates(Theta.data(), rate.data(), rate.size());
    CHECK(rate[0] == Approx(2 / 1e-9));
    CHECK(rate[1] == Approx(2 / 0.0350747).epsilon(1e-5));
    CHECK(rate[2] == Approx(2));
    const UnsaturatedSoil absolute = UnsaturatedSoil::read(Dictionary::fromString("waterContent { thetaR 0; thetaS 0.4; }\n"));
    REQUIRE(absolute.permeability);
    CHECK_FALSE(absolute.reducesFlow());
    CHECK(absolute.permeability->relative(0) == 1);
    CHECK(absolute.permeability->relative(0.3) == 1);
}

TEST_CASE("Hazen suction", "[soil][unsaturated]") {
    const UnsaturatedSoil sand = paperSand();
    const SuctionLaw& s = *sand.suction;
    const Real rhoG = 1000 * 9.81;
    // MODEL.md §6: h_c = (C/D10)(1 - n)/n = 0.415 m at n = 0.485.
    CHECK(s.suction(rhoG, 0.485, 0) == Approx(rhoG * 0.414788).epsilon(1e-5));
    CHECK(s.suction(rhoG, 1, 0) == 0);  // free liquid
    CHECK(s.suction(rhoG, 0.485, 1) == 0);
    CHECK(s.suction(rhoG, 0.485, 0.25) == Approx(0.75 * s.suction(rhoG, 0.485, 0)));
    // The loop the solver calls: S(n_i, Theta_i) and the dry pull S(n_i, 0).
    const std::vector<Real> n{0.485, 0.3, 1}, Theta{0.25, 0, 0};
    std::vector<Real> S(3), dry(3);
    s.suctions(rhoG, n.data(), Theta.data(), S.data(), dry.data(), S.size());
    CHECK(S[0] == Approx(0.75 * rhoG * 0.414788).epsilon(1e-5));
    CHECK(dry[0] == Approx(rhoG * 0.414788).epsilon(1e-5));
    CHECK(S[1] == Approx(rhoG * 1.5e-5 / 3.84e-5 * 0.7 / 0.3));
    CHECK(S[2] == 0);
    const UnsaturatedSoil none = UnsaturatedSoil::read(Dictionary::fromString("waterContent { thetaR 0; thetaS 0.4; }\n"));
    REQUIRE(none.suction);
    CHECK_FALSE(none.suctionActs());
    CHECK(none.suction->suction(rhoG, 0.485, 0) == 0);
}

TEST_CASE("unsaturated soil input errors name the line and the choices", "[soil][unsaturated][input]") {
    auto read = [](const std::string& text) { return UnsaturatedSoil::read(Dictionary::fromString(text, "constant/soilProperties")); };
    SECTION("suction needs the water content parameters") {
        const InputError e = testsupport::errorOf([&] { read("model improved;\nsuction { type Hazen; C 1.5e-5; D10 3.84e-5; }\n"); });
        CHECK(e.line() == 2);
        CHECK_THAT(e.what(), Contains("waterContent"));
    }
    SECTION("an unknown permeability model lists the valid ones") {
        const InputError e = testsupport::errorOf([&] { read("waterContent { thetaR 0.045; thetaS 0.43; }\npermeability { type brooksCorey; }\n"); });
        CHECK(e.line() == 2);
        CHECK_THAT(e.what(), Contains("absolute") && Contains("vanGenuchtenMualem"));
    }
    SECTION("thetaS must exceed thetaR") {
        const InputError e = testsupport::errorOf([&] { read("waterContent { thetaR 0.3; thetaS 0.2; }\n"); });
        CHECK(e.line() == 1);
    }
    SECTION("a misspelt coefficient is caught even when the model is off") {
        const InputError e = testsupport::errorOf([&] { read("waterContent { thetaR 0.045; thetaS 0.43; }\nsuction { type none; D1O 3.84e-5; }\n"); });
        CHECK_THAT(e.what(), Contains("D1O"));
    }
    SECTION("the paper's parameters read back") {
        const UnsaturatedSoil u = read("waterContent { thetaR 0.045; thetaS 0.43; }\npermeability { type vanGenuchtenMualem; psi 2.68; xi 0.5; }\n"
                                       "suction { type Hazen; C 1.5e-5; D10 3.84e-5; }\n");
        CHECK(u.active());
        CHECK_THAT(u.summary(), Contains("van Genuchten-Mualem (psi 2.68, xi 0.5") && Contains("Hazen (C 1.5e-05 m^2, D10 3.84e-05 m)"));
    }
}

namespace {

// The partly saturated cases' schemes: suction needs the volume form.
void writeSuctionSchemes(const TempDir& c, const std::string& extra = "") {
    c.write("system/sphSchemes", header("sphSchemes") + "kernel WendlandC2;\ndensityDiffusion { type Fourtakas; delta 0.1; }\n"
                                 "viscosity { type laminarArtificial; alpha 0.02; }\npressureGradient volume;\n" + extra);
}

// sphFill, then soilWaterSph, in case c (logs log.fill and log): the system() status.
int fillAndSolve(const TempDir& c) {
    const std::string cmd = "cd '" + c.str() + "' && env " + defaultThreads() + " '" SPH_BIN_DIR "/sphFill' > log.fill 2>&1 && env " +
                            defaultThreads() + " '" SPH_BIN_DIR "/soilWaterSph' > log 2>&1";
    return std::system(cmd.c_str());
}

struct AbsorptionResult {
    int exitCode = -1;
    Real frontDepth = 0;   // soil surface - lowest liquid edge
    Real minSpacing = 1e9; // closest pair of liquid particles / dp
    bool finite = true;
    std::string log;
    std::string liquidFile;  // the end time folder's liquid file, byte for byte
};

// 40 mm of dry sand (n 0.485, K 5.5e-5 m/s) under 30 mm of water, periodic slice
// 10 particles wide at dp 2 mm, run for `endTime`.
AbsorptionResult absorption(const std::string& permeability, const std::string& suction, Real endTime,
                            const std::string& extraSchemes = "") {
    TempDir c("absorption");
    const Real dp = 0.002, W = 0.02, Hs = 0.04;
    c.write("system/fillDict", header("fillDict") + "dimension 2;\ndp 0.002;\nregions\n{\n"
            "floor { shape box; min (0 -0.006); max (0.02 0); phase wall; mode fill; }\n"
            "sand { shape box; min (0 0); max (0.02 0.04); phase solid; mode fill; porosity 0.485; soilDensity 2560; hydraulicConductivity 5.5e-5; }\n"
            "water { shape box; min (0 0.04); max (0.02 0.07); phase liquid; mode fill; hydrostatic yes; }\n}\n");
    ControlDict cd;
    cd.endTime = endTime;
    cd.writeInterval = endTime;
    cd.deltaT = 1e-5;
    cd.logInterval = 100000;
    cd.application = "soilWaterSph";
    c.write("system/controlDict", cd.text());
    writeSuctionSchemes(c, extraSchemes);
    c.write("constant/liquidProperties", liquidProperties(1000, 1e-3, 10));
    c.write("constant/g", gravity(0, -9.81));
    c.write("constant/domain", header("domain") + "min (0 -0.006);\nmax (0.02 0.1);\nperiodic (x);\n");
    c.write("constant/soilProperties", header("soilProperties") + "model improved;\nwaterContent { thetaR 0.045; thetaS 0.43; }\n"
            "permeability { type " + permeability + "; psi 2.68; xi 0.5; }\nsuction { type " + suction + "; C 1.5e-5; D10 3.84e-5; }\n");
    AbsorptionResult r;
    const int status = fillAndSolve(c);
    r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    r.log = fs::exists(c / "log") ? c.read("log") : c.read("log.fill");
    if (r.exitCode != 0) return r;
    Particles<2> p;
    std::ostringstream t;
    t << endTime;
    readTimeFolder<2>((c / t.str()).string(), p);
    r.liquidFile = c.read(t.str() + "/liquid");
    Real lowest = 1;
    const auto& L = p.liquid;
    for (std::size_t i = 0; i < L.size(); ++i) {
        r.finite = r.finite && L.x[i].allFinite() && std::isfinite(L.p[i]);
        lowest = std::min(lowest, L.x[i][1] - 0.5 * std::sqrt(L.m[i] / L.rho[i]));
        for (std::size_t j = i + 1; j < L.size(); ++j) {
            Real dx = std::abs(L.x[i][0] - L.x[j][0]);
            dx = std::min(dx, W - dx);
            r.minSpacing = std::min(r.minSpacing, std::hypot(dx, L.x[i][1] - L.x[j][1]) / dp);
        }
    }
    r.frontDepth = Hs - lowest;
    return r;
}

}  // namespace

TEST_CASE("water absorption into dry sand: the front advances, suction speeds it, phase permeability slows it (C5, C6)",
          "[soil][unsaturated][physics]") {
    // Green-Ampt at t = 1.5 s: 3.3 mm without suction, 12.4 mm with it (dTheta = n, 30 mm pond).
    const Real endTime = 1.5;
    const auto none = absorption("absolute", "none", endTime);
    const auto hazen = absorption("absolute", "Hazen", endTime);
    const auto phase = absorption("vanGenuchtenMualem", "Hazen", endTime);
    for (const auto* r : {&none, &hazen, &phase}) {
        INFO(r->log.substr(r->log.size() > 2000 ? r->log.size() - 2000 : 0));
        REQUIRE(r->exitCode == 0);
        CHECK(r->finite);
        CHECK(r->minSpacing > 0.4);  // no clumping
    }
    INFO("front depth [mm]: none " << 1e3 * none.frontDepth << ", suction " << 1e3 * hazen.frontDepth << ", phase + suction "
                                   << 1e3 * phase.frontDepth);
    CHECK(none.frontDepth > 0.5 * 0.002);
    CHECK(hazen.frontDepth > 1.5 * none.frontDepth);
    CHECK(phase.frontDepth < 0.9 * hazen.frontDepth);
}

TEST_CASE("moist sand at rest (saturation 0.5): its water stays, held by suction alone, at its own bulk density",
          "[soil][unsaturated][physics]") {
    // 40 mm of the paper's sand, half its pores filled (theta 0.2425, Theta 0.51),
    // no free water: h_c = 0.415 m is ten times the layer, so suction holds the
    // water and k_r = 0.03 leaves it K k_r ~ 2e-6 m/s to drain under gravity.
    TempDir c("moistSand");
    const Real n = 0.485, S = 0.5, theta = S * n, rho0 = 1000, g = 9.81, hc = 1.5e-5 / 3.84e-5 * (1 - n) / n;
    c.write("system/fillDict", header("fillDict") + "dimension 2;\ndp 0.002;\nregions\n{\n"
            "floor { shape box; min (0 -0.006); max (0.02 0); phase wall; mode fill; }\n"
            "sand { shape box; min (0 0); max (0.02 0.04); phase solid; mode fill; porosity 0.485; soilDensity 2560; hydraulicConductivity 5.5e-5; }\n"
            "water { shape box; min (0 0); max (0.02 0.04); phase liquid; mode fill; saturation 0.5; }\n}\n");
    ControlDict cd;
    cd.endTime = 0.1;
    cd.writeInterval = 0.1;
    cd.deltaT = 1e-5;
    cd.logInterval = 100000;
    cd.application = "soilWaterSph";
    c.write("system/controlDict", cd.text());
    writeSuctionSchemes(c);
    c.write("constant/liquidProperties", liquidProperties(rho0, 1e-3, 10));
    c.write("constant/g", gravity(0, -g));
    c.write("constant/domain", header("domain") + "min (0 -0.006);\nmax (0.02 0.06);\nperiodic (x);\n");
    c.write("constant/soilProperties", header("soilProperties") + "model improved;\nadaptiveSmoothing yes;\nwaterContent { thetaR 0.045; thetaS 0.43; }\n"
            "permeability { type vanGenuchtenMualem; psi 2.68; xi 0.5; }\nsuction { type Hazen; C 1.5e-5; D10 3.84e-5; }\n");
    const int status = fillAndSolve(c);
    const std::string log = fs::exists(c / "log") ? c.read("log") : c.read("log.fill");
    INFO(log);
    REQUIRE(WIFEXITED(status));
    REQUIRE(WEXITSTATUS(status) == 0);
    Particles<2> p;
    readTimeFolder<2>((c / "0.1").string(), p);
    const auto& L = p.liquid;
    REQUIRE(L.size() == 200);
    const auto& wc = L.extra.at("waterContent");
    Real vMax = 0, pMin = 1e9, pMax = -1e9, worstRho = 0, worstTheta = 0, yMax = -1;
    for (std::size_t i = 0; i < L.size(); ++i) {
        vMax = std::max(vMax, L.v[i].norm());
        pMin = std::min(pMin, L.p[i]);
        pMax = std::max(pMax, L.p[i]);
        yMax = std::max(yMax, L.x[i][1]);
        // Away from the layer's top and floor (the kernel sums are cut there):
        if (L.x[i][1] > 0.008 && L.x[i][1] < 0.032) {
            worstTheta = std::max(worstTheta, std::abs(wc[i] / theta - 1));
            worstRho = std::max(worstRho, std::abs(L.rho[i] / (rho0 * wc[i]) - 1));  // n rho0 at the start was twice it
        }
    }
    INFO("max speed " << vMax << " m/s, p in [" << pMin << ", " << pMax << "] Pa, rho/(rho0 theta) off by " << worstRho
                      << ", theta/(S n) off by " << worstTheta);
    CHECK(vMax < 1e-3);
    CHECK(yMax < 0.04);                           // no water climbed out of the sand
    CHECK(pMax <= 0);                             // no EOS pressure in half-filled pores
    CHECK(pMin >= -1.02 * rho0 * g * hc);         // and no tension beyond the dry sand's suction
    CHECK(worstTheta < 0.02);
    CHECK(worstRho < 0.05);  // 0.032 measured after 0.1 s (the continuity density's drift); the saturated start's n rho0 is 1.0 off
}

TEST_CASE("soilWaterSph: the neighbour-list skin does not change the result", "[soil][unsaturated]") {
    // Periodic slice (wraps force rebuilds), adaptive h (the default), suction: the
    // list kept for several steps gives the same bytes as one rebuilt every step.
    const auto rebuilt = absorption("absolute", "Hazen", 0.1, "neighbourSkin 0;\n");
    const auto kept = absorption("absolute", "Hazen", 0.1, "neighbourSkin 0.2;\n");
    REQUIRE(rebuilt.exitCode == 0);
    REQUIRE(kept.exitCode == 0);
    REQUIRE(!rebuilt.liquidFile.empty());
    CHECK(rebuilt.liquidFile == kept.liquidFile);
    std::smatch m0, m1;
    REQUIRE(std::regex_search(rebuilt.log, m0, std::regex(R"(Steps (\d+),[^\n]*\nNeighbour list: (\d+) builds)")));
    REQUIRE(std::regex_search(kept.log, m1, std::regex(R"(Steps (\d+),[^\n]*\nNeighbour list: (\d+) builds)")));
    CHECK(std::stol(m0[2]) > std::stol(m0[1]));      // skin 0: every step
    CHECK(3 * std::stol(m1[2]) < std::stol(m1[1]));  // skin 0.2: kept for several steps
}

namespace {

// The fallingHead tutorial's sample (L = 0.04 m, head 0.1 m, a = A, dp 2 mm,
// K = 1e-2 m/s), saturated with spread pore water and liquidDensity summation.
// `domain` is constant/domain's body; soilProperties gets `extraSoil`.
void writeFallingHead(const TempDir& c, Real n, Real endTime, Real c0, Real below, const std::string& domain,
                      const std::string& extraSoil, Real K = 1e-2) {
    std::ostringstream fill;
    fill << header("fillDict") << "dimension 2;\ndp 0.002;\nregions\n{\n"
         << "sample { shape box; min (0 " << -below << "); max (0.02 0.04); phase solid; mode fill; porosity " << n
         << "; soilDensity 2560; hydraulicConductivity " << K << "; }\n"
         << "water { shape box; min (0 " << -below << "); max (0.02 0.1); phase liquid; mode fill; hydrostatic yes; poreWater spread; }\n}\n";
    c.write("system/fillDict", fill.str());
    ControlDict cd;
    cd.endTime = endTime;
    cd.writeInterval = endTime;
    cd.deltaT = 1e-5;
    cd.logInterval = 100000;
    cd.extra = "functions { standpipe { type waterLevel; min (0 0.04); max (0.02 0.16); writeControl runTime; writeInterval 0.005; } }\n";
    cd.application = "soilWaterSph";
    c.write("system/controlDict", cd.text());
    writeSuctionSchemes(c);
    c.write("constant/liquidProperties", liquidProperties(1000, 1e-3, c0));
    c.write("constant/g", gravity(0, -9.81));
    c.write("constant/domain", header("domain") + domain);
    std::ostringstream soil;
    soil << header("soilProperties") << "model improved;\nliquidDensity summation;\nwaterContent { thetaR 0; thetaS " << n << "; }\n" << extraSoil;
    c.write("constant/soilProperties", soil.str());
}

// Runs sphFill, soilWaterSph and sphFallingHead over [t1, t2]: K measured (NaN if a step failed).
Real measuredK(const TempDir& c, Real t1, Real t2) {
    const std::string env = "env " + defaultThreads() + " ";
    std::ostringstream cmd;
    cmd << "cd '" << c.str() << "' && " << env << "'" SPH_BIN_DIR "/sphFill' > log.fill 2>&1 && " << env << "'" SPH_BIN_DIR
        << "/soilWaterSph' > log 2>&1 && '" SPH_BIN_DIR "/sphFallingHead' -func standpipe -L 0.04 -t1 " << t1 << " -t2 " << t2
        << " -input 1e-2 > log.fh 2>&1";
    const int status = std::system(cmd.str().c_str());
    const int code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    INFO((fs::exists(c / "log") ? c.read("log") : std::string()) + (fs::exists(c / "log.fh") ? c.read("log.fh") : std::string()));
    CHECK(code == 0);
    if (code != 0) return std::nan("");
    const std::string out = c.read("log.fh");
    const auto at = out.find("\nK = ");
    REQUIRE(at != std::string::npos);
    return std::strtod(out.c_str() + at + 5, nullptr);
}

}  // namespace

TEST_CASE("falling-head regression: K from the standpipe level within 5 % at n = 0.5 (check C3)", "[soil][physics][fallingHead]") {
    // Fixed h, no outflow buffer, c0 20: K over 0.1 ... 0.5 s (a 10 % head fall).
    TempDir c("fallingHead");
    writeFallingHead(c, 0.5, 0.5, 20, 0, "min (0 0);\nmax (0.02 0.16);\nperiodic (x);\noutflow (ymin);\n", "adaptiveSmoothing no;\n");
    const Real K = measuredK(c, 0.1, 0.5);
    INFO("K measured " << K);
    CHECK(std::abs(K / 1e-2 - 1) <= 0.05);
}

TEST_CASE("falling-head regression at n = 0.1 with the outflow buffer: K within 5 % (check C3)", "[soil][physics][fallingHead]") {
    // The tutorial's setting at its lowest porosity: adaptive h (the pore water
    // is 3.2 dp apart), c0 10, the soil and its water running 0.02 m on below
    // the outlet into the buffer. Without the buffer (and with the porosity
    // averaged over the pair-mean h) this sample gave K from -13 % to +51 %.
    TempDir c("fallingHeadBuffer");
    writeFallingHead(c, 0.1, 1.0, 10, 0.02,
                     "min (0 -0.02);\nmax (0.02 0.16);\nperiodic (x);\noutflow (ymin);\noutflowBuffer 0.02;\n", "");
    const Real K = measuredK(c, 0.2, 1.0);
    INFO("K measured " << K);
    CHECK(std::abs(K / 1e-2 - 1) <= 0.05);
}

TEST_CASE("outflowBuffer: input errors name constant/domain and the entry", "[soil][input]") {
    auto runWith = [](const std::string& domain, const std::string& extraLiquidOnly) {
        TempDir c("bufferError");
        writeFallingHead(c, 0.4, 0.01, 10, 0, domain, "");
        if (!extraLiquidOnly.empty()) {
            c.write("system/fillDict", extraLiquidOnly);
            c.write("system/sphSchemes", header("sphSchemes") + "kernel WendlandC2;\n");  // the liquid model's symmetric form
        }
        const std::string cmd = "cd '" + c.str() + "' && '" SPH_BIN_DIR "/sphFill' > log.fill 2>&1; env " + defaultThreads() + " '" SPH_BIN_DIR
                                "/soilWaterSph' > log 2>&1";
        const int status = std::system(cmd.c_str());
        return std::make_pair(WIFEXITED(status) ? WEXITSTATUS(status) : -1, c.read("log"));
    };
    const std::string box = "min (0 0);\nmax (0.02 0.16);\nperiodic (x);\n";
    {
        const auto [code, log] = runWith(box + "outflowBuffer 0.02;\n", "");
        CHECK(code == 1);
        CHECK_THAT(log, Contains("constant/domain") && Contains("outflowBuffer") && Contains("needs an outflow face"));
    }
    {
        const auto [code, log] = runWith(box + "outflow (ymin);\noutflowBuffer -0.01;\n", "");
        CHECK(code == 1);
        CHECK_THAT(log, Contains("outflowBuffer") && Contains("positive length"));
    }
    {
        const auto [code, log] = runWith(box + "outflow (ymin);\noutflowBuffer 0.1;\n", "");
        CHECK(code == 1);
        CHECK_THAT(log, Contains("outflowBuffer") && Contains("less than half the domain"));
    }
    {
        // No soil and the symmetric pressure form: the liquid model runs, and it has no buffer.
        const auto [code, log] = runWith(box + "outflow (ymin);\noutflowBuffer 0.02;\n",
                                         header("fillDict") + "dimension 2;\ndp 0.002;\nregions\n{\n"
                                         "water { shape box; min (0 0); max (0.02 0.1); phase liquid; mode fill; hydrostatic yes; }\n}\n");
        CHECK(code == 1);
        CHECK_THAT(log, Contains("constant/domain") && Contains("outflowBuffer") && Contains("no solid particles"));
    }
}

TEST_CASE("soilWaterSph: the time step does not shrink when K drops by 100x (exact drag)", "[soil][fallingHead]") {
    // The falling-head sample at n = 0.4 for 0.02 s with K = 1e-2 and 1e-4 m/s:
    // n g/K = 392 and 39,240 1/s. An explicit drag would need dt < 2/(n g/K),
    // 5.1e-5 s at K = 1e-4, below the acoustic step (7.5e-5 s) that both runs take.
    std::map<Real, std::string> logs;
    for (Real K : {1e-2, 1e-4}) {
        TempDir c("stepVsK");
        writeFallingHead(c, 0.4, 0.02, 10, 0.02,
                         "min (0 -0.02);\nmax (0.02 0.16);\nperiodic (x);\noutflow (ymin);\noutflowBuffer 0.02;\n", "", K);
        const std::string cmd = "cd '" + c.str() + "' && '" SPH_BIN_DIR "/sphFill' > log.fill 2>&1 && env " + defaultThreads() + " '" SPH_BIN_DIR
                                "/soilWaterSph' > log 2>&1";
        const int status = std::system(cmd.c_str());
        INFO(c.read("log"));
        REQUIRE(WIFEXITED(status));
        REQUIRE(WEXITSTATUS(status) == 0);
        logs[K] = c.read("log");
    }
    auto steps = [](const std::string& log) {
        std::smatch m;
        REQUIRE(std::regex_search(log, m, std::regex(R"(Steps (\d+),)")));
        return std::stol(m[1]);
    };
    const std::regex limited(R"(deltaT = \S+ +\(limited by (\w+)\))");
    for (const auto& [K, log] : logs) {
        INFO("K = " << K);
        long lines = 0, acoustic = 0;
        for (auto it = std::sregex_iterator(log.begin(), log.end(), limited); it != std::sregex_iterator(); ++it, ++lines)
            acoustic += (*it)[1] == "acoustic";
        CHECK(lines > 0);
        CHECK(acoustic == lines);  // every logged step is the acoustic (CFL) one, not a drag limit
    }
    const long s2 = steps(logs[1e-2]), s4 = steps(logs[1e-4]);
    INFO("steps: K = 1e-2 " << s2 << ", K = 1e-4 " << s4);
    CHECK(std::abs(double(s4) / double(s2) - 1) < 0.02);
    CHECK(0.02 / double(s4) > 2 / (0.4 * 9.81 / 1e-4));  // the mean step exceeds the explicit drag limit
}
