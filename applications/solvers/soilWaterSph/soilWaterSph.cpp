// soilWaterSph: liquid + porous soil skeleton (Nakamura, Satomi & Takahashi 2014; MODEL.md §4-§5).
#include "sph/app/Arguments.hpp"
#include "sph/parallel/StartParallel.hpp"
#include "sph/soil/SoilWaterSolver.hpp"

int main(int argc, char** argv) {
    return sph::guardedMain([&] {
        const auto args = sph::parseArguments(argc, argv,
            "Two-phase SPH solver: a weakly compressible liquid in and around a fixed porous soil skeleton,\n"
            "with porosity-corrected density (eq. 6) and the compensated Darcy seepage drag (eq. 8).\n"
            "Reads system/controlDict, system/sphSchemes, constant/liquidProperties, constant/g,\n"
            "constant/soilProperties and the particles (liquid, solid, wall) of the start time folder.\n"
            "In parallel (mpirun -np N soilWaterSph -parallel; a fixed skeleton) each process reads and writes\n"
            "processor<rank>/ (decomposeCase, reconstructCase), and the master writes VTK/ and postProcessing/.",
            sph::parallelOption());
        if (!args) return 0;
        if (args->vm.count("parallel")) sph::startParallel(argc, argv);
        return sph::runSoilWaterSolver("soilWaterSph", *args);
    });
}
