#include "sph/soil/PermeabilityLaw.hpp"

#include "sph/dictionary/Dictionary.hpp"

namespace sph {

template class RunTimeSelection<PermeabilityLaw, const Dictionary&>;

}  // namespace sph
