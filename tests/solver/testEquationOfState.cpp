// The equation-of-state family: each registered type's p(rho) against its
// formula, the range calls against the single values, and how
// constant/liquidProperties selects a type (with the Tait shorthand kept).
#include "sph/dictionary/Dictionary.hpp"
#include "sph/dictionary/InputError.hpp"
#include "../support/ErrorOf.hpp"
#include "sph/liquid/LiquidProperties.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

using namespace sph;
using Catch::Matchers::Contains;

namespace {

LiquidProperties readLp(const std::string& text) { return LiquidProperties::read(Dictionary::fromString(text, "liquidProperties")); }

std::string errorOf(const std::string& text) { return testsupport::errorOf([&] { readLp(text); }).what(); }

}  // namespace

TEST_CASE("equation of state: every registered type is at rest at rho0 and has c0 as its speed of sound", "[liquid]") {
    for (const auto& name : EquationOfStateSelection::names()) {
        INFO(name);
        const auto e = EquationOfStateSelection::make(name, Dictionary::fromString("type " + name + ";"), 1000, 20);
        CHECK(e->rho0 == 1000);
        CHECK(e->c0 == 20);
        CHECK(e->pressure(1000) == Approx(0).margin(1e-9));
        CHECK(e->density(0) == Approx(1000).epsilon(1e-14));
        const Real d = 1e-3;
        CHECK((e->pressure(1000 + d) - e->pressure(1000 - d)) / (2 * d) == Approx(400).epsilon(1e-6));
        for (Real rho : {950.0, 999.0, 1001.0, 1050.0}) CHECK(e->density(e->pressure(rho)) == Approx(rho).epsilon(1e-12));
        // The range calls give what the single calls give, with and without the divisor and the scale.
        std::vector<Real> rho{900, 1000, 1010, 1100}, nEff{0.3, 0.5, 1, 0.9}, p(4), r(4);
        e->pressures(rho.data(), nEff.data(), p.data(), 4);
        for (int i = 0; i < 4; ++i) CHECK(p[i] == e->pressure(rho[i] / nEff[i]));
        e->pressures(rho.data(), nullptr, p.data(), 4);
        for (int i = 0; i < 4; ++i) CHECK(p[i] == e->pressure(rho[i]));
        e->densities(p.data(), nEff.data(), r.data(), 4);
        for (int i = 0; i < 4; ++i) CHECK(r[i] == nEff[i] * e->density(p[i]));
        // Tension past the EOS's range has no density: a positive floor, not NaN.
        CHECK(e->density(-1e12) > 0);
        CHECK(std::isfinite(e->density(-1e12)));
    }
}

TEST_CASE("equation of state: tait and linear follow their formulas", "[liquid]") {
    const auto tait = EquationOfStateSelection::make("tait", Dictionary::fromString("type tait; gamma 7;"), 1000, 20);
    const Real B = 1000 * 400 / 7.0;
    CHECK(tait->pressure(1010) == Approx(B * (std::pow(1.01, 7) - 1)).epsilon(1e-13));
    const auto tait3 = EquationOfStateSelection::make("tait", Dictionary::fromString("type tait; gamma 3;"), 1000, 20);
    CHECK(tait3->pressure(1010) == Approx(1000 * 400 / 3.0 * (std::pow(1.01, 3) - 1)).epsilon(1e-13));
    const auto lin = EquationOfStateSelection::make("linear", Dictionary::fromString("type linear;"), 1000, 20);
    CHECK(lin->pressure(1010) == Approx(400 * 10).epsilon(1e-14));
    CHECK(lin->pressure(990) == Approx(-400 * 10).epsilon(1e-14));
}

TEST_CASE("liquidProperties: equationOfState selects the type, and Tait's shorthand stays valid", "[liquid]") {
    const auto dflt = readLp("rho0 1000; c0 20;");
    const auto sub = readLp("rho0 1000; c0 20; equationOfState { type tait; gamma 7; }");
    const auto shorthand = readLp("rho0 1000; c0 20; gamma 7;");
    for (Real rho : {990.0, 1013.0}) {
        CHECK(dflt.eos->pressure(rho) == sub.eos->pressure(rho));
        CHECK(shorthand.eos->pressure(rho) == sub.eos->pressure(rho));
    }
    // B gives c0 = sqrt(gamma B / rho0).
    const auto fromB = readLp("rho0 1000; B 57142.857142857145;");
    CHECK(fromB.c0 == Approx(20).epsilon(1e-12));
    CHECK(fromB.eos->c0 == fromB.c0);
    const auto lin = readLp("rho0 998; c0 15; equationOfState { type linear; }");
    CHECK(lin.eos->pressure(1000) == Approx(225 * 2).epsilon(1e-12));
    CHECK(lin.rho0 == 998);
    CHECK(lin.eos->describe().find("linear") == 0);
}

TEST_CASE("liquidProperties: a wrong equationOfState names the entry and the registered types", "[liquid][input]") {
    CHECK_THAT(errorOf("rho0 1000; c0 20; equationOfState { type stiffened; }"), Contains("linear") && Contains("tait") && Contains("stiffened"));
    CHECK_THAT(errorOf("rho0 1000; c0 20; equationOfState tait;"), Contains("sub-dictionary") && Contains("linear, tait"));
    CHECK_THAT(errorOf("rho0 1000; c0 20; gamma 7; equationOfState { type tait; }"), Contains("'gamma' belongs inside equationOfState"));
    CHECK_THAT(errorOf("rho0 1000; B 1e5; equationOfState { type linear; }"), Contains("'B' belongs inside"));
    CHECK_THAT(errorOf("rho0 1000; equationOfState { type linear; }"), Contains("give the speed of sound 'c0'"));
    CHECK_THAT(errorOf("rho0 1000; c0 20; equationOfState { type linear; gamma 7; }"), Contains("gamma"));
    CHECK_THAT(errorOf("rho0 1000; c0 20; equationOfState { type tait; gamma 0.5; }"), Contains("gamma"));
    CHECK_THAT(errorOf("rho0 1000; c0 20; equationOfState { gamma 7; }"), Contains("type"));
}
