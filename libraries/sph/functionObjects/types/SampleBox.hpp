#pragma once
// An axis-aligned sampling box `min (..); max (..);` of a function object, for
// volume measures (waterContent, waterLevel). Half-open [min, max), as the fill
// lattice: a box on multiples of dp holds whole particles, none on its faces.
#include "sph/functionObjects/types/DatFormat.hpp"
#include "sph/functionObjects/types/FunctionObjectInput.hpp"
#include "sph/particles/ParticleSet.hpp"

namespace sph::fo {

template <int D>
struct SampleBox {
    Vec<D> lo, hi;

    bool contains(const Vec<D>& x) const { return (x.array() >= lo.array()).all() && (x.array() < hi.array()).all(); }
    Real volume() const { return (hi - lo).prod(); }  // area in 2D
    // The face normal to `axis`: area in 3D, width in 2D.
    Real crossSection(int axis) const { return volume() / (hi[axis] - lo[axis]); }
};

template <int D>
SampleBox<D> readSampleBox(const Dictionary& d) {
    SampleBox<D> b{readPoint<D>(d, "min"), readPoint<D>(d, "max")};
    for (int k = 0; k < D; ++k)
        if (!(b.lo[k] < b.hi[k]))
            d.fail("max", std::string("must exceed min in every component (") + "xyz"[k] + ": min " +
                              numText(b.lo[k]) + ", max " + numText(b.hi[k]) + ")");
    return b;
}

// Liquid volume at the rest density, sum of m/rho0 over the liquid in the box:
// the laboratory's measure, no kernel, so it changes as particles cross a face, by m/rho0.
template <int D>
Real liquidVolumeIn(const SampleBox<D>& box, const ParticleSet<D>& liquid, Real rho0) {
    Real v = 0;
    for (std::size_t j = 0; j < liquid.size(); ++j)
        if (box.contains(liquid.x[j])) v += liquid.m[j] / rho0;
    return v;
}

}  // namespace sph::fo
