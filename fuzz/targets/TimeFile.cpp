// A time folder's time file, as a restart reads it.
#include "FuzzTargets.hpp"

#include "sph/dictionary/InputError.hpp"
#include "sph/time/TimeState.hpp"

#include <filesystem>

namespace sph::fuzz {

int timeFile(const std::uint8_t* data, std::size_t size) {
    const std::string path = writeInput("time", data, size);
    try {
        const TimeState s = readTimeState(std::filesystem::path(path).parent_path().string(), 0);
        checkPhases(std::filesystem::path(path).parent_path().string(), s);
    } catch (const InputError&) {
    }
    return 0;
}

}  // namespace sph::fuzz

SPH_FUZZ_ENTRY(timeFile)
