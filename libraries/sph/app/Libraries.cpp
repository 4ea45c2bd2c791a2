#include "sph/app/Libraries.hpp"

#include "sph/core/RunTimeSelection.hpp"
#include "sph/dictionary/Dictionary.hpp"

#include <dlfcn.h>

#include <filesystem>
#include <iostream>

namespace sph {

std::vector<std::string> loadLibraries(const Dictionary& d, const std::string& caseDir) {
    std::vector<std::string> loaded;
    if (!d.found("libs")) return loaded;
    const auto names = d.get<std::vector<std::string>>("libs");
    for (const auto& name : names) {
        if (name.empty()) d.fail("libs", "an empty library name");
        std::string path = name;
        if (name.find('/') != std::string::npos && std::filesystem::path(name).is_relative())
            path = (std::filesystem::path(caseDir) / name).lexically_normal().string();
        const std::size_t before = runTimeSelectionDuplicates().size();
        // RTLD_NOW: a missing symbol is reported here, not at its first call.
        // RTLD_GLOBAL: one library's types may build on another's.
        if (!dlopen(path.c_str(), RTLD_NOW | RTLD_GLOBAL)) {
            const char* why = dlerror();
            d.fail("libs", "cannot load library '" + name + "': " + (why ? why : "unknown loader error") +
                               (name.find('/') == std::string::npos ? " (a bare name is searched on LD_LIBRARY_PATH; give a path with a '/' for one relative to the case)" : ""));
        }
        const auto& dup = runTimeSelectionDuplicates();
        if (dup.size() > before) {
            std::string list;
            for (std::size_t k = before; k < dup.size(); ++k) list += (list.empty() ? "'" : ", '") + dup[k] + "'";
            d.fail("libs", "library '" + name + "' registers " + list + ", already registered (the first one is kept): rename the type");
        }
        std::cout << "Loaded library " << path << "\n";
        loaded.push_back(path);
    }
    return loaded;
}

}  // namespace sph
