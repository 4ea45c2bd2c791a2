// soilWaterSph: liquid + porous soil skeleton (Nakamura, Satomi & Takahashi 2014; MODEL.md §4-§5).
#include "sph/app/Arguments.hpp"
#include "sph/soil/SoilWaterSolver.hpp"

int main(int argc, char** argv) {
    return sph::guardedMain([&] {
        const auto args = sph::parseArguments(argc, argv,
            "Two-phase SPH solver: a weakly compressible liquid in and around a fixed porous soil skeleton,\n"
            "with porosity-corrected density (eq. 6) and the compensated Darcy seepage drag (eq. 8).\n"
            "Reads system/controlDict, system/sphSchemes, constant/liquidProperties, constant/g,\n"
            "constant/soilProperties and the particles (liquid, solid, wall) of the start time folder.",
            sph::parallelOption());
        if (!args) return 0;
        sph::refuseParallel(*args, "soilWaterSph");
        return sph::runSoilWaterSolver("soilWaterSph", *args);
    });
}
