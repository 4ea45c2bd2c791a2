#pragma once
// constant/liquidProperties and constant/g.
#include "sph/liquid/TaitEOS.hpp"

#include <string>

namespace sph {

class Dictionary;

struct LiquidProperties {
    TaitEOS eos;
    Real mu = 1e-3;            // dynamic viscosity [Pa s]
    Real nu() const { return mu / eos.rho0; }

    // Gives c0 or B (not both), MODEL.md §3.
    static LiquidProperties read(const Dictionary& d);
};

template <int D>
Vec<D> readGravity(const Dictionary& g);

}  // namespace sph
