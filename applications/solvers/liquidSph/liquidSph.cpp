// liquidSph: weakly compressible SPH for a liquid with walls (MODEL.md §3, §8).
#include "sph/app/Arguments.hpp"
#include "sph/solver/LiquidSolver.hpp"

int main(int argc, char** argv) {
    return sph::guardedMain([&] {
        const auto args = sph::parseArguments(argc, argv,
            "Weakly compressible SPH solver for a liquid with walls.\n"
            "Reads system/controlDict, system/sphSchemes, constant/liquidProperties, constant/g\n"
            "and the particles of the start time folder; writes time folders and VTK/.");
        if (!args) return 0;
        return sph::runLiquidSolver("liquidSph", *args);
    });
}
