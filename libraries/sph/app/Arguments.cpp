#include "sph/app/Arguments.hpp"

#include "sph/dictionary/InputError.hpp"
#include "sph/parallel/Pstream.hpp"

#include <filesystem>
#include <iostream>

namespace po = boost::program_options;

namespace sph {

std::optional<AppArguments> parseArguments(int argc, char** argv, const std::string& description,
                                           const po::options_description& extra,
                                           const po::positional_options_description* positional) {
    AppArguments a;
    for (int k = 0; k < argc; ++k) a.commandLine += (k ? " " : "") + std::string(argv[k]);
    po::options_description common("Options");
    common.add_options()("case", po::value<std::string>(&a.caseDir)->default_value("."), "case directory")
                        ("help", "print this usage and exit");
    po::options_description all;
    all.add(common).add(extra);
    const std::string app = std::filesystem::path(argv[0]).filename().string();
    try {
        auto parser = po::command_line_parser(argc, argv).options(all).style(
            po::command_line_style::unix_style | po::command_line_style::allow_long_disguise);
        if (positional) parser.positional(*positional);
        po::store(parser.run(), a.vm);
        po::notify(a.vm);
    } catch (const po::error& e) {
        throw InputError(app + ": " + e.what() + " (see " + app + " -help)");
    }
    if (a.vm.count("help")) {
        std::cout << "Usage: " << app << " [OPTIONS]\n\n" << description << "\n\n" << all << "\n";
        return std::nullopt;
    }
    if (!std::filesystem::is_directory(a.caseDir))
        throw InputError(app + ": case directory '" + a.caseDir + "' does not exist");
    return a;
}

po::options_description parallelOption() {
    po::options_description o("Parallel");
    o.add_options()("parallel", "run in parallel under mpirun, on the processorN folders that decomposeCase wrote");
    return o;
}

void refuseParallel(const AppArguments& args, const std::string& application) {
    if (args.vm.count("parallel"))
        throw InputError(application + " -parallel: only liquidSph and soilWaterSph (a fixed skeleton) run in parallel so far "
                         "(issue 17); run " + application + " without -parallel");
}

namespace {
// In a parallel run an error on one process must end all of them (the others
// would wait in the next exchange); each names its processor.
int fail(const char* what) {
    std::cout << std::flush;
    const std::string who = Pstream::parallel() ? " (processor" + std::to_string(Pstream::rank()) + ")" : "";
    std::cerr << "\n--> soilSPH FATAL ERROR" << who << "\n    " << what << "\n\n" << std::flush;
    if (Pstream::parallel()) Pstream::comm().abort(1);
    return 1;
}
}  // namespace

int guardedMain(const std::function<int()>& body) {
    try {
        return body();
    } catch (const std::exception& e) {
        return fail(e.what());
    }
}

}  // namespace sph
