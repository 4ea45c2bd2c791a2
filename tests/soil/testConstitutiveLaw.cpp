// Soil constitutive laws at a material point: elastic K0 = nu/(1 - nu) under
// oedometric strain, Drucker-Prager's return onto the yield surface with the
// dilatancy it is given, the apex and tension cut-off, mu(I)'s rate-dependent
// friction, the Jaumann rate's rotation, and the input errors.
#include "sph/dictionary/Dictionary.hpp"
#include "sph/dictionary/InputError.hpp"
#include "sph/soil/ConstitutiveLaw.hpp"
#include "../support/ErrorOf.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <memory>

using namespace sph;
using Catch::Matchers::Contains;

namespace {

std::unique_ptr<ConstitutiveLaw> law(const std::string& text) {
    const Dictionary d = Dictionary::fromString(text, "soilProperties");
    return ConstitutiveLawSelection::make(d.getWord("type", ConstitutiveLawSelection::names()), d);
}

Real I1(const Tensor& s) { return s.trace(); }
Real sqrtJ2(const Tensor& s) {
    const Tensor d = s - (s.trace() / 3) * Tensor::Identity();
    return std::sqrt(0.5 * (d.array() * d.array()).sum());
}

// Drives one point with a constant strain rate (and spin) for `steps` steps of dt.
Tensor drive(const ConstitutiveLaw& l, Tensor sigma, const Tensor& eps, int steps, Real dt, SoilPointState& st,
             const Tensor& w = Tensor::Zero()) {
    for (int k = 0; k < steps; ++k) l.updateStresses(&eps, &w, dt, &sigma, &st, 1);
    return sigma;
}

Tensor isotropic(Real p) { return p * Tensor::Identity(); }

// The plane-strain match for the flow rule (DruckerPrager.cpp): the cone's
// alpha_phi and k_c for phi, c and the potential's alpha_psi.
struct Cone {
    Real aPhi, kc, aPsi;
};
Cone planeStrainCone(Real phiDeg, Real c, Real psiDeg) {
    const Real tp = std::tan(psiDeg * M_PI / 180), aPsi = tp / std::sqrt(9 + 12 * tp * tp);
    const Real s = std::sin(phiDeg * M_PI / 180), root = std::sqrt(1 - 3 * aPsi * aPsi);
    const Real aPhi = s / (3 * (root + aPsi * s));
    return {aPhi, c * std::cos(phiDeg * M_PI / 180) * (1 - 3 * aPhi * aPsi) / root, aPsi};
}

}  // namespace

TEST_CASE("constitutive laws: oedometric compression gives K0 = nu/(1 - nu) while elastic", "[soil][constitutive]") {
    for (const std::string type : {"linearElastic", "DruckerPrager"}) {
        for (Real nu : {0.2, 0.3, 0.45}) {
            INFO(type << ", nu " << nu);
            // Strong enough not to yield under this small strain (phi 40, c 1 MPa).
            const auto l = law("type " + type + "; E 1e7; nu " + std::to_string(nu) + ";" + (type == "DruckerPrager" ? " phi 40; c 1e6;" : ""));
            Tensor eps = Tensor::Zero();
            eps(1, 1) = -1;  // vertical compression, no lateral strain
            SoilPointState st;
            const Tensor s = drive(*l, Tensor::Zero(), eps, 100, 1e-6, st);
            CHECK(s(0, 0) / s(1, 1) == Approx(nu / (1 - nu)).epsilon(1e-12));
            CHECK(s(2, 2) / s(1, 1) == Approx(nu / (1 - nu)).epsilon(1e-12));
            // sigma_v = E_oed eps, E_oed = E (1 - nu)/((1 + nu)(1 - 2 nu)).
            CHECK(-s(1, 1) == Approx(1e7 * (1 - nu) / ((1 + nu) * (1 - 2 * nu)) * 1e-4).epsilon(1e-12));
            CHECK(st.plasticStrain == 0);
            CHECK(l->pWaveSpeed(2000) == Approx(std::sqrt(1e7 * (1 - nu) / ((1 + nu) * (1 - 2 * nu)) / 2000)).epsilon(1e-12));
        }
    }
}

TEST_CASE("Drucker-Prager: sheared past yield, the stress stays on the cone and dilates as psi says", "[soil][constitutive]") {
    for (Real psi : {0.0, 10.0, 30.0}) {
        INFO("psi " << psi);
        const Real phi = 30, c = 5e3;
        const auto l = law("type DruckerPrager; E 1e7; nu 0.3; phi 30; c 5e3; psi " + std::to_string(psi) + ";");
        const auto [aPhi, kc, aPsi] = planeStrainCone(phi, c, psi);
        Tensor eps = Tensor::Zero();
        eps(0, 1) = eps(1, 0) = 1;  // simple shear
        SoilPointState st;
        const Tensor s0 = isotropic(-50e3);  // 50 kPa confinement
        Tensor s = s0;
        bool yielded = false;
        Real lastI1 = I1(s);
        for (int k = 0; k < 400; ++k) {
            s = drive(*l, s, eps, 1, 1e-5, st);
            const Real f = aPhi * I1(s) + sqrtJ2(s) - kc;
            CHECK(f <= 1e-9 * kc);
            if (st.plasticStrain > 0) {
                if (yielded) {
                    CHECK(f == Approx(0).margin(1e-9 * kc));  // on the surface, not inside, not outside
                    // Plastic volume change: dI1 = -9 K alpha_psi dlambda (none for psi = 0).
                    if (psi == 0) CHECK(I1(s) == Approx(lastI1).margin(1e-6));
                    // Shear at constant volume: the plastic dilation is taken up elastically, so the
                    // soil presses harder on what holds it (I1 falls, more compressive), as dense sand does undrained.
                    else CHECK(I1(s) < lastI1);
                }
                yielded = true;
            }
            lastI1 = I1(s);
        }
        REQUIRE(yielded);
        if (psi > 0) {
            // Non-associated flow: over the plastic part, dI1/dlambda = -9 K alpha_psi exactly.
            const Real K = 1e7 / (3 * (1 - 2 * 0.3));
            CHECK((I1(s) - I1(s0)) / st.plasticStrain == Approx(-9 * K * aPsi).epsilon(1e-9));
        }
    }
}

TEST_CASE("Drucker-Prager: sheared in plane strain to steady flow, the in-plane stress is at Mohr-Coulomb's limit for any psi", "[soil][constitutive]") {
    // Shear with no out-of-plane strain, from an isotropic 50 kPa, with the
    // in-plane dilation the flow rule takes (sin psi per unit of principal
    // strain difference; none for psi 0): once the flow is steady the stress
    // no longer changes, so the out-of-plane plastic strain is zero too, and
    // the in-plane radius t = (s1 - s3)/2 must equal -p sin(phi) + c cos(phi),
    // p the in-plane mean: a plane-strain Mohr-Coulomb soil's strength,
    // whatever its dilatancy. (The associated form of the match gave 28.7
    // degrees for psi 0.)
    for (Real psi : {0.0, 10.0, 30.0})
        for (Real c : {0.0, 5e3}) {
            INFO("psi " << psi << ", c " << c);
            const auto l = law("type DruckerPrager; E 1e7; nu 0.3; phi 30; c " + std::to_string(c) + "; psi " + std::to_string(psi) + ";");
            Tensor eps = Tensor::Zero();
            eps(0, 1) = eps(1, 0) = 1;
            eps(0, 0) = eps(1, 1) = std::sin(psi * M_PI / 180);
            SoilPointState st;
            Tensor s = isotropic(-50e3), previous = s;
            for (int k = 0; k < 200; ++k) {
                previous = s;
                s = drive(*l, s, eps, 100, 1e-5, st);
            }
            REQUIRE(st.plasticStrain > 0);
            CHECK((s - previous).norm() < 1e-6 * s.norm());  // steady
            const Real p = (s(0, 0) + s(1, 1)) / 2;
            const Real t = std::sqrt(0.25 * std::pow(s(0, 0) - s(1, 1), 2) + s(0, 1) * s(0, 1));
            CHECK(t == Approx(-p * std::sin(M_PI / 6) + c * std::cos(M_PI / 6)).epsilon(1e-6));
        }
}

TEST_CASE("Drucker-Prager: pulled apart, the stress goes to the apex and the tension cut-off", "[soil][constitutive]") {
    const auto l = law("type DruckerPrager; E 1e7; nu 0.3; phi 30; c 5e3;");
    SoilPointState st;
    const Tensor s = drive(*l, Tensor::Zero(), Tensor::Identity(), 50, 1e-4, st);  // isotropic extension
    CHECK(I1(s) / 3 == Approx(5e3 / std::tan(M_PI / 6)).epsilon(1e-12));  // Mohr-Coulomb's apex, c cot(phi), for psi 0
    CHECK(sqrtJ2(s) == Approx(0).margin(1e-9));
    // A cohesionless sand carries no tension at all.
    const auto sand = law("type DruckerPrager; E 1e7; nu 0.3; phi 35; c 0;");
    SoilPointState st2;
    Tensor e = Tensor::Zero();
    e(1, 1) = 1;
    const Tensor s2 = drive(*sand, isotropic(-1e3), e, 100, 1e-4, st2);
    const Real a35 = planeStrainCone(35, 0, 0).aPhi;
    CHECK(I1(s2) <= 1e-9);                          // no mean tension
    CHECK(a35 * I1(s2) + sqrtJ2(s2) <= 1e-9 * 1e3);  // on or inside the cone through the origin
    // tensileStrength caps the mean stress below the apex.
    const auto capped = law("type DruckerPrager; E 1e7; nu 0.3; phi 30; c 5e3; tensileStrength 1e3;");
    SoilPointState st3;
    CHECK(I1(drive(*capped, Tensor::Zero(), Tensor::Identity(), 50, 1e-4, st3)) / 3 == Approx(1e3).epsilon(1e-12));
}

TEST_CASE("mu(I): sheared to steady flow, sqrt(J2)/p is mu(I) at the flow's inertial number", "[soil][constitutive]") {
    // Glass beads (Jop, Forterre & Pouliquen 2006): mu_s 0.38, mu_2 0.64, I0 0.279.
    const Real muS = 0.38, mu2 = 0.64, I0 = 0.279, d = 1e-3, rhoS = 2500, p = 5e3;
    const auto l = law("type muI; E 1e7; nu 0.3; muS 0.38; mu2 0.64; I0 0.279; grainDiameter 1e-3; grainDensity 2500;");
    // Simple shear at rate gamma_dot (D_xy = gamma_dot/2): I = gamma_dot d / sqrt(p/rho_s).
    for (Real I : {0.0, 0.01, I0, 10 * I0}) {
        INFO("I = " << I);
        const Real gammaDot = std::max(I * std::sqrt(p / rhoS) / d, Real(1e-3));  // the static case at I = 7e-7
        const Real Iflow = gammaDot * d / std::sqrt(p / rhoS);
        Tensor eps = Tensor::Zero();
        eps(0, 1) = eps(1, 0) = gammaDot / 2;
        SoilPointState st;
        const Real dt = 1e-3 / gammaDot;  // shear strain steps of 1e-3, 5 in all
        const Tensor s = drive(*l, isotropic(-p), eps, 5000, dt, st);
        REQUIRE(st.plasticStrain > 0);
        CHECK(I1(s) / 3 == Approx(-p).epsilon(1e-12));  // incompressible flow: the pressure stays
        const Real expected = muS + (mu2 - muS) * Iflow / (I0 + Iflow);
        CHECK(sqrtJ2(s) / p == Approx(expected).epsilon(1e-6));
    }
    // Pulled apart, it carries nothing.
    SoilPointState st;
    const Tensor s = drive(*l, isotropic(-1e3), Tensor::Identity(), 100, 1e-4, st);
    CHECK(s.norm() == 0);
}

TEST_CASE("constitutive laws: the Jaumann rate turns a stress with the material and keeps its invariants", "[soil][constitutive]") {
    const auto l = law("type linearElastic; E 1e7; nu 0.3;");
    Tensor s = Tensor::Zero();
    s(0, 0) = -100e3;
    s(1, 1) = -20e3;
    s(2, 2) = -40e3;
    Tensor w = Tensor::Zero();
    w(1, 0) = 1;  // spin about z: v = (-y, x), rate 1 rad/s
    w(0, 1) = -1;
    SoilPointState st;
    const int steps = 20000;
    const Tensor r = drive(*l, s, Tensor::Zero(), steps, M_PI / 2 / steps, st, w);  // a quarter turn
    CHECK(r(0, 0) == Approx(-20e3).epsilon(2e-3));  // the axes swapped
    CHECK(r(1, 1) == Approx(-100e3).epsilon(2e-3));
    CHECK(r(2, 2) == -40e3);
    CHECK(r.trace() == Approx(s.trace()).epsilon(1e-12));
}

TEST_CASE("constitutive laws: bad entries name the keyword", "[soil][constitutive][input]") {
    auto err = [](const std::string& text) { return std::string(testsupport::errorOf([&] { law(text); }).what()); };
    CHECK_THAT(err("type MohrCoulomb; E 1e7; nu 0.3;"), Contains("DruckerPrager") && Contains("linearElastic"));
    CHECK_THAT(err("type DruckerPrager; E 1e7; nu 0.3; phi 30; c 0; psi 35;"), Contains("psi") && Contains("must not exceed"));
    CHECK_THAT(err("type DruckerPrager; E 1e7; nu 0.5; phi 30; c 0;"), Contains("nu"));
    CHECK_THAT(err("type DruckerPrager; E -1; nu 0.3; phi 30; c 0;"), Contains("'E'"));
    CHECK_THAT(err("type DruckerPrager; E 1e7; nu 0.3; phi 0; c 0;"), Contains("no strength"));
    CHECK_THAT(err("type DruckerPrager; E 1e7; nu 0.3; phi 30; c 5e3; tensileStrength 1e9;"), Contains("apex"));
    CHECK_THAT(err("type DruckerPrager; E 1e7; nu 0.3; phi 30; c 0; match outer;"), Contains("planeStrain"));
    CHECK_THAT(err("type linearElastic; E 1e7; nu 0.3; phi 30;"), Contains("phi"));
    CHECK_THAT(err("type muI; E 1e7; nu 0.3; muS 0.5; mu2 0.4; I0 0.3; grainDiameter 1e-3; grainDensity 2500;"), Contains("mu2") && Contains("muS"));
    CHECK_THAT(err("type muI; E 1e7; nu 0.3; muS 0.38; mu2 0.64; I0 0.279; grainDensity 2500;"), Contains("grainDiameter"));
}
