#pragma once
// Green-Ampt reference solution for a water column ponded on dry soil in a
// vertical tube (falling ponding depth): the theory the SPH water-absorption
// run is compared against (utility sphGreenAmpt).
//
// Set-up: soil top at y = y0; at t = 0 a pond of depth H0 stands on it and the
// soil below is at its initial water content. The water enters as a sharp
// front (piston flow): the wetted zone 0 <= depth <= z(t) is saturated and
// has taken up deltaTheta = theta_s - theta_i of water per unit volume, so the
// pond (same cross-section as the soil) falls as
//     H(t) = H0 - deltaTheta z(t)                    while H >= 0.
// Darcy across the wetted zone, with the total head H above the surface and
// -hf - z at the front (hf: wetting-front suction head, e.g. the Hazen
// capillary height when suction is modelled, 0 without), gives the front speed
//     dz/dt = q / deltaTheta = (K / deltaTheta) (H + z + hf) / z
//           = (K / deltaTheta) (a + b z) / z,   a = H0 + hf,  b = 1 - deltaTheta.
// Separating, t(z) = (deltaTheta / K) Int_0^z s / (a + b s) ds, i.e.
//     t(z) = (deltaTheta / K) [ z/b - (a/b^2) ln(1 + b z/a) ]        (b > 0)
//          = (deltaTheta z^2 / (K a)) g(x),  x = b z / a,  g(x) = (x - ln(1 + x)) / x^2,
// with g(0) = 1/2: the b -> 0 (deltaTheta = 1) limit t = deltaTheta z^2 / (2 K a).
// The second form is what is evaluated: g by its series
//     g(x) = sum_{n>=0} (-1)^n x^n / (n + 2) = 1/2 - x/3 + x^2/4 - ...
// for x < 0.1, and (x - log1p(x)) / x^2 above, so there is no cancellation
// for small b z / a (b = 0 exactly is the series' first term).
// z(t) is the inverse of this monotone (increasing, convex) t(z): Newton
// steps kept inside a bisection bracket.
//
// Valid until the pond is absorbed: z = zMax = H0 / deltaTheta (H = 0) at
// t = pondExhaustedTime() = t(zMax). After that the surface is no longer
// ponded and this solution does not apply: the functions here refuse depths
// beyond zMax and times beyond pondExhaustedTime() (std::domain_error), and
// sphGreenAmpt stops its table there.
#include <string>

namespace sph {

struct GreenAmptInput {
    double K = 0;                 // saturated hydraulic conductivity of the wetted zone [m/s], > 0
    double deltaTheta = 0;        // water content gained across the front, theta_s - theta_i, 0 < . <= 1
    double pondingDepth = 0;      // H0, the pond's initial depth [m], > 0
    double wettingFrontHead = 0;  // hf, suction head at the front [m], >= 0 (0: no suction)
    double soilSurface = 0;       // y0, the level of the soil top [m]

    // Throws sph::InputError naming the first non-physical (or non-finite) value.
    void validate() const;
};

class GreenAmpt {
public:
    explicit GreenAmpt(const GreenAmptInput& in);  // validates `in`

    const GreenAmptInput& input() const { return in_; }
    double a() const { return a_; }  // H0 + hf [m]
    double b() const { return b_; }  // 1 - deltaTheta

    double exhaustedDepth() const { return zMax_; }          // H0 / deltaTheta [m]
    double pondExhaustedTime() const { return tMax_; }        // t(H0 / deltaTheta) [s]

    // t(z) for 0 <= z <= exhaustedDepth().
    double timeAtDepth(double z) const;
    // z(t) for 0 <= t <= pondExhaustedTime(); z(pondExhaustedTime()) = exhaustedDepth() exactly.
    double depthAtTime(double t) const;
    // H(t) = H0 - deltaTheta z(t) (0 exactly at pondExhaustedTime()).
    double pondingDepthAtTime(double t) const;
    // The column's ends: the pond's surface y0 + H(t) and the front y0 - z(t).
    double upperEndAtTime(double t) const { return in_.soilSurface + pondingDepthAtTime(t); }
    double lowerEndAtTime(double t) const { return in_.soilSurface - depthAtTime(t); }
    // dz/dt = (K / deltaTheta) (a + b z) / z for 0 < z <= exhaustedDepth().
    double frontSpeedAtDepth(double z) const;

    // g(x) = (x - ln(1 + x)) / x^2 for x >= 0, without cancellation (g(0) = 1/2).
    static double g(double x);

private:
    void checkDepth(double z, const char* what) const;

    GreenAmptInput in_;
    double a_, b_, zMax_, tMax_;
};

}  // namespace sph
