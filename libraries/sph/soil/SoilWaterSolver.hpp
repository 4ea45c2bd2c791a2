#pragma once
// Builds the two-phase model for a case (dimension and kernel chosen once) and runs it.
#include "sph/app/Arguments.hpp"

#include <string>

namespace sph {

int runSoilWaterSolver(const std::string& application, const AppArguments& args);

}  // namespace sph
