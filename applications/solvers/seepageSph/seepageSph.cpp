// seepageSph: saturated seepage through a fixed soil skeleton, pressure-implicit (the Darcy limit; issue 16).
#include "sph/app/Arguments.hpp"
#include "sph/seepage/SeepageSolver.hpp"

int main(int argc, char** argv) {
    return sph::guardedMain([&] {
        const auto args = sph::parseArguments(argc, argv,
            "Pressure-implicit seepage solver: saturated Darcy flow through a fixed porous soil skeleton and the free\n"
            "water above it. Each step solves div(K grad H) = 0 for the head (conjugate gradient) and moves the water\n"
            "with the pore velocity; the step follows the flow, not a speed of sound.\n"
            "Reads system/controlDict, system/sphSchemes (kernel, smoothingLength), system/sphSolution (optional),\n"
            "constant/liquidProperties (rho0), constant/g, constant/soilProperties and the particles of the start time folder.",
            sph::parallelOption());
        if (!args) return 0;
        sph::refuseParallel(*args, "seepageSph");
        return sph::runSeepageSolver("seepageSph", *args);
    });
}
