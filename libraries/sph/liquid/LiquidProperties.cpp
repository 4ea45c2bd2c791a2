#include "sph/liquid/LiquidProperties.hpp"

#include "sph/dictionary/Dictionary.hpp"

#include <cmath>

namespace sph {

LiquidProperties LiquidProperties::read(const Dictionary& d) {
    d.checkKeys({"rho0", "mu", "c0", "B", "gamma"});
    LiquidProperties lp;
    lp.eos.rho0 = d.getPositive("rho0");
    lp.mu = d.found("mu") ? d.getInRange("mu", 0, 1e6) : 1e-3;
    lp.eos.gamma = d.found("gamma") ? d.getInRange("gamma", 1, 20) : 7;
    const bool hasC = d.found("c0"), hasB = d.found("B");
    if (hasC == hasB)
        d.fail(hasC ? "B" : "rho0", "give exactly one of 'c0' (speed of sound, m/s) or 'B' (Tait stiffness, Pa)");
    if (hasC) {
        lp.eos.c0 = d.getPositive("c0");
        lp.eos.B = lp.eos.rho0 * lp.eos.c0 * lp.eos.c0 / lp.eos.gamma;
    } else {
        lp.eos.B = d.getPositive("B");
        lp.eos.c0 = std::sqrt(lp.eos.gamma * lp.eos.B / lp.eos.rho0);
    }
    return lp;
}

template <int D>
Vec<D> readGravity(const Dictionary& d) {
    d.checkKeys({"value", "dimensions"});
    const auto v = d.get<std::vector<double>>("value");
    if (v.size() != 2 && v.size() != 3) d.fail("value", "expected 2 or 3 components");
    if (int(v.size()) < D) d.fail("value", "the case is 3D: give 3 components");
    if (D == 2 && v.size() == 3 && v[2] != 0) d.fail("value", "the case is 2D: the z component must be 0");
    Vec<D> g;
    for (int k = 0; k < D; ++k) g[k] = v[k];
    return g;
}

template Vec<2> readGravity<2>(const Dictionary&);
template Vec<3> readGravity<3>(const Dictionary&);

}  // namespace sph
