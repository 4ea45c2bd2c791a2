#include "sph/soil/ConstitutiveLaw.hpp"

#include "sph/dictionary/Dictionary.hpp"

#include <cmath>
#include <stdexcept>

namespace sph {

template class RunTimeSelection<ConstitutiveLaw, const Dictionary&>;

IsotropicElasticity::IsotropicElasticity(Real e, Real n) : E(e), nu(n), K(e / (3 * (1 - 2 * n))), G(e / (2 * (1 + n))) {
    if (!(e > 0) || !(n >= 0 && n < 0.5)) throw std::invalid_argument("elasticity needs E > 0 and 0 <= nu < 0.5");
}

// Soils lie within E = 1e5 (soft clay) to 1e9 Pa (dense gravel, rock fill):
// the bounds catch a slip of units. nu = 0.5 is incompressible: no K.
IsotropicElasticity::IsotropicElasticity(const Dictionary& d)
    : IsotropicElasticity(d.getInRange("E", 1e3, 1e11), d.getInRange("nu", 0, 0.49)) {}

Real IsotropicElasticity::pWaveSpeed(Real density) const { return std::sqrt((K + 4 * G / 3) / density); }

}  // namespace sph
