#pragma once
// Reading and writing one phase's particles as a time-folder file:
//   FoamFile { ... class particleSet; object liquid; }  dimension 2; count N;
//   spacing 0.01; fields (id:label position:vector ...); data
//   <one row per particle (ascii) | raw little-endian doubles and int64 (binary)>
// The header is a dictionary, so the same reader gives file:line errors.
#include "sph/particles/ParticleSet.hpp"

#include <string>

namespace sph {

struct ParticleFileHeader {
    int dimension = 0;
    std::size_t count = 0;
    Real spacing = 0;          // lattice spacing dp the particles were made with
    std::string format = "ascii";
    Phase phase = Phase::liquid;
};

// Reads only the header (the dimension decides which template the solver runs).
ParticleFileHeader readParticleHeader(const std::string& path);

template <int D>
void writeParticleFile(const std::string& path, ParticleSet<D>& set, Real spacing, bool binary);

// Reads into `set` (resized); fields in the file that the set lacks become extra fields.
template <int D>
ParticleFileHeader readParticleFile(const std::string& path, ParticleSet<D>& set);

}  // namespace sph
