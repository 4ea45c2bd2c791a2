#pragma once
// Legacy VTK (POLYDATA, one VERTEX per particle) for ParaView, plus the
// <case>.vtk.series index that makes ParaView show physical times.
#include "sph/particles/ParticleSet.hpp"

#include <string>
#include <vector>

namespace sph {

// Writes all phases of `p` into one file; point arrays: velocity, pressure,
// density, mass, phase, id and every extra field (absent ones are 0).
template <int D>
void writeVtk(const std::string& path, Particles<D>& p, bool binary, const std::string& title);

// Writes one set only (for example the particles that left the domain).
template <int D>
void writeVtk(const std::string& path, ParticleSet<D>& set, bool binary, const std::string& title);

class VtkSeries {
public:
    // Reads an existing series file (if any) so a restart continues it; entries
    // later than `keepUpTo` belong to an abandoned run and are dropped.
    VtkSeries(std::string seriesPath, double keepUpTo);
    void add(const std::string& fileName, double time);  // rewrites the file
    int nextIndex() const { return nextIndex_; }

private:
    void write() const;
    std::string path_;
    std::vector<std::pair<std::string, double>> entries_;
    int nextIndex_ = 0;
};

}  // namespace sph
