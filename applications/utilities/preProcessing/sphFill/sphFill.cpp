// sphFill: the pre-processor. Fills the initial time folder 0/ with liquid,
// solid and wall particles from the regions of system/fillDict.
#include "FillCase.hpp"

#include "sph/app/Arguments.hpp"

namespace po = boost::program_options;

int main(int argc, char** argv) {
    return sph::guardedMain([&] {
        sph::FillCaseOptions opt;
        po::options_description extra("sphFill");
        extra.add_options()
            ("dict", po::value<std::string>(&opt.dictPath), "read this dictionary instead of system/fillDict (relative to the case)")
            ("overwrite", po::bool_switch(&opt.overwrite), "refill 0/ even though the case holds later time folders (results)");
        const auto args = sph::parseArguments(argc, argv,
            "Fills the initial time folder 0/ with particles on a lattice of spacing dp from the regions of\n"
            "system/fillDict (box, cylinder, stl; phases liquid, solid, wall; modes fill, wallLayers).\n"
            "Reads constant/liquidProperties (rho0, mu, EOS), constant/g (hydrostatic regions, intrinsicPermeability),\n"
            "system/sphSchemes (smoothingLength, for the default wallLayers) and system/controlDict (writeFormat).\n\n"
            "A solid (soil) region gives porosity (0 < n < 1), soilDensity (rho_s, kg/m^3) and one of\n"
            "hydraulicConductivity (K, m/s) or intrinsicPermeability (kappa, m^2; K = kappa rho0 |g| / mu);\n"
            "its particles get density rho_s (1 - n) and the fields porosity, soilDensity, conductivity.\n"
            "Overlaps: a later region replaces earlier particles of its own phase (unless keep yes), wall and\n"
            "liquid/solid replace each other, but liquid and solid share lattice points (mixture): liquid on\n"
            "soil gets density n rho (rho0 or hydrostatic) and the pressure of free water, in any region order.", extra);
        if (!args) return 0;
        opt.caseDir = args->caseDir;
        return sph::fillCase(opt);
    });
}
