// muI: the mu(I) rheology of dense granular flow (GDR MiDi 2004; Jop, Forterre
// & Pouliquen 2006) as an elastoplastic law: a Drucker-Prager cone without
// cohesion whose friction grows with the inertial number,
//   sqrt(J2) <= mu(I) p,   mu(I) = mu_s + (mu_2 - mu_s)/(I0/I + 1),
//   I = |gamma_dot| d / sqrt(p/rho_s),  |gamma_dot| = sqrt(2 D':D'),
// p = -I1/3 the pressure (compression positive), D' the deviatoric strain
// rate, d the grain diameter and rho_s the grains' density. At rest (I -> 0)
// it is a Drucker-Prager soil of friction mu_s; in rapid flow the friction
// rises to mu_2, which a rate-independent cone cannot (Lagree, Staron & Popinet
// 2011 needed it for column collapses; docs/theory.md).
// The flow is incompressible (no dilatancy), and in plane strain mu is the
// sine of the in-plane Mohr-Coulomb angle, as tan of Jop's inclined-plane
// angle (the shear over the normal stress with isotropic normal stresses).
// The return is Drucker-Prager's radial one with mu at this step's I: the
// deviator is scaled back to mu(I) p. Tension: a point at p <= 0 carries no stress.
#include "sph/dictionary/Dictionary.hpp"
#include "sph/soil/ConstitutiveLaw.hpp"

#include <cmath>
#include <sstream>

namespace sph {

namespace {

class MuIRheology final : public ConstitutiveLawOf<MuIRheology> {
public:
    explicit MuIRheology(const Dictionary& d)
        : el_((d.checkKeys({"type", "E", "nu", "muS", "mu2", "I0", "grainDiameter", "grainDensity"}), d)) {
        muS_ = d.getInRange("muS", 0.01, 2);
        mu2_ = d.getInRange("mu2", 0.01, 2);
        if (mu2_ < muS_) d.fail("mu2", "the friction of rapid flow mu2 must not be below the static muS (" + std::to_string(muS_) + ")");
        I0_ = d.getInRange("I0", 1e-6, 10);
        dGrain_ = d.getInRange("grainDiameter", 1e-7, 1);
        rhoGrain_ = d.getInRange("grainDensity", 1, 1e5);
    }

    // The friction at inertial number I (I >= 0).
    Real mu(Real I) const { return I > 0 ? muS_ + (mu2_ - muS_) / (I0_ / I + 1) : muS_; }

    void updateOne(const Tensor& eps, const Tensor& w, Real dt, Tensor& sigma, SoilPointState& state) const {
        Tensor trial = jaumannRotation(sigma, w, dt) + el_.stressIncrement(dt * eps);
        const Real I1 = trial.trace(), p = -I1 / 3;
        if (p <= 0) {  // no tension, and no strength without pressure
            sigma.setZero();
            return;
        }
        Tensor s = trial + p * Tensor::Identity();
        const Real q = std::sqrt(Real(0.5) * (s.array() * s.array()).sum());
        const Tensor dDev = eps - (eps.trace() / 3) * Tensor::Identity();
        const Real rate = std::sqrt(2 * (dDev.array() * dDev.array()).sum());
        const Real limit = mu(rate * dGrain_ / std::sqrt(p / rhoGrain_)) * p;
        if (q > limit) {
            state.plasticStrain += (q - limit) / el_.G;
            s *= limit / q;
        }
        sigma = s - p * Tensor::Identity();
    }
    Real pWaveSpeed(Real density) const override { return el_.pWaveSpeed(density); }
    Real restLateralRatio() const override { return el_.restLateralRatio(); }
    std::string describe() const override {
        std::ostringstream o;
        o << "mu(I) rheology (E " << el_.E << " Pa, nu " << el_.nu << ", mu_s " << muS_ << ", mu_2 " << mu2_ << ", I0 " << I0_
          << ", grains " << dGrain_ << " m at " << rhoGrain_ << " kg/m^3)";
        return o.str();
    }

private:
    IsotropicElasticity el_;
    Real muS_ = 0, mu2_ = 0, I0_ = 0, dGrain_ = 0, rhoGrain_ = 0;
};

const ConstitutiveLawSelection::Add<MuIRheology> registered("muI");

}  // namespace

}  // namespace sph
