// liquidSph: weakly compressible SPH for a liquid with walls (MODEL.md §3, §8).
#include "sph/app/Arguments.hpp"
#include "sph/parallel/StartParallel.hpp"
#include "sph/solver/LiquidSolver.hpp"

int main(int argc, char** argv) {
    return sph::guardedMain([&] {
        const auto args = sph::parseArguments(argc, argv,
            "Weakly compressible SPH solver for a liquid with walls.\n"
            "Reads system/controlDict, system/sphSchemes, constant/liquidProperties, constant/g\n"
            "and the particles of the start time folder; writes time folders and VTK/.\n"
            "In parallel (mpirun -np N liquidSph -parallel) each process reads and writes processor<rank>/\n"
            "(decomposeCase, reconstructCase), and the master writes VTK/ and postProcessing/.",
            sph::parallelOption());
        if (!args) return 0;
        if (args->vm.count("parallel")) sph::startParallel(argc, argv);
        return sph::runLiquidSolver("liquidSph", *args);
    });
}
