#pragma once
// The water and gravity the fill tests give sphFill: rho0 1000 kg/m^3,
// c0 20 m/s (Tait, gamma 7), g = 9.81 m/s^2 along -y, mu 1e-3 Pa s.
#include "sph/geometry/RegionFiller.hpp"

namespace sph::testsupport {

inline TaitEOS fillWater() {
    TaitEOS e;
    e.rho0 = 1000;
    e.gamma = 7;
    e.c0 = 20;
    e.B = e.rho0 * e.c0 * e.c0 / e.gamma;
    return e;
}

template <int D>
FillEnvironment<D> fillEnvironment(bool withMu = true) {
    FillEnvironment<D> env;
    env.eos = fillWater();
    if (withMu) env.mu = 1e-3;
    Vec<D> g = Vec<D>::Zero();
    g[1] = -9.81;
    env.g = g;
    return env;
}

}  // namespace sph::testsupport
