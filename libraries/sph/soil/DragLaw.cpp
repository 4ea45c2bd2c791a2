#include "sph/soil/DragLaw.hpp"

#include "sph/dictionary/Dictionary.hpp"

namespace sph {

template class RunTimeSelection<DragLaw, const Dictionary&>;

}  // namespace sph
