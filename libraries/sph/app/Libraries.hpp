#pragma once
// `libs ("libmyModels.so" ...);` in system/controlDict (and system/fillDict for
// the pre-processor), as OpenFOAM's: user libraries whose types register
// themselves by name (core/RunTimeSelection.hpp) when they are loaded.
#include <string>
#include <vector>

namespace sph {

class Dictionary;

// Loads every library of the dictionary's `libs` entry (none: nothing), before
// the case's other dictionaries are read. A name with a '/' is a path, relative
// to the case folder unless absolute; a bare name is searched as the system
// loader does (LD_LIBRARY_PATH, then the system folders). A missing library, a
// missing symbol, or a type name a library registers a second time is an
// InputError naming the file, the line, the library and the loader's message.
// Returns the libraries loaded, as resolved.
std::vector<std::string> loadLibraries(const Dictionary& d, const std::string& caseDir);

}  // namespace sph
