#include "sph/soil/GreenAmpt.hpp"

#include "sph/dictionary/InputError.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace sph {

namespace {

std::string text(double v) {
    char buf[32];
    const auto r = std::to_chars(buf, buf + sizeof buf, v);
    return std::string(buf, r.ptr);
}

[[noreturn]] void invalid(const std::string& what, const std::string& rule, double v) {
    throw InputError("Green-Ampt: " + what + " must be " + rule + ", got " + text(v));
}

}  // namespace

void GreenAmptInput::validate() const {
    if (!(K > 0) || !std::isfinite(K)) invalid("the hydraulic conductivity K [m/s]", "finite and > 0", K);
    if (!(deltaTheta > 0 && deltaTheta <= 1))
        invalid("deltaTheta (theta_s - theta_i, the water content gained across the front)", "in (0, 1]", deltaTheta);
    if (!(pondingDepth > 0) || !std::isfinite(pondingDepth))
        invalid("the ponding depth H0 [m]", "finite and > 0", pondingDepth);
    if (!(wettingFrontHead >= 0) || !std::isfinite(wettingFrontHead))
        invalid("the wetting-front suction head hf [m]", "finite and >= 0", wettingFrontHead);
    if (!std::isfinite(soilSurface)) invalid("the soil surface level y0 [m]", "finite", soilSurface);
}

GreenAmpt::GreenAmpt(const GreenAmptInput& in) : in_(in) {
    in_.validate();
    a_ = in_.pondingDepth + in_.wettingFrontHead;
    b_ = 1 - in_.deltaTheta;
    zMax_ = in_.pondingDepth / in_.deltaTheta;
    tMax_ = timeAtDepth(zMax_);
}

double GreenAmpt::g(double x) {
    if (x < 0.1) {
        // 1/2 - x/3 + x^2/4 - ...: |terms| fall by more than 10x each, the sum is
        // done smallest first once the last significant term is known.
        double terms[24];
        int n = 0;
        double p = 1;
        for (; n < 24; ++n, p *= -x) {
            terms[n] = p / (n + 2);
            if (std::abs(terms[n]) < 1e-18) break;
        }
        double s = 0;
        for (int k = std::min(n, 23); k >= 0; --k) s += terms[k];
        return s;
    }
    return (x - std::log1p(x)) / (x * x);
}

void GreenAmpt::checkDepth(double z, const char* what) const {
    if (!(z >= 0 && z <= zMax_))
        throw std::domain_error(std::string("Green-Ampt: ") + what + " " + text(z) +
                                " m outside 0 .. " + text(zMax_) +
                                " m (the pond is absorbed at z = H0/deltaTheta; the solution ends there)");
}

double GreenAmpt::timeAtDepth(double z) const {
    checkDepth(z, "front depth");
    return in_.deltaTheta * z * z / (in_.K * a_) * g(b_ * z / a_);
}

double GreenAmpt::frontSpeedAtDepth(double z) const {
    checkDepth(z, "front depth");
    return in_.K / in_.deltaTheta * (a_ + b_ * z) / z;
}

double GreenAmpt::depthAtTime(double t) const {
    if (!(t >= 0 && t <= tMax_))
        throw std::domain_error("Green-Ampt: time " + text(t) + " s outside 0 .. " + text(tMax_) +
                                " s (the pond is absorbed at t = " + text(tMax_) + " s; the solution ends there)");
    if (t == 0) return 0;
    if (t == tMax_) return zMax_;
    const double dT = in_.deltaTheta, K = in_.K;
    // t(z) <= deltaTheta z^2 / (2 K a) (g <= 1/2): the b = 0 root is a lower bound.
    double lo = std::min(std::sqrt(2 * K * a_ * t / dT), zMax_), hi = zMax_;
    double z = lo;
    for (int it = 0; it < 200; ++it) {
        const double f = timeAtDepth(z) - t;
        if (f == 0) return z;
        (f < 0 ? lo : hi) = z;
        const double slope = dT * z / (K * (a_ + b_ * z));  // dt/dz > 0 for z > 0
        double next = slope > 0 ? z - f / slope : 0.5 * (lo + hi);
        if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
        const double tol = 4 * std::numeric_limits<double>::epsilon() * next;
        if (std::abs(next - z) <= tol || hi - lo <= tol) return next;
        z = next;
    }
    return z;
}

double GreenAmpt::pondingDepthAtTime(double t) const {
    const double z = depthAtTime(t);
    if (z == zMax_) return 0;
    return std::max(0.0, in_.pondingDepth - in_.deltaTheta * z);
}

}  // namespace sph
