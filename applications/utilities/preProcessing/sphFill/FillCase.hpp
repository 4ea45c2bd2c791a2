#pragma once
// The case side of sphFill: which files it reads (fillDict, sphSchemes,
// liquidProperties, g, controlDict), what it refuses, what it writes to 0/.
#include <string>

namespace sph {

struct FillCaseOptions {
    std::string caseDir = ".";
    std::string dictPath;     // "" -> <case>/system/fillDict; relative paths are relative to the case
    bool overwrite = false;   // fill 0/ even though later time folders (results) exist
};

// Fills <case>/0 and prints a per-region summary; returns the exit code.
int fillCase(const FillCaseOptions& opt);

}  // namespace sph
