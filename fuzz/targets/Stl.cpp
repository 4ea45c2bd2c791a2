// An STL surface (ascii or binary) as the pre-processor reads it: the shape,
// its bounds, and inside/outside at a few points.
#include "FuzzTargets.hpp"

#include "sph/dictionary/InputError.hpp"
#include "sph/geometry/StlShape.hpp"

#include <stdexcept>

namespace sph::fuzz {

int stl(const std::uint8_t* data, std::size_t size) {
    const std::string path = writeInput("surface.stl", data, size);
    try {
        const StlShape s(path, 0.01);
        const Aabb<3> b = s.fillBounds();
        const Vec<3> c = 0.5 * (b.lo + b.hi);
        (void)s.inside(c);
        (void)s.inside(b.lo);
        (void)s.inWall(b.hi, 0.02);
        (void)s.signedDistance(Vec<3>(0.1, 0.2, 0.3));
    } catch (const InputError&) {
    } catch (const std::runtime_error&) {  // StlShape's "unreadable or empty" (readStlShape makes it an InputError)
    }
    return 0;
}

}  // namespace sph::fuzz

SPH_FUZZ_ENTRY(stl)
