// Wall motions: each type's velocity and acceleration are the time
// derivatives of its positions (checked by finite differences, in 2D and 3D,
// composed too), tables integrate exactly, and bad entries name the keyword.
#include "sph/dictionary/Dictionary.hpp"
#include "sph/dictionary/InputError.hpp"
#include "sph/walls/WallMotion.hpp"
#include "../support/ErrorOf.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <memory>

using namespace sph;
using Catch::Matchers::Contains;

namespace {

template <int D>
std::unique_ptr<WallMotion<D>> motion(const std::string& text) {
    const Dictionary d = Dictionary::fromString(text, "wallMotion");
    return WallMotionSelection<D>::make(d.getWord("type", WallMotionSelection<D>::names()), d);
}

// v = dx/dt and a = d2x/dt2 of reference points, and R orthonormal.
template <int D>
void checkDerivatives(const WallMotion<D>& m, const std::vector<Vec<D>>& refs, const std::vector<Real>& times) {
    const Real dt = 1e-4;
    for (Real t : times)
        for (const auto& xr : refs) {
            const RigidMotion<D> now = m.at(t), before = m.at(t - dt), after = m.at(t + dt);
            const Vec<D> x = now.position(xr), xm = before.position(xr), xp = after.position(xr);
            INFO("t = " << t << ", reference (" << xr.transpose() << ")");
            CHECK((now.velocity(x) - (xp - xm) / (2 * dt)).norm() <= 1e-6 * (1 + now.velocity(x).norm()));
            CHECK((now.acceleration(x) - (xp - 2 * x + xm) / (dt * dt)).norm() <= 2e-4 * (1 + now.acceleration(x).norm()));
            CHECK((now.R.transpose() * now.R - RigidMotion<D>::Mat::Identity()).norm() < 1e-12);
            CHECK((now.reference(x) - xr).norm() < 1e-12);
        }
}

}  // namespace

TEST_CASE("wall motions: rotating and translating are identity at t = 0 and exact functions of time", "[walls]") {
    const auto rot = motion<2>("type rotating; origin (1 2); omega 3;");
    const Vec<2> xr(2, 2);  // one unit right of the centre
    CHECK((rot->at(0).position(xr) - xr).norm() < 1e-15);
    const Real t = M_PI / 6;  // a quarter turn at 3 rad/s
    CHECK((rot->at(t).position(xr) - Vec<2>(1, 3)).norm() < 1e-12);
    CHECK((rot->at(t).velocity(Vec<2>(1, 3)) - Vec<2>(-3, 0)).norm() < 1e-12);  // omega r, tangential
    CHECK((rot->at(t).acceleration(Vec<2>(1, 3)) - Vec<2>(0, -9)).norm() < 1e-12);  // omega^2 r, centripetal
    CHECK((rot->at(t).pivot - Vec<2>(1, 2)).norm() < 1e-15);
    const auto tr = motion<2>("type translating; velocity (0.5 -1);");
    CHECK((tr->at(2).position(xr) - Vec<2>(3, 0)).norm() < 1e-15);
    CHECK((tr->at(2).velocity(Vec<2>(7, 7)) - Vec<2>(0.5, -1)).norm() < 1e-15);
}

TEST_CASE("wall motions: tables integrate exactly and hold beyond their ends", "[walls]") {
    // omega ramps 0 -> 2 rad/s over 1 s, then stays: the angle is t^2 up to 1 s, then 1 + 2 (t - 1).
    const auto rot = motion<2>("type rotating; origin (0 0); omegaTable ((0 0) (1 2));");
    for (Real t : {0.25, 0.5, 1.0, 2.0, 3.5}) {
        const Real angle = t <= 1 ? t * t : 1 + 2 * (t - 1);
        const Vec<2> x = rot->at(t).position(Vec<2>(1, 0));
        CHECK(std::atan2(x.y(), x.x()) == Approx(std::remainder(angle, 2 * M_PI)).margin(1e-12));
        CHECK(rot->at(t).omega.z() == Approx(t <= 1 ? 2 * t : 2).margin(1e-15));
        CHECK(rot->at(t).alpha.z() == Approx(t < 1 ? 2 : 0).margin(1e-15));
    }
    const auto tr = motion<2>("type translating; displacementTable ((0 0 0) (2 1 -2) (3 1 -2));");
    CHECK((tr->at(1).position(Vec<2>::Zero()) - Vec<2>(0.5, -1)).norm() < 1e-15);
    CHECK((tr->at(5).position(Vec<2>::Zero()) - Vec<2>(1, -2)).norm() < 1e-15);
    CHECK((tr->at(1).v0 - Vec<2>(0.5, -1)).norm() < 1e-15);
}

TEST_CASE("wall motions: velocities and accelerations are the derivatives of the positions", "[walls]") {
    const std::vector<Vec<2>> refs2{{0.3, -0.2}, {1.5, 0.7}, {-2, 1}};
    checkDerivatives<2>(*motion<2>("type rotating; origin (0.5 0.1); omegaTable ((0 0) (1 3) (2 -1));"), refs2, {0.3, 0.7, 1.4});
    // A paddle turning on a shaft that moves along a curve: Coriolis and all.
    checkDerivatives<2>(*motion<2>("type multiMotion; motions { spin { type rotating; origin (0.5 0.1); omegaTable ((0 1) (2 4)); } "
                                   "carry { type rotating; origin (-1 0); omega -0.7; } }"),
                        refs2, {0.3, 1.1});
    const std::vector<Vec<3>> refs3{{0.3, -0.2, 0.4}, {1.5, 0.7, -1}};
    checkDerivatives<3>(*motion<3>("type rotating; origin (0 0.2 0); axis (1 1 0); omegaTable ((0 0.5) (1 2));"), refs3, {0.4, 0.8});
    checkDerivatives<3>(*motion<3>("type multiMotion; motions { a { type rotating; origin (0 0 0); axis (0 0 1); omegaTable ((0 0) (1 2)); } "
                                   "b { type rotating; origin (1 0 0); axis (1 0 0); omega 0.8; } }"),
                        refs3, {0.4, 0.8});
}

TEST_CASE("wall motions: wrong entries name the keyword and the valid choices", "[walls][input]") {
    auto err = [](const std::string& text) { return std::string(testsupport::errorOf([&] { motion<2>(text); }).what()); };
    CHECK_THAT(err("type spinning; omega 1;"), Contains("fixed") && Contains("multiMotion") && Contains("rotating") && Contains("translating"));
    CHECK_THAT(err("type rotating; origin (0 0); omega 1; omegaTable ((0 1));"), Contains("exactly one of 'omega'"));
    CHECK_THAT(err("type rotating; origin (0 0);"), Contains("exactly one of 'omega'"));
    CHECK_THAT(err("type rotating; origin (0 0); omega 1; axis (1 0 0);"), Contains("rotates about z"));
    CHECK_THAT(err("type rotating; origin (0 0); omegaTable ((0 1) (0 2));"), Contains("increase"));
    CHECK_THAT(err("type rotating; origin (0 0); omegaTable ((0 1 2));"), Contains("each row is (time value)"));
    CHECK_THAT(err("type rotating; origin (0 0); omega nan;"), Contains("omega"));
    CHECK_THAT(err("type translating; velocity (1);"), Contains("expected 2 components"));
    CHECK_THAT(err("type translating; velocity (1 0); speed 2;"), Contains("speed"));
    CHECK_THAT(err("type multiMotion; motions { }"), Contains("at least one motion"));
}
