#pragma once
// Builds the pressure-implicit seepage model (Darcy limit) for a case and runs it.
#include "sph/app/Arguments.hpp"

#include <string>

namespace sph {

int runSeepageSolver(const std::string& application, const AppArguments& args);

}  // namespace sph
