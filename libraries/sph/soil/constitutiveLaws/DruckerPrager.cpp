// DruckerPrager: elastic-perfectly plastic soil (Bui et al. 2008), yield
//   f = alpha_phi I1 + sqrt(J2) - k_c <= 0   (tension positive)
// matched to Mohr-Coulomb's friction angle phi and cohesion c, in plane strain
// (default) or on the triaxial-compression meridian (the outer cone:
// alpha_phi = 2 sin phi/(sqrt3 (3 - sin phi)), k_c = 6 c cos phi/(sqrt3 (3 - sin phi))).
// Non-associated flow with the potential g = alpha_psi I1 + sqrt(J2), psi the
// dilatancy angle (default 0: no plastic volume change).
//
// The plane-strain match is the one for this flow rule (docs/theory.md): in
// plastic flow with no out-of-plane strain, s_zz = -2 alpha_psi sqrt(J2), and
// the cone gives the in-plane Mohr-Coulomb limit exactly when
//   alpha_phi = sin phi / (3 (sqrt(1 - 3 alpha_psi^2) + alpha_psi sin phi)),
//   k_c = c cos phi (1 - 3 alpha_phi alpha_psi) / sqrt(1 - 3 alpha_psi^2),
//   alpha_psi = tan psi / sqrt(9 + 12 tan^2 psi)  (the in-plane dilatancy psi).
// For psi = phi (associated) this is the familiar tan phi / sqrt(9 + 12 tan^2
// phi); for psi = 0, sin phi / 3 and c cos phi. The associated form used with
// psi = 0 (as before) gave 28.7 degrees of plane-strain friction for phi 30.
//
// The return is the exact closest-point projection for this cone: from the
// elastic trial stress, dlambda = f/(9 K alpha_phi alpha_psi + G) and
// sigma = trial - dlambda (3 K alpha_psi I + G s/sqrt(J2)), which lands on f = 0
// to round-off (Bui's scaling of s alone leaves f > 0 when psi > 0); a trial
// beyond the apex returns to the apex. A tension cut-off then caps the mean
// stress at `tensileStrength` (default: the apex, k_c/(3 alpha_phi); a
// cohesionless soil carries no tension).
#include "sph/dictionary/Dictionary.hpp"
#include "sph/soil/ConstitutiveLaw.hpp"

#include <cmath>
#include <limits>
#include <sstream>

namespace sph {

namespace {

class DruckerPrager final : public ConstitutiveLawOf<DruckerPrager> {
public:
    explicit DruckerPrager(const Dictionary& d) : el_((d.checkKeys({"type", "E", "nu", "phi", "c", "psi", "match", "tensileStrength"}), d)) {
        phi_ = d.getInRange("phi", 0, 60);
        c_ = d.getInRange("c", 0, 1e9);
        psi_ = d.found("psi") ? d.getInRange("psi", 0, 60) : 0;
        if (psi_ > phi_) d.fail("psi", "the dilatancy angle must not exceed the friction angle phi (" + std::to_string(phi_) + ")");
        if (phi_ == 0 && c_ == 0) d.fail("c", "phi 0 and c 0 is a soil with no strength: give a friction angle or a cohesion");
        match_ = d.getWordOrDefault("match", {"planeStrain", "triaxialCompression"}, "planeStrain");
        alphaPsi_ = alpha(psi_);
        const Real sp = std::sin(rad(phi_)), cp = std::cos(rad(phi_));
        if (match_ == "planeStrain") {
            const Real root = std::sqrt(1 - 3 * alphaPsi_ * alphaPsi_);
            alphaPhi_ = sp / (3 * (root + alphaPsi_ * sp));
            kc_ = c_ * cp * (1 - 3 * alphaPhi_ * alphaPsi_) / root;
        } else {
            alphaPhi_ = alpha(phi_);
            kc_ = 6 * c_ * cp / (std::sqrt(3.0) * (3 - sp));
        }
        const Real apex = alphaPhi_ > 0 ? kc_ / (3 * alphaPhi_) : std::numeric_limits<Real>::infinity();
        tension_ = apex;
        if (d.found("tensileStrength")) {
            tension_ = d.getInRange("tensileStrength", 0, 1e9);
            if (tension_ > apex) d.fail("tensileStrength", "exceeds the cone's apex, a mean stress of " + std::to_string(apex) + " Pa");
        }
    }

    void updateOne(const Tensor& eps, const Tensor& w, Real dt, Tensor& sigma, SoilPointState& state) const {
        Tensor trial = jaumannRotation(sigma, w, dt) + el_.stressIncrement(dt * eps);
        Real I1 = trial.trace();
        Tensor s = trial - (I1 / 3) * Tensor::Identity();
        const Real q = std::sqrt(Real(0.5) * (s.array() * s.array()).sum());
        const Real f = alphaPhi_ * I1 + q - kc_;
        if (f > 0) {
            const Real dl = f / (9 * el_.K * alphaPhi_ * alphaPsi_ + el_.G);
            const Real qNew = q - el_.G * dl;
            if (qNew > 0) {
                I1 -= 9 * el_.K * alphaPsi_ * dl;
                s *= qNew / q;
            } else {  // beyond the apex: the cone's tip
                I1 = kc_ / alphaPhi_;
                s.setZero();
            }
            state.plasticStrain += dl;
            trial = s + (I1 / 3) * Tensor::Identity();
        }
        // Tension cut-off on the mean stress.
        if (I1 / 3 > tension_) trial -= (I1 / 3 - tension_) * Tensor::Identity();
        sigma = trial;
    }
    Real pWaveSpeed(Real density) const override { return el_.pWaveSpeed(density); }
    Real restLateralRatio() const override { return el_.restLateralRatio(); }
    std::string describe() const override {
        std::ostringstream o;
        o << "Drucker-Prager (E " << el_.E << " Pa, nu " << el_.nu << ", phi " << phi_ << ", c " << c_ << " Pa, psi " << psi_
          << ", " << match_ << " match: alpha_phi " << alphaPhi_ << ", k_c " << kc_ << " Pa)";
        return o.str();
    }

private:
    static Real rad(Real deg) { return deg * M_PI / 180; }
    // The cone's slope for an angle: the plane-strain form (associated) or the outer cone's.
    Real alpha(Real angle) const {
        const Real t = std::tan(rad(angle)), s = std::sin(rad(angle));
        return match_ == "planeStrain" ? t / std::sqrt(9 + 12 * t * t) : 2 * s / (std::sqrt(3.0) * (3 - s));
    }

    IsotropicElasticity el_;
    Real phi_ = 0, c_ = 0, psi_ = 0, alphaPhi_ = 0, alphaPsi_ = 0, kc_ = 0, tension_ = 0;
    std::string match_;
};

const ConstitutiveLawSelection::Add<DruckerPrager> registered("DruckerPrager");

}  // namespace

}  // namespace sph
