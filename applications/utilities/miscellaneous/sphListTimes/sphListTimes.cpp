// sphListTimes: lists a case's time folders (like foamListTimes) and, with
// -rm, removes the results so a case can be rerun from its initial state.
#include "sph/app/Arguments.hpp"
#include "sph/time/TimeControl.hpp"

#include <filesystem>
#include <iostream>

namespace fs = std::filesystem;
namespace po = boost::program_options;

int main(int argc, char** argv) {
    return sph::guardedMain([&] {
        bool withZero = false, latest = false, rm = false;
        po::options_description extra("sphListTimes");
        extra.add_options()
            ("withZero", po::bool_switch(&withZero), "include the 0 folder")
            ("latestTime", po::bool_switch(&latest), "only the latest time folder")
            ("rm", po::bool_switch(&rm), "remove the listed time folders (never an initial state: a folder without a "
                                         "'time' file), and VTK/ and postProcessing/ unless -latestTime");
        const auto args = sph::parseArguments(argc, argv,
            "Lists the time folders of a case, one per line, in time order (0 only with -withZero).", extra);
        if (!args) return 0;
        const fs::path caseDir = args->caseDir;

        std::vector<std::string> names;
        for (const auto& [t, n] : sph::listTimeFolders(args->caseDir))
            if (withZero || t != 0) names.push_back(n);
        if (latest && !names.empty()) names.erase(names.begin(), names.end() - 1);

        if (!rm) {
            for (const auto& n : names) std::cout << n << "\n";
            return 0;
        }
        for (const auto& n : names) {
            // The solver writes a 'time' file into every folder it writes; a folder
            // without one is a pre-processor's initial state and cannot be rerun.
            if (!fs::exists(caseDir / n / "time")) {
                std::cout << "Kept " << n << " (initial state: no 'time' file)\n";
                continue;
            }
            fs::remove_all(caseDir / n);
            std::cout << "Removed " << n << "\n";
        }
        // VTK/ and postProcessing/ also cover the earlier times, which -latestTime keeps.
        if (!latest)
            for (const char* dir : {"VTK", "postProcessing"})
                if (fs::exists(caseDir / dir)) {
                    fs::remove_all(caseDir / dir);
                    std::cout << "Removed " << dir << "/\n";
                }
        return 0;
    });
}
