// A time folder's particle file (ascii or binary), read as 2D and as 3D.
#include "FuzzTargets.hpp"

#include "sph/dictionary/InputError.hpp"
#include "sph/io/ParticleFile.hpp"

namespace sph::fuzz {

namespace {

template <int D>
void read(const std::string& path) {
    ParticleSet<D> set;
    try {
        const auto h = readParticleFile<D>(path, set);
        if (set.size() != h.count) __builtin_trap();  // the header's count is what was read
    } catch (const InputError&) {
    }
}

}  // namespace

int particleFile(const std::uint8_t* data, std::size_t size) {
    const std::string path = writeInput("liquid", data, size);
    try {
        (void)readParticleHeader(path);
    } catch (const InputError&) {
    }
    read<2>(path);
    read<3>(path);
    return 0;
}

}  // namespace sph::fuzz

SPH_FUZZ_ENTRY(particleFile)
