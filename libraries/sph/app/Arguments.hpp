#pragma once
// Command line shared by every application: OpenFOAM-style single-dash
// options (-case DIR, -help), and one error path for bad input.
#include <boost/program_options.hpp>

#include <functional>
#include <optional>
#include <string>

namespace sph {

struct AppArguments {
    std::string caseDir = ".";
    std::string commandLine;
    boost::program_options::variables_map vm;
};

// Returns nothing when -help was given (usage printed). Throws InputError on bad options.
std::optional<AppArguments> parseArguments(int argc, char** argv, const std::string& description,
                                           const boost::program_options::options_description& extra =
                                               boost::program_options::options_description(),
                                           const boost::program_options::positional_options_description* positional = nullptr);

// The solvers' -parallel option (run under mpirun on a decomposed case).
boost::program_options::options_description parallelOption();
// For a solver without a parallel path: fails clearly when -parallel was given.
void refuseParallel(const AppArguments& args, const std::string& application);

// Runs `body`, turning any error into one clear message and a non-zero exit code.
int guardedMain(const std::function<int()>& body);

}  // namespace sph
