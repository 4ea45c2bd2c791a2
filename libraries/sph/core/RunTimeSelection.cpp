#include "sph/core/RunTimeSelection.hpp"

namespace sph {

std::vector<std::string>& runTimeSelectionDuplicates() {
    static std::vector<std::string> d;
    return d;
}

}  // namespace sph
