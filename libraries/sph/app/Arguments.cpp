#include "sph/app/Arguments.hpp"

#include "sph/dictionary/InputError.hpp"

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

int guardedMain(const std::function<int()>& body) {
    try {
        return body();
    } catch (const InputError& e) {
        std::cout << std::flush;
        std::cerr << "\n--> soilSPH FATAL ERROR\n    " << e.what() << "\n\n";
        return 1;
    } catch (const std::exception& e) {
        std::cout << std::flush;
        std::cerr << "\n--> soilSPH FATAL ERROR\n    " << e.what() << "\n\n";
        return 1;
    }
}

}  // namespace sph
