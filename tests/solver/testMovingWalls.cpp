// Moving walls in the solver: a Couette cell (inner cylinder turning, outer
// fixed) reaches the analytic torque with the two bodies' torques in balance,
// a restart with a turning wall equals the uninterrupted run byte for byte,
// and bad wallMotion entries stop before the run.
#include "CaseFixture.hpp"

#include "sph/io/ParticleFile.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <sstream>

using namespace sph;
using namespace sph::test;
using Catch::Matchers::Contains;

namespace {

constexpr Real R1 = 0.5, R2 = 1.0, omega = 1.0, mu = 250, rho0 = 1000;

// Rings of spacing dp (as tutorials/liquidSph/couetteFlow/makeAnnulus.py).
void addRings(ParticleSet<2>& s, Label& id, Real r0, Real dr, int count, Real dp, Real body) {
    for (int k = 0; k < count; ++k) {
        const Real r = r0 + (k + 0.5) * dr;
        const int n = int(std::lround(2 * M_PI * r / dp));
        for (int j = 0; j < n; ++j) {
            const Real a = (j + 0.5 * (k % 2)) * 2 * M_PI / n;
            addParticle(s, id++, Vec<2>(r * std::cos(a), r * std::sin(a)), rho0, rho0 * 2 * M_PI * r * dp / n, 0);
            if (body >= 0) s.field("body").back() = body;
        }
    }
}

void couetteCase(const TempDir& c, int rings, double endTime, const std::string& viscosity = "laminarMonaghan",
                 const std::string& motion = "inner { body 1; type rotating; origin (0 0); omega 1; }\nouter { body 0; type fixed; }\n") {
    ControlDict cd;
    cd.endTime = endTime;
    cd.writeInterval = endTime / 2;
    cd.logInterval = 100000;
    cd.extra = "functions { loads { type wallForces; writeControl timeStep; writeInterval 20; } }\n";
    c.write("system/controlDict", cd.text());
    c.write("system/sphSchemes", header("sphSchemes") + "kernel cubicSpline;\nsmoothingLength 1.5;\ndensityMethod summation;\n"
                                 "viscosity { type " + viscosity + "; }\n");
    c.write("constant/liquidProperties", liquidProperties(rho0, mu, 10) + "equationOfState { type linear; }\n");
    c.write("constant/g", gravity(0, 0));
    if (!motion.empty()) c.write("constant/wallMotion", header("wallMotion") + motion);
    const Real dp = (R2 - R1) / rings;
    ParticleSet<2> liquid(Phase::liquid), wall(Phase::wall);
    wall.addField("body");
    Label id = 0;
    addRings(liquid, id, R1, dp, rings, dp, -1);
    addRings(wall, id, R1, -dp, 3, dp, 1);
    addRings(wall, id, R2, dp, 3, dp, 0);
    writeParticles(c, "0", liquid, wall, dp);
}

// The last row of the wallForces file: inner and outer torques.
std::pair<Real, Real> lastTorques(const TempDir& c) {
    std::istringstream in(c.read("postProcessing/loads/0/loads.dat"));
    std::string line, last, head;
    while (std::getline(in, line)) {
        if (line.rfind("# time", 0) == 0) head = line;
        else if (!line.empty() && line[0] != '#') last = line;
    }
    REQUIRE_THAT(head, Contains("outer_Tz[N.m]") && Contains("inner_Tz[N.m]"));
    std::istringstream h(head.substr(2)), v(last);
    std::string name;
    Real value = 0, inner = 0, outer = 0;
    while (h >> name && v >> value) {
        if (name == "inner_Tz[N.m]") inner = value;
        if (name == "outer_Tz[N.m]") outer = value;
    }
    return {inner, outer};
}

}  // namespace

TEST_CASE("moving walls: a Couette cell reaches the analytic torque, the two bodies in balance", "[physics][walls]") {
    TempDir c("couette");
    couetteCase(c, 10, 1.2);
    const RunResult r = runLiquidSph(c.path());
    INFO(r.output);
    REQUIRE(r.exitCode == 0);
    CHECK_THAT(r.output, Contains("inner (body 1): rotating about (0 0), omega 1 rad/s"));
    const Real exact = 4 * M_PI * mu * omega * R1 * R1 * R2 * R2 / (R2 * R2 - R1 * R1);
    const auto [inner, outer] = lastTorques(c);
    INFO("inner " << inner << ", outer " << outer << ", exact " << exact << " N m/m");
    // 10 rings: -4.7 % (-2.1 % at 20, -0.8 % at 40: couetteFlow tutorial).
    CHECK(-inner / exact - 1 == Approx(-0.047).margin(0.01));
    CHECK(std::abs(inner + outer) < 1e-3 * exact);  // the central viscosity conserves angular momentum
    // u_theta against A r + B/r: 5.5 % relative L2 at 10 rings.
    Particles<2> p;
    readTimeFolder<2>((c / "1.2").string(), p);
    const Real A = -omega * R1 * R1 / (R2 * R2 - R1 * R1), B = omega * R1 * R1 * R2 * R2 / (R2 * R2 - R1 * R1);
    Real e2 = 0, n2 = 0;
    for (std::size_t i = 0; i < p.liquid.size(); ++i) {
        const Vec<2> x = p.liquid.x[i], v = p.liquid.v[i];
        const Real r = x.norm(), ut = (x.x() * v.y() - x.y() * v.x()) / r, ue = A * r + B / r;
        e2 += (ut - ue) * (ut - ue);
        n2 += ue * ue;
    }
    CHECK(std::sqrt(e2 / n2) < 0.06);
    // The inner wall moved: its particles turned by omega t about the axis.
    for (std::size_t k = 0; k < p.wall.size(); ++k) {
        if (p.wall.field("body")[k] != 1) continue;
        const Vec<2> x = p.wall.x[k], ref(p.wall.field("referenceX")[k], p.wall.field("referenceY")[k]);
        CHECK(std::atan2(ref.x() * x.y() - ref.y() * x.x(), ref.dot(x)) == Approx(1.2).margin(1e-12));
        CHECK((p.wall.v[k] - omega * Vec<2>(-x.y(), x.x())).norm() < 1e-12);
        break;
    }
}

TEST_CASE("moving walls: Morris's viscosity loses torque between the cylinders", "[physics][walls]") {
    // Why laminarMonaghan exists: with the pair force along v_ij the liquid
    // itself takes up torque, and the inner cylinder's is 40 % below the outer's.
    TempDir c("couetteMorris");
    couetteCase(c, 10, 1.2, "laminar");
    REQUIRE(runLiquidSph(c.path()).exitCode == 0);
    const auto [inner, outer] = lastTorques(c);
    INFO("inner " << inner << ", outer " << outer);
    CHECK(-inner < 0.8 * outer);
}

TEST_CASE("moving walls: a restart with a turning wall equals the uninterrupted run byte for byte", "[restart][walls]") {
    const std::string motion = "inner { body 1; type multiMotion; motions { spin { type rotating; origin (0 0); omegaTable ((0 0) (0.05 2)); } "
                               "shake { type translating; displacementTable ((0 0 0) (0.1 0.004 0.002)); } } }\n";
    TempDir full("movingFull"), split("movingSplit");
    couetteCase(full, 6, 0.1, "laminarMonaghan", motion);
    couetteCase(split, 6, 0.1, "laminarMonaghan", motion);
    REQUIRE(runLiquidSph(full.path()).exitCode == 0);
    ControlDict half;
    half.endTime = 0.05;
    half.writeInterval = 0.05;
    half.extra = "functions { loads { type wallForces; writeControl timeStep; writeInterval 20; } }\n";
    split.write("system/controlDict", half.text());
    REQUIRE(runLiquidSph(split.path(), "log1").exitCode == 0);
    ControlDict rest = half;
    rest.endTime = 0.1;
    split.write("system/controlDict", rest.text());
    const RunResult r = runLiquidSph(split.path(), "log2");
    INFO(r.output);
    REQUIRE(r.exitCode == 0);
    CHECK_THAT(r.output, Contains("(restart)"));
    for (const char* f : {"liquid", "wall"}) {
        INFO(f);
        CHECK(full.read(std::string("0.1/") + f) == split.read(std::string("0.1/") + f));
    }
}

TEST_CASE("moving walls: wrong wallMotion entries stop before the run with the file and line", "[walls][input]") {
    struct Row { std::string motion, expect; };
    for (const Row& row : {Row{"inner { body 7; type rotating; origin (0 0); omega 1; }\n", "has no wall particle; the wall particles' bodies are: 0 1"},
                           Row{"inner { body 1; type spinning; }\n", "valid choices are: fixed, multiMotion, rotating, translating"},
                           Row{"inner { body 1; type fixed; }\nouter { body 1; type fixed; }\n", "body 1 is already 'inner'"},
                           Row{"inner { body -1; type fixed; }\n", "non-negative"},
                           Row{"inner 1;\n", "expected a body"}}) {
        TempDir c("badMotion");
        couetteCase(c, 6, 0.01, "laminarMonaghan", row.motion);
        const auto before = snapshot(c.path());
        const RunResult r = runLiquidSph(c.path());
        INFO(row.motion << r.output);
        CHECK(r.exitCode == 1);
        CHECK_THAT(r.output, Contains("constant/wallMotion:") && Contains(row.expect));
        CHECK(timeFolderNames(c.path()) == std::vector<std::string>{"0"});
    }
    // Walls without a body field: the moving body cannot be found.
    TempDir c("noBody");
    couetteCase(c, 6, 0.01);
    ParticleSet<2> w(Phase::wall);
    readParticleFile<2>((c / "0/wall").string(), w);
    w.extra.erase("body");
    writeParticleFile<2>((c / "0/wall").string(), w, (R2 - R1) / 6, false);
    const RunResult r = runLiquidSph(c.path());
    INFO(r.output);
    CHECK(r.exitCode == 1);
    CHECK_THAT(r.output, Contains("no 'body' field") && Contains("fields { body N; }"));
}
