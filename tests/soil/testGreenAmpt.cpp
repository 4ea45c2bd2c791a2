// Green-Ampt reference for a ponded column with a falling pond (sph/soil/GreenAmpt):
// the closed form t(z) against its b -> 0 limit, its inverse, an independent
// quadrature and an RK4 integration of the ODE, and the pond's exhaustion.
#include "../support/ErrorOf.hpp"

#include "sph/soil/GreenAmpt.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

using namespace sph;
using Catch::Matchers::Contains;

namespace {

GreenAmptInput column(double K, double dTheta, double H0, double hf, double y0 = 0.3) {
    GreenAmptInput in;
    in.K = K;
    in.deltaTheta = dTheta;
    in.pondingDepth = H0;
    in.wettingFrontHead = hf;
    in.soilSurface = y0;
    return in;
}

// Columns that span b = 0, tiny b, and b z/a from small to large.
std::vector<GreenAmptInput> columns() {
    return {column(1e-3, 0.4, 0.1, 0.05),      // b z/a up to 1
            column(1e-3, 1.0, 0.1, 0.0),       // b = 0 exactly
            column(2e-5, 1 - 1e-9, 0.2, 0.1),  // b = 1e-9: series only
            column(5e-4, 0.05, 0.1, 0.0),      // b z/a up to 19
            column(1e-6, 0.3, 0.02, 1.5),      // suction dominates: b z/a < 0.03
            column(3e-2, 0.7, 1.0, 0.2)};
}

double rel(double x, double ref) { return std::abs(x / ref - 1); }

// t(z) = Int_0^z deltaTheta s / (K (a + b s)) ds by composite Simpson, from the inputs only.
double simpsonTime(const GreenAmptInput& in, double z, int panels = 2000) {
    const double a = in.pondingDepth + in.wettingFrontHead, b = 1 - in.deltaTheta;
    auto f = [&](double s) { return in.deltaTheta * s / (in.K * (a + b * s)); };
    const double h = z / panels;
    double sum = f(0) + f(z);
    for (int k = 1; k < panels; ++k) sum += (k % 2 ? 4 : 2) * f(k * h);
    return sum * h / 3;
}

// z(t) by RK4 on w = z^2: dw/dt = 2 z dz/dt = (2 K / deltaTheta) (H0 - deltaTheta z + z + hf),
// regular at w = 0 (dz/dt itself is singular there).
double rk4Depth(const GreenAmptInput& in, double t, int steps = 20000) {
    auto rate = [&](double w) {
        const double z = std::sqrt(std::max(w, 0.0));
        return 2 * in.K / in.deltaTheta * (in.pondingDepth - in.deltaTheta * z + z + in.wettingFrontHead);
    };
    const double h = t / steps;
    double w = 0;
    for (int k = 0; k < steps; ++k) {
        const double k1 = rate(w), k2 = rate(w + 0.5 * h * k1), k3 = rate(w + 0.5 * h * k2), k4 = rate(w + h * k3);
        w += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
    }
    return std::sqrt(w);
}

}  // namespace

TEST_CASE("GreenAmpt: g(x) = (x - ln(1+x))/x^2 without cancellation", "[soil][greenAmpt]") {
    CHECK(GreenAmpt::g(0) == 0.5);
    // Reference in long double: its cancellation costs < 1e-15 relative for x >= 1e-3.
    for (double x : {1e-3, 0.01, 0.05, 0.0999999, 0.1, 0.1000001, 0.3, 1.0, 19.0, 1e3}) {
        const long double X = x;
        const double ref = double((X - std::log1p(X)) / (X * X));
        INFO("x = " << x);
        CHECK(rel(GreenAmpt::g(x), ref) < 1e-14);
    }
    // Smaller x: against the series 1/2 - x/3 + x^2/4 - x^3/5 itself.
    for (double x : {1e-12, 1e-8, 1e-5}) CHECK(rel(GreenAmpt::g(x), 0.5 - x / 3 + x * x / 4 - x * x * x / 5) < 1e-15);
    // Continuous across the switch from the series to log1p at x = 0.1.
    const double below = std::nextafter(0.1, 0.0);
    CHECK(rel(GreenAmpt::g(below), GreenAmpt::g(0.1)) < 1e-14);
}

TEST_CASE("GreenAmpt: (a) b -> 0 limit is deltaTheta z^2 / (2 K a)", "[soil][greenAmpt]") {
    SECTION("deltaTheta = 1 (b = 0) is the limit itself") {
        const GreenAmpt ga(column(1e-3, 1.0, 0.1, 0.05));
        REQUIRE(ga.b() == 0);
        for (double f : {1e-9, 0.01, 0.5, 1.0}) {
            const double z = f * ga.exhaustedDepth();
            CHECK(rel(ga.timeAtDepth(z), z * z / (2 * 1e-3 * ga.a())) < 1e-15);
        }
    }
    SECTION("b = 1e-9, 1e-6: the limit to first order in b z/a, stable where the textbook form cancels") {
        for (double b : {1e-9, 1e-6}) {
            const GreenAmpt ga(column(2e-5, 1 - b, 0.2, 0.1));
            for (double f : {1e-6, 0.3, 1.0}) {
                const double z = f * ga.exhaustedDepth(), x = ga.b() * z / ga.a();
                const double limit = ga.input().deltaTheta * z * z / (2 * ga.input().K * ga.a());
                INFO("b = " << b << ", z = " << z);
                CHECK(rel(ga.timeAtDepth(z), limit) <= x + 4e-15);  // t / limit = 1 - 2x/3 + ...
                CHECK(std::abs(ga.timeAtDepth(z) / limit - (1 - 2 * x / 3)) < 4e-15 + x * x);
            }
        }
    }
}

TEST_CASE("GreenAmpt: (b) depthAtTime inverts timeAtDepth", "[soil][greenAmpt]") {
    for (const auto& in : columns()) {
        const GreenAmpt ga(in);
        for (double f : {1e-12, 1e-6, 1e-3, 0.01, 0.1, 0.25, 0.5, 0.75, 0.9, 0.999, 0.999999, 1.0}) {
            const double z = f * ga.exhaustedDepth();
            INFO("deltaTheta = " << in.deltaTheta << ", hf = " << in.wettingFrontHead << ", z = " << z);
            CHECK(rel(ga.depthAtTime(ga.timeAtDepth(z)), z) < 1e-10);
        }
        CHECK(ga.depthAtTime(0) == 0);
        // And the other way round, on a grid of times.
        for (int k = 1; k <= 20; ++k) {
            const double t = k / 20.0 * ga.pondExhaustedTime();
            CHECK(rel(ga.timeAtDepth(ga.depthAtTime(t)), t) < 1e-10);
        }
    }
}

TEST_CASE("GreenAmpt: (c) closed form vs Simpson on t(z) and RK4 on the ODE", "[soil][greenAmpt]") {
    for (const auto& in : columns()) {
        const GreenAmpt ga(in);
        INFO("deltaTheta = " << in.deltaTheta << ", hf = " << in.wettingFrontHead);
        for (double f : {0.01, 0.05, 0.2, 0.6, 1.0}) {  // across b z/a = 0.1 for the first column
            const double z = f * ga.exhaustedDepth();
            CHECK(rel(ga.timeAtDepth(z), simpsonTime(in, z)) < 1e-6);
        }
        for (double f : {0.01, 0.3, 0.8, 1.0}) {
            const double t = f * ga.pondExhaustedTime();
            CHECK(rel(ga.depthAtTime(t), rk4Depth(in, t)) < 1e-6);
        }
        // The ODE itself: dt/dz = 1 / (dz/dt) = deltaTheta z / (K (a + b z)).
        const double z = 0.5 * ga.exhaustedDepth(), dz = 1e-5 * z;
        const double slope = (ga.timeAtDepth(z + dz) - ga.timeAtDepth(z - dz)) / (2 * dz);
        CHECK(rel(slope, 1 / ga.frontSpeedAtDepth(z)) < 1e-6);
        CHECK(rel(ga.frontSpeedAtDepth(z),
                  in.K / in.deltaTheta * (in.pondingDepth - in.deltaTheta * z + z + in.wettingFrontHead) / z) < 1e-14);
    }
}

TEST_CASE("GreenAmpt: (d) more suction, deeper front", "[soil][greenAmpt]") {
    const std::vector<double> hfs{0, 0.02, 0.1, 0.5, 2};
    // The pond goes faster with suction: take a time every column still has water at.
    const double t = 0.5 * GreenAmpt(column(1e-3, 0.4, 0.1, hfs.back())).pondExhaustedTime();
    double zPrev = 0, tExPrev = 1e300;
    for (double hf : hfs) {
        const GreenAmpt ga(column(1e-3, 0.4, 0.1, hf));
        INFO("hf = " << hf);
        CHECK(ga.depthAtTime(t) > zPrev);
        CHECK(ga.pondingDepthAtTime(t) < ga.input().pondingDepth - 0.4 * zPrev);
        CHECK(ga.pondExhaustedTime() < tExPrev);
        zPrev = ga.depthAtTime(t);
        tExPrev = ga.pondExhaustedTime();
    }
}

TEST_CASE("GreenAmpt: (e) the pond is absorbed at z = H0/deltaTheta", "[soil][greenAmpt]") {
    for (const auto& in : columns()) {
        const GreenAmpt ga(in);
        const double tEx = ga.pondExhaustedTime(), zMax = in.pondingDepth / in.deltaTheta;
        INFO("deltaTheta = " << in.deltaTheta << ", hf = " << in.wettingFrontHead);
        CHECK(ga.exhaustedDepth() == zMax);
        CHECK(ga.timeAtDepth(zMax) == tEx);
        CHECK(ga.depthAtTime(tEx) == zMax);
        CHECK(ga.pondingDepthAtTime(tEx) == 0);
        CHECK(ga.upperEndAtTime(tEx) == in.soilSurface);
        CHECK(ga.lowerEndAtTime(tEx) == in.soilSurface - zMax);
        CHECK(rel(tEx, simpsonTime(in, zMax)) < 1e-6);
        // Just before: a little water is left, H = H0 - deltaTheta z.
        const double t = tEx * (1 - 1e-6), z = ga.depthAtTime(t);
        CHECK(ga.pondingDepthAtTime(t) > 0);
        CHECK(std::abs(ga.pondingDepthAtTime(t) - (in.pondingDepth - in.deltaTheta * z)) < 1e-15);
        CHECK(ga.upperEndAtTime(t) == in.soilSurface + ga.pondingDepthAtTime(t));
        // After it, the ponded solution does not apply: refused.
        CHECK_THROWS_AS(ga.depthAtTime(tEx * (1 + 1e-12)), std::domain_error);
        CHECK_THROWS_AS(ga.pondingDepthAtTime(2 * tEx), std::domain_error);
        CHECK_THROWS_AS(ga.timeAtDepth(zMax * (1 + 1e-12)), std::domain_error);
        CHECK_THROWS_AS(ga.timeAtDepth(-1e-300), std::domain_error);
        CHECK_THROWS_AS(ga.depthAtTime(-1), std::domain_error);
        CHECK_THROWS_AS(ga.depthAtTime(std::nan("")), std::domain_error);
    }
    // Without suction the exhaustion time has its own closed form: 1 + b zMax/a = 1/deltaTheta,
    // t = (H0 / (K b)) (1 - (deltaTheta / b) ln(1/deltaTheta)).
    for (double dT : {0.05, 0.3, 0.7}) {
        const double K = 1e-4, H0 = 0.15, b = 1 - dT;
        const GreenAmpt ga(column(K, dT, H0, 0));
        CHECK(rel(ga.pondExhaustedTime(), H0 / (K * b) * (1 - dT / b * std::log(1 / dT))) < 1e-12);
    }
}

TEST_CASE("GreenAmpt: (f) non-physical inputs are refused", "[soil][greenAmpt][errors]") {
    const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
    using testsupport::errorOf;
    auto errorFor = [&](const GreenAmptInput& in) { return errorOf([&] { GreenAmpt ga(in); }); };
    for (double K : {0.0, -1e-3, nan, inf})
        CHECK_THAT(errorFor(column(K, 0.4, 0.1, 0)).message(), Contains("hydraulic conductivity K"));
    for (double dT : {0.0, -0.1, 1.0000001, nan})
        CHECK_THAT(errorFor(column(1e-3, dT, 0.1, 0)).message(), Contains("deltaTheta") && Contains("(0, 1]"));
    for (double H0 : {0.0, -0.1, nan, inf})
        CHECK_THAT(errorFor(column(1e-3, 0.4, H0, 0)).message(), Contains("ponding depth H0"));
    for (double hf : {-1e-3, nan, inf})
        CHECK_THAT(errorFor(column(1e-3, 0.4, 0.1, hf)).message(), Contains("suction head hf"));
    CHECK_THAT(errorFor(column(1e-3, 0.4, 0.1, 0, nan)).message(), Contains("soil surface"));
    CHECK_THAT(errorFor(column(-2, 0.4, 0.1, 0)).message(), Contains("got -2"));
    CHECK_THROWS_AS(column(1e-3, 0.4, -1, 0).validate(), InputError);
    // The edges are physical.
    CHECK_NOTHROW(GreenAmpt(column(1e-3, 1.0, 0.1, 0, -5)));
    CHECK_NOTHROW(column(1e-9, 1e-6, 1e-6, 0).validate());
}
