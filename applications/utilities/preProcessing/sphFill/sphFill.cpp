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
            "Reads constant/liquidProperties (rho0, EOS), constant/g (hydrostatic regions), system/sphSchemes\n"
            "(smoothingLength, for the default wallLayers) and system/controlDict (writeFormat).", extra);
        if (!args) return 0;
        opt.caseDir = args->caseDir;
        return sph::fillCase(opt);
    });
}
