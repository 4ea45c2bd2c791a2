#pragma once
// constant/liquidProperties and constant/g.
#include "sph/liquid/EquationOfState.hpp"

#include <memory>
#include <string>

namespace sph {

class Dictionary;

struct LiquidProperties {
    Real rho0 = 1000;          // rest density [kg/m^3]
    Real c0 = 10;              // speed of sound [m/s]
    Real mu = 1e-3;            // dynamic viscosity [Pa s]
    std::shared_ptr<const EquationOfState> eos;  // equationOfState { type ...; } (default tait)
    Real nu() const { return mu / rho0; }

    // c0, or Tait's B (not both), MODEL.md §3.
    static LiquidProperties read(const Dictionary& d);
};

template <int D>
Vec<D> readGravity(const Dictionary& g);

}  // namespace sph
