#include "sph/soil/SuctionLaw.hpp"

#include "sph/dictionary/Dictionary.hpp"

namespace sph {

template class RunTimeSelection<SuctionLaw, const Dictionary&>;

}  // namespace sph
