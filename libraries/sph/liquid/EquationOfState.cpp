#include "sph/liquid/EquationOfState.hpp"

#include "sph/dictionary/Dictionary.hpp"

namespace sph {

template class RunTimeSelection<EquationOfState, const Dictionary&, Real, Real>;

}  // namespace sph
