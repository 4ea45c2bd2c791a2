// The pressure-implicit seepage path (seepageSph, issue 16): its linear solve
// and ponds, the falling-head and constant-head tests at the real sand's K on
// samples the tutorials do not use, restarts, and the cases it refuses.
#include "../solver/CaseFixture.hpp"
#include "sph/seepage/HeadSolver.hpp"
#include "sph/seepage/PondLevels.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <regex>
#include <sstream>

using namespace sph;
using namespace sph::test;
using Catch::Matchers::Contains;

namespace {

// A falling-head permeameter slice (JIS A 1218): a sample of length L under a
// standpipe of its own cross-section up to H, outlet at y = 0, the soil running
// 0.02 m on below into the outflow buffer; endTime = endFraction L/K.
struct SeepageCase {
    Real n = 0.3, K = 5.5e-5, L = 0.04, H = 0.1, dp = 0.001;
    Real endFraction = 0.25;
    Real writeFraction = 1;     // writeInterval / endTime
    Real fixedEndTime = 0;      // when > 0, the endTime instead of endFraction L/K
    std::string solution;       // system/sphSolution's body (none when empty)
    std::string soil;           // constant/soilProperties' body
    std::string domain = "outflow (ymin);\noutflowBuffer 0.02;\n";
    Real endTime() const { return fixedEndTime > 0 ? fixedEndTime : endFraction * L / K; }
};

void writeSeepageCase(const TempDir& c, const SeepageCase& k) {
    std::ostringstream fill, cd, dom;
    fill.precision(17);
    cd.precision(17);
    fill << header("fillDict") << "dimension 2;\ndp " << k.dp << ";\nregions\n{\n"
         << "sample { shape box; min (0 -0.02); max (0.02 " << k.L << "); phase solid; mode fill; porosity " << k.n
         << "; soilDensity 2560; hydraulicConductivity " << k.K << "; }\n"
         << "water { shape box; min (0 -0.02); max (0.02 " << k.H << "); phase liquid; mode fill; hydrostatic yes; poreWater spread; }\n}\n";
    c.write("system/fillDict", fill.str());
    const Real T = k.endTime();
    cd << header("controlDict") << "application seepageSph;\nstartFrom latestTime;\nstartTime 0;\nendTime " << T
       << ";\ndeltaT 1;\nadjustTimeStep yes;\nmaxCo 0.25;\nwriteControl adjustableRunTime;\nwriteInterval " << k.writeFraction * T
       << ";\nwriteFormat binary;\nlogInterval 10;\nfunctions { standpipe { type waterLevel; min (0 " << k.L + 0.01 << "); max (0.02 "
       << 1.6 * k.H << "); writeControl runTime; writeInterval " << T / 200 << "; } }\n";
    c.write("system/controlDict", cd.str());
    c.write("system/sphSchemes", header("sphSchemes") + "kernel WendlandC2;\n");
    if (!k.solution.empty()) c.write("system/sphSolution", header("sphSolution") + k.solution);
    c.write("constant/liquidProperties", header("liquidProperties") + "rho0 1000;\nmu 1e-3;\n");
    c.write("constant/g", gravity(0, -9.81));
    dom << header("domain") << "min (0 -0.02);\nmax (0.02 " << 1.6 * k.H << ");\nperiodic (x);\n" << k.domain;
    c.write("constant/domain", dom.str());
    c.write("constant/soilProperties", header("soilProperties") + k.soil);
}

// sphFallingHead over the last four fifths of the run: K measured, NaN when a step failed.
Real fallingHeadK(const TempDir& c, const SeepageCase& k) {
    const auto r = runFilledCase(c.path(), "seepageSph");
    INFO(r.output);
    REQUIRE(r.exitCode == 0);
    std::ostringstream cmd;
    cmd.precision(17);
    cmd << "cd '" << c.str() << "' && '" SPH_BIN_DIR "/sphFallingHead' -func standpipe -L " << k.L << " -t1 " << 0.2 * k.endTime()
        << " -t2 " << k.endTime() << " -input " << k.K << " > log.fh 2>&1";
    REQUIRE(std::system(cmd.str().c_str()) == 0);
    const std::string out = c.read("log.fh");
    const auto at = out.find("\nK = ");
    REQUIRE(at != std::string::npos);
    return std::strtod(out.c_str() + at + 5, nullptr);
}

}  // namespace

TEST_CASE("head solve: conjugate gradient gives a 1D Laplacian's linear head, and a converged guess costs no iteration", "[seepage][unit]") {
    // -H_{k-1} + 2 H_k - H_{k+1} = 0, H_0 = 0 and H_{n+1} = 1 (in the right-hand side).
    const int n = 50;
    std::vector<MatrixEntry> A;
    std::vector<Real> b(n, 0), x(n, 0);
    for (int k = 0; k < n; ++k) {
        A.push_back({k, k, 2});
        if (k > 0) A.push_back({k, k - 1, -1});
        if (k + 1 < n) A.push_back({k, k + 1, -1});
    }
    b[n - 1] = 1;
    for (const char* pre : {"incompleteCholesky", "diagonal"}) {
        SeepageControls c;
        c.preconditioner = pre;
        std::fill(x.begin(), x.end(), 0);
        const SolveReport r = solveHead(n, A, b, x, c);
        CHECK(r.converged);
        for (int k = 0; k < n; ++k) CHECK(x[k] == Approx(Real(k + 1) / (n + 1)).margin(1e-8));
        const SolveReport again = solveHead(n, A, b, x, c);
        CHECK(again.iterations == 0);
        CHECK_THAT(again.line(pre), Contains("Solving for head") && Contains("No Iterations 0"));
    }
}

TEST_CASE("ponds: each connected free surface is one level, the mean of its particles' tops", "[seepage][unit]") {
    // Particles 0-2 touch, 3-4 touch, 5 is not on a surface.
    const std::vector<char> surface{1, 1, 1, 1, 1, 0};
    const std::vector<Real> top{1.0, 1.2, 1.1, 3.0, 3.4, 9.0};
    const std::vector<std::vector<std::size_t>> nb{{1}, {0, 2}, {1, 5}, {4}, {3}, {2}};
    const Ponds p = findPonds(surface, top, [&](std::size_t i, auto&& visit) { for (auto j : nb[i]) visit(j); });
    REQUIRE(p.level.size() == 2);
    CHECK(p.id[0] == p.id[1]);
    CHECK(p.id[1] == p.id[2]);
    CHECK(p.id[3] == p.id[4]);
    CHECK(p.id[0] != p.id[3]);
    CHECK(p.id[5] == -1);
    CHECK(p.level[std::size_t(p.id[0])] == Approx(1.1));
    CHECK(p.level[std::size_t(p.id[3])] == Approx(3.2));
}

// The issue asks 5 %; these samples measured +0.1 % and -0.4 % (dp 1 mm): 2 % catches a regression.
TEST_CASE("seepageSph: falling head at the real sand's K within 2 %, in steps set by the flow", "[seepage][physics]") {
    SECTION("n 0.3, K 5.5e-5 m/s, the tutorial's sample") {
        SeepageCase k;
        TempDir c("seepageFallingHead");
        writeSeepageCase(c, k);
        const Real K = fallingHeadK(c, k);
        INFO("K measured " << K);
        CHECK(std::abs(K / k.K - 1) <= 0.02);
        // 182 s of seepage: the weakly compressible solver took 2.4 million acoustic steps of 7.5e-5 s.
        const std::string log = c.read("log");
        CHECK_THAT(log, Contains("limited by advective") && Contains("ICPCG:  Solving for head"));
        std::smatch m;
        REQUIRE(std::regex_search(log, m, std::regex("Steps ([0-9]+),")));
        CHECK(std::stol(m[1]) < 500);
    }
    SECTION("3D: n 0.3, a 0.01 x 0.01 m column, periodic across, dp 2 mm") {
        SeepageCase k;
        TempDir c("seepageFallingHead3D");
        writeSeepageCase(c, k);
        c.write("system/fillDict", header("fillDict") + "dimension 3;\ndp 0.002;\nregions\n{\n"
                "sample { shape box; min (0 -0.02 0); max (0.01 0.04 0.01); phase solid; mode fill; porosity 0.3; "
                "soilDensity 2560; hydraulicConductivity 5.5e-5; }\n"
                "water { shape box; min (0 -0.02 0); max (0.01 0.1 0.01); phase liquid; mode fill; hydrostatic yes; poreWater spread; }\n}\n");
        c.write("constant/domain", header("domain") + "min (0 -0.02 0);\nmax (0.01 0.16 0.01);\nperiodic (x z);\noutflow (ymin);\noutflowBuffer 0.02;\n");
        c.write("constant/g", header("g") + "value (0 -9.81 0);\n");
        c.write("system/controlDict", std::regex_replace(std::regex_replace(c.read("system/controlDict"), std::regex("min \\(0 ([^ )]+)\\)"),
                                                                            "min (0 $1 0)"), std::regex("max \\(0.02 ([^ )]+)\\)"), "max (0.01 $1 0.01)"));
        const Real K = fallingHeadK(c, k);  // a = A: sphFallingHead's default ratio
        INFO("K measured " << K);
        CHECK(std::abs(K / k.K - 1) <= 0.02);
    }
    SECTION("n 0.15, K 2e-4 m/s, a 0.03 m sample under 0.08 m") {
        SeepageCase k;
        k.n = 0.15;
        k.K = 2e-4;
        k.L = 0.03;
        k.H = 0.08;
        TempDir c("seepageFallingHead2");
        writeSeepageCase(c, k);
        const Real K = fallingHeadK(c, k);
        INFO("K measured " << K);
        CHECK(std::abs(K / k.K - 1) <= 0.02);
    }
}

TEST_CASE("seepageSph: constant head, the steady flux q = K i within 2 %", "[seepage][physics]") {
    // A 0.035 m sample of n 0.25 under a reservoir held 0.09 m above the outlet.
    SeepageCase k;
    k.n = 0.25;
    k.L = 0.035;
    k.H = 0.09;
    k.endFraction = 0.01;
    k.solution = "freeWater { constantLevel yes; }\n";
    TempDir c("seepageConstantHead");
    writeSeepageCase(c, k);
    const auto r = runFilledCase(c.path(), "seepageSph");
    INFO(r.output);
    REQUIRE(r.exitCode == 0);
    std::smatch m;
    REQUIRE(std::regex_search(r.output, m, std::regex("Outlet: mean seepage velocity out q = (\\S+) m/s")));
    const Real q = std::stod(m[1]);
    REQUIRE(std::regex_search(r.output, m, std::regex("pond\\(s\\), level (\\S+) m")));
    const Real level = std::stod(m[1]);
    CHECK(level == Approx(k.H).epsilon(1e-3));  // the level held
    CHECK(q == Approx(k.K * level / k.L).epsilon(0.02));
}

TEST_CASE("seepageSph: a restart equals an uninterrupted run", "[seepage][restart]") {
    SeepageCase k;
    k.dp = 0.002;
    k.fixedEndTime = 40;
    k.writeFraction = 0.5;
    TempDir whole("seepageWhole"), parts("seepagePartly");
    writeSeepageCase(whole, k);
    REQUIRE(runFilledCase(whole.path(), "seepageSph").exitCode == 0);
    k.fixedEndTime = 20;
    k.writeFraction = 1;
    writeSeepageCase(parts, k);
    REQUIRE(runFilledCase(parts.path(), "seepageSph").exitCode == 0);
    k.fixedEndTime = 40;
    k.writeFraction = 0.5;
    writeSeepageCase(parts, k);
    const auto r = runFilledCase(parts.path(), "seepageSph", false);
    INFO(r.output);
    REQUIRE(r.exitCode == 0);
    CHECK_THAT(r.output, Contains("(restart)"));
    CHECK(parts.read("40/liquid") == whole.read("40/liquid"));
}

TEST_CASE("seepageSph: what it does not model is refused, naming the file and the entry", "[seepage][input]") {
    auto refused = [](SeepageCase k, const std::function<void(const TempDir&)>& edit) {
        k.dp = 0.002;
        k.endFraction = 0.01;
        TempDir c("seepageRefused");
        writeSeepageCase(c, k);
        edit(c);
        const auto r = runFilledCase(c.path(), "seepageSph");
        CHECK(r.exitCode != 0);
        return r.output;
    };
    auto none = [](const TempDir&) {};
    SECTION("a moving skeleton") {
        SeepageCase k;
        k.soil = "skeleton elastoplastic;\nconstitutiveLaw { type linearElastic; E 1e6; nu 0.3; }\n";
        CHECK_THAT(refused(k, none), Contains("soilProperties") && Contains("skeleton") && Contains("soilWaterSph"));
    }
    SECTION("suction") {
        SeepageCase k;
        k.soil = "waterContent { thetaR 0.045; thetaS 0.3; }\nsuction { type Hazen; C 1.5e-5; D10 1e-4; }\n";
        CHECK_THAT(refused(k, none), Contains("soilProperties") && Contains("saturated seepage"));
    }
    SECTION("an outflow face without a buffer") {
        SeepageCase k;
        k.domain = "outflow (ymin);\n";
        CHECK_THAT(refused(k, none), Contains("constant/domain") && Contains("outflowBuffer"));
    }
    SECTION("no soil") {
        SeepageCase k;
        const auto out = refused(k, [](const TempDir& c) {
            c.write("system/fillDict", std::regex_replace(c.read("system/fillDict"), std::regex("sample \\{[^}]*\\}\n"), ""));
        });
        CHECK_THAT(out, Contains("no solid particles") && Contains("liquidSph"));
    }
    SECTION("a misspelt solver entry, and an unknown preconditioner") {
        SeepageCase k;
        k.solution = "head { tolerence 1e-8; }\n";
        CHECK_THAT(refused(k, none), Contains("sphSolution") && Contains("tolerence"));
        k.solution = "head { preconditioner GAMG; }\n";
        CHECK_THAT(refused(k, none), Contains("sphSolution") && Contains("GAMG") && Contains("incompleteCholesky") && Contains("diagonal"));
    }
}
