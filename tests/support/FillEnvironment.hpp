#pragma once
// The water and gravity the fill tests give sphFill: rho0 1000 kg/m^3,
// c0 20 m/s (Tait, gamma 7), g = 9.81 m/s^2 along -y, mu 1e-3 Pa s.
#include "sph/dictionary/Dictionary.hpp"
#include "sph/geometry/RegionFiller.hpp"

namespace sph::testsupport {

inline std::shared_ptr<const EquationOfState> fillWater() {
    return EquationOfStateSelection::make("tait", Dictionary::fromString("type tait; gamma 7;"), 1000, 20);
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
