// Body-force driven Poiseuille flow between two plates 1 mm apart, periodic
// along the flow, 20 particles across, summation density and Morris laminar
// viscosity, Adami no-slip walls. The velocity profile is compared with the
// analytic start-up series (Morris, Fox & Zhu 1997, eq. 22).
#include "CaseFixture.hpp"

#include <catch2/catch.hpp>

#include <set>

using namespace sph;
using namespace sph::test;

namespace {

constexpr int n = 20, nx = 12, layers = 3;  // particles across, along, wall rows
constexpr Real Lw = 1e-3, dp = Lw / n, rho0 = 1000, mu = 1e-3, nu = mu / rho0, Fx = 1e-4, c0 = 0.01;

// u(y, t) = F/(2 nu) y (L - y) - sum_k 4 F L^2/(nu pi^3 (2k+1)^3) sin(pi y (2k+1)/L) exp(-(2k+1)^2 pi^2 nu t / L^2)
Real analytic(Real y, Real t) {
    const Real pi = M_PI;
    Real u = Fx / (2 * nu) * y * (Lw - y);
    for (int k = 0; k < 400; ++k) {
        const Real m = 2 * k + 1;
        u -= 4 * Fx * Lw * Lw / (nu * pi * pi * pi * m * m * m) * std::sin(pi * y * m / Lw) *
             std::exp(-m * m * pi * pi * nu * t / (Lw * Lw));
    }
    return u;
}

struct ProfileError {
    Real l2 = 0, umax = 0, umaxExact = 0, vyMax = 0;
};

ProfileError profileError(const ParticleSet<2>& L, Real t) {
    ProfileError e;
    Real num = 0, den = 0;
    for (std::size_t i = 0; i < L.size(); ++i) {
        const Real ua = analytic(L.x[i].y(), t);
        num += (L.v[i].x() - ua) * (L.v[i].x() - ua);
        den += ua * ua;
        e.umax = std::max(e.umax, L.v[i].x());
        e.vyMax = std::max(e.vyMax, std::abs(L.v[i].y()));
    }
    e.l2 = std::sqrt(num / den);
    e.umaxExact = analytic(Lw / 2, t);
    return e;
}

}  // namespace

TEST_CASE("Poiseuille reference solution is the start-up series", "[physics]") {
    // The series itself: at rest at t = 0, parabolic when steady, zero on the walls.
    const Real steady = Fx * Lw * Lw / (8 * nu);
    for (Real y = 0; y <= Lw; y += Lw / 50) {
        CHECK(std::abs(analytic(y, 0)) < 1e-4 * steady);
        CHECK(analytic(y, 100) == Approx(Fx / (2 * nu) * y * (Lw - y)).margin(1e-12 * steady));
    }
    CHECK(analytic(Lw / 2, 100) == Approx(steady).epsilon(1e-12));
    // First mode only after t = 0.1 s: 1 - 32/pi^3 exp(-pi^2 nu t / L^2) at the centre.
    CHECK(analytic(Lw / 2, 0.1) == Approx(steady * (1 - 32 / (M_PI * M_PI * M_PI) * std::exp(-M_PI * M_PI * 0.1))).epsilon(1e-4));
}

TEST_CASE("Poiseuille flow: velocity profile against the analytic series", "[physics]") {
    TempDir c("poiseuille");
    ControlDict cd;
    cd.endTime = 1.0;
    cd.writeInterval = 0.1;
    cd.logInterval = 1000;
    c.write("system/controlDict", cd.text());
    c.write("system/sphSchemes", header("sphSchemes") + "kernel WendlandC2;\ndensityMethod summation;\nviscosity { type laminar; }\n");
    c.write("constant/liquidProperties", liquidProperties(rho0, mu, c0));
    c.write("constant/g", gravity(Fx, 0));
    {
        std::ostringstream dom;
        dom.precision(17);
        dom << header("domain") << "min (0 " << -(layers + 1) * dp << ");\nmax (" << nx * dp << " " << Lw + (layers + 1) * dp
            << ");\nperiodic (x);\n";
        c.write("constant/domain", dom.str());
    }
    ParticleSet<2> liquid(Phase::liquid), wall(Phase::wall);
    Label id = 0;
    addLiquidBlock(liquid, id, nx, n, 0, 0, dp, [](const Vec<2>&, Real& rho, Real& p) { rho = rho0; p = 0; });
    for (int i = 0; i < nx; ++i)
        for (int j = -layers; j < n + layers; ++j)
            if (j < 0 || j >= n) addParticle(wall, id++, Vec<2>((i + 0.5) * dp, (j + 0.5) * dp), rho0, rho0 * dp * dp, 0);
    writeParticles(c, "0", liquid, wall, dp);

    const RunResult r = runLiquidSph(c.path());
    INFO(r.output);
    REQUIRE(r.exitCode == 0);
    REQUIRE(timeFolderNames(c.path()).size() == 11);
    CHECK_THAT(r.output, Catch::Matchers::Contains("periodic x"));

    Particles<2> p;
    readTimeFolder<2>((c / "1").string(), p);
    REQUIRE(p.liquid.size() == liquid.size());
    CHECK(std::set<Label>(p.liquid.id.begin(), p.liquid.id.end()) == std::set<Label>(liquid.id.begin(), liquid.id.end()));
    for (const auto& x : p.liquid.x) {
        // Wrapped into the periodic box, and between the plates.
        REQUIRE(x.x() >= 0);
        REQUIRE(x.x() < nx * dp);
        REQUIRE(x.y() > 0);
        REQUIRE(x.y() < Lw);
    }

    // Start-up, t = 0.1 s: the centre is at 61 % of the steady velocity (1.6 % L2 error today).
    {
        Particles<2> q;
        readTimeFolder<2>((c / "0.1").string(), q);
        const ProfileError e = profileError(q.liquid, 0.1);
        INFO("t = 0.1 s: L2 error " << 100 * e.l2 << " %, max u " << e.umax << " (exact " << e.umaxExact << ")");
        CHECK(e.l2 < 0.03);
        CHECK(e.umax == Approx(e.umaxExact).epsilon(0.05));
    }

    const ProfileError e = profileError(p.liquid, 1.0);
    INFO("t = 1 s: L2 error " << 100 * e.l2 << " %, max u " << e.umax << " (exact " << e.umaxExact << "), max |v_y| " << e.vyMax);
    // About 3.5 % today, dominated by the Adami wall mirror: 5 % is the regression bound.
    CHECK(e.l2 < 0.05);
    CHECK(e.umax == Approx(e.umaxExact).epsilon(0.05));
    // Parallel flow: no cross-stream velocity to speak of.
    CHECK(e.vyMax < 0.005 * e.umaxExact);  // 6e-4 today
}
