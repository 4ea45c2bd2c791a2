// Seepage drag laws (DragLaw.hpp): darcy, the default, and Forchheimer's
// quadratic law with b given or from Ergun's grain diameter; their input errors.
// The solver runs with them are in testSoilWater.cpp (terminal speed, restart,
// darcy bit-identical to no entry).
#include "../support/ErrorOf.hpp"

#include "sph/dictionary/Dictionary.hpp"
#include "sph/dictionary/InputError.hpp"
#include "sph/soil/SoilProperties.hpp"

#include <catch2/catch.hpp>

#include <vector>

using namespace sph;
using Catch::Matchers::Contains;

namespace {

SoilProperties readSoil(const std::string& text) {
    return SoilProperties::read(Dictionary::fromString(text, "constant/soilProperties"));
}

constexpr Real g = 9.81;

}  // namespace

TEST_CASE("drag law: darcy by default and when named, linear (the solver skips it)", "[soil][drag]") {
    for (const std::string text : {"model improved;\n", "drag { type darcy; }\n", "drag { type darcy; b 3; }\n"}) {
        INFO(text);
        const SoilProperties s = readSoil(text);
        REQUIRE(s.drag);
        CHECK(s.drag->linear());
        CHECK_FALSE(s.nonlinearDrag());
        CHECK(s.drag->describe() == "Darcy");
        CHECK_THAT(s.summary(), Contains("seepage drag Darcy"));
        CHECK(s.drag->factor(2, 0.4, 100, g) == 1);
    }
    CHECK_FALSE(SoilProperties{}.nonlinearDrag());  // a default-constructed one is Darcy too
}

TEST_CASE("drag law: forchheimer with b scales the rate by 1 + b K n |v|, K = g/(g/K)", "[soil][drag]") {
    const SoilProperties s = readSoil("drag { type forchheimer; b 1e3; }\n");
    REQUIRE(s.drag);
    CHECK_FALSE(s.drag->linear());
    CHECK(s.nonlinearDrag());
    CHECK_THAT(s.summary(), Contains("Forchheimer (b 1000"));
    // beta = n g/K + g b n^2 |v|: n = 0.4, K = 0.01 m/s (g/K = 981), |v| = 0.02 m/s.
    const Real n = 0.4, gk = g / 0.01, v = 0.02;
    CHECK(n * gk * s.drag->factor(v, n, gk, g) == Approx(n * gk + g * 1e3 * n * n * v).epsilon(1e-14));
    CHECK(s.drag->factor(0, n, gk, g) == 1);  // at rest: Darcy
    // The loop the solver calls on a thread's share; (g/K) = 0 (no soil) leaves the rate 0.
    const std::vector<Real> speed{v, 0.1, 0.5}, por{n, 0.3, 1}, gOverK{gk, 2 * gk, 0};
    std::vector<Real> rate{n * gk, 0.3 * 2 * gk, 0};
    s.drag->scaleRates(speed.data(), por.data(), gOverK.data(), g, rate.data(), rate.size());
    CHECK(rate[0] == Approx(n * gk + g * 1e3 * n * n * v).epsilon(1e-14));
    CHECK(rate[1] == Approx(0.3 * 2 * gk + g * 1e3 * 0.3 * 0.3 * 0.1).epsilon(1e-14));
    CHECK(rate[2] == 0);
}

TEST_CASE("drag law: forchheimer's b from grainDiameter is Ergun's 1.75 (1 - n)/(g n^3 d)", "[soil][drag]") {
    const Real d = 1.2e-3;
    const SoilProperties s = readSoil("drag { type forchheimer; grainDiameter 1.2e-3; }\n");
    REQUIRE(s.drag);
    CHECK_FALSE(s.drag->linear());
    CHECK_THAT(s.summary(), Contains("Ergun"));
    const Real gk = g / 5e-3, v = 0.03;
    for (Real n : {0.25, 0.4, 0.6}) {
        INFO("n = " << n);
        // b = (beta/(n g/K) - 1)/(K n |v|), K = g/gk.
        const Real b = (s.drag->factor(v, n, gk, g) - 1) / ((g / gk) * n * v);
        CHECK(b == Approx(1.75 * (1 - n) / (g * n * n * n * d)).epsilon(1e-12));
    }
    CHECK(s.drag->factor(v, 1, gk, g) == 1);  // n = 1: no grains, no inertial drag
}

TEST_CASE("drag law input errors name the keyword and its line", "[soil][drag][input]") {
    auto error = [](const std::string& text) { return testsupport::errorOf([&] { readSoil(text); }); };
    SECTION("both b and grainDiameter") {
        const InputError e = error("model improved;\ndrag\n{\n    type forchheimer;\n    b 2;\n    grainDiameter 1e-3;\n}\n");
        CHECK(e.line() == 6);
        CHECK_THAT(e.what(), Contains("grainDiameter") && Contains("not both"));
    }
    SECTION("neither b nor grainDiameter") {
        const InputError e = error("model improved;\ndrag { type forchheimer; }\n");
        CHECK(e.line() == 2);
        CHECK_THAT(e.what(), Contains("'b'") && Contains("grainDiameter"));
    }
    SECTION("b out of range: negative, zero, NaN, huge, not a number") {
        for (const std::string b : {"-1", "0", "nan", "1e300", "abc"}) {
            INFO("b " << b);
            const InputError e = error("model improved;\ndrag\n{\n    type forchheimer;\n    b " + b + ";\n}\n");
            CHECK(e.line() == 5);
            CHECK_THAT(e.what(), Contains("'b'"));
        }
    }
    SECTION("grainDiameter out of range") {
        for (const std::string d : {"-1e-3", "0", "nan", "10", "abc"}) {
            INFO("grainDiameter " << d);
            const InputError e = error("drag\n{\n    type forchheimer;\n    grainDiameter " + d + ";\n}\n");
            CHECK(e.line() == 4);
            CHECK_THAT(e.what(), Contains("'grainDiameter'"));
        }
    }
    SECTION("an unknown type lists every registered law") {
        const InputError e = error("model improved;\ndrag { type ergun; }\n");
        CHECK(e.line() == 2);
        CHECK_THAT(e.what(), Contains("ergun") && Contains("darcy") && Contains("forchheimer"));
    }
    SECTION("a value instead of a sub-dictionary") {
        const InputError e = error("model improved;\ndrag forchheimer;\n");
        CHECK(e.line() == 2);
        CHECK_THAT(e.what(), Contains("'drag'") && Contains("forchheimer"));
    }
    SECTION("a misspelt coefficient is caught even for darcy") {
        const InputError e = error("drag { type darcy; grainDiamter 1e-3; }\n");
        CHECK_THAT(e.what(), Contains("grainDiamter"));
    }
}
