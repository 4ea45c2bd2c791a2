// The build without MPI: -parallel is refused with the reason.
#include "sph/dictionary/InputError.hpp"
#include "sph/parallel/StartParallel.hpp"

namespace sph {

void startParallel(int&, char**&) {
    throw InputError("-parallel: this build of soilSPH has no MPI (install libopenmpi-dev and rebuild: ./Allwmake)");
}
bool parallelBuilt() { return false; }

}  // namespace sph
