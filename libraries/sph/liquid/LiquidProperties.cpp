#include "sph/liquid/LiquidProperties.hpp"

#include "sph/dictionary/Dictionary.hpp"

#include <cmath>
#include <sstream>

namespace sph {

LiquidProperties LiquidProperties::read(const Dictionary& d) {
    d.checkKeys({"rho0", "mu", "c0", "B", "gamma", "equationOfState"});
    LiquidProperties lp;
    // Liquids and slurries lie within 500-15000 kg/m^3 (mercury 13,500): the bounds only catch a slip.
    lp.rho0 = d.getInRange("rho0", 100, 50000);
    lp.mu = d.found("mu") ? d.getInRange("mu", 0, 1e6) : 1e-3;
    const auto names = EquationOfStateSelection::names();
    if (d.found("equationOfState") && !d.isDict("equationOfState")) {
        std::string list;
        for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
        d.fail("equationOfState", "expected a sub-dictionary { type tait; ... }; registered types: " + list);
    }
    const Dictionary* eosDict = d.subDictPtr("equationOfState");
    // Top-level gamma and B are Tait's shorthand (cases written before
    // equationOfState): they stay valid without the sub-dictionary.
    if (eosDict)
        for (const char* k : {"gamma", "B"})
            if (d.found(k)) d.fail(k, std::string("'") + k + "' belongs inside equationOfState { type tait; gamma 7; } (or give no equationOfState)");
    const std::string type = eosDict ? eosDict->getWord("type", names) : "tait";
    const Real gamma = d.found("gamma") ? d.getInRange("gamma", 1, 20) : 7;
    const bool hasC = d.found("c0"), hasB = !eosDict && d.found("B");
    if (hasC == hasB)
        d.fail(hasC ? "B" : "rho0", eosDict ? "give the speed of sound 'c0' [m/s]"
                                            : "give exactly one of 'c0' (speed of sound, m/s) or 'B' (Tait stiffness, Pa)");
    lp.c0 = hasC ? d.getPositive("c0") : std::sqrt(gamma * d.getPositive("B") / lp.rho0);
    // Weakly compressible SPH takes c0 ~ 10 |v|max (10-100 m/s); water's own is
    // 1480 m/s. Beyond 1e4 m/s the time step would vanish: a slip.
    if (!(lp.c0 <= 1e4)) {
        std::ostringstream o;
        o << "gives a speed of sound c0 = " << lp.c0 << " m/s; at most 1e4 m/s (the time step scales as h/c0)";
        d.fail(hasC ? "c0" : "B", o.str());
    }
    if (eosDict) {
        lp.eos = EquationOfStateSelection::make(type, *eosDict, lp.rho0, lp.c0);
    } else {
        std::ostringstream o;
        o.precision(17);
        o << "type tait; gamma " << gamma << ";";
        lp.eos = EquationOfStateSelection::make("tait", Dictionary::fromString(o.str(), d.fileName()), lp.rho0, lp.c0);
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
    // 1000 g is beyond a geotechnical centrifuge (about 200 g): a larger value is a slip.
    if (!g.allFinite() || g.norm() > 1e4) d.fail("value", "gravity must be finite and at most 1e4 m/s^2 in magnitude");
    return g;
}

template Vec<2> readGravity<2>(const Dictionary&);
template Vec<3> readGravity<3>(const Dictionary&);

}  // namespace sph
