#pragma once
// Entry paths ("functions/front/type") for sphDictionary: looking one up with
// an error that lists what is there, and writing an edited file safely.
#include "sph/dictionary/Dictionary.hpp"

#include <string>

namespace sph {

// The dictionary that holds the last component of `path`, which must exist
// (`leafMustExist`) or may be new. Errors name the file and the available keys.
const Dictionary& parentOf(const Dictionary& root, const std::string& path, const std::string& file,
                           bool leafMustExist, std::string& leaf);

// Writes `d` (OpenFOAM layout) to a temp file beside `file`, then renames it
// over `file`, so an interrupted edit never leaves half a dictionary.
void writeDictionaryFile(const Dictionary& d, const std::string& file);

}  // namespace sph
