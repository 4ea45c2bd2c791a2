#include "sph/soil/ConductivityLaw.hpp"

#include "sph/dictionary/Dictionary.hpp"

namespace sph {

template class RunTimeSelection<ConductivityLaw, const Dictionary&>;

}  // namespace sph
