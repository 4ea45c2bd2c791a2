#include "FuzzTargets.hpp"

#include <unistd.h>

#include <filesystem>
#include <fstream>

namespace sph::fuzz {

std::string writeInput(const std::string& name, const std::uint8_t* data, std::size_t size) {
    static const std::filesystem::path dir = [] {
        const auto d = std::filesystem::temp_directory_path() / ("sphFuzz-" + std::to_string(::getpid()));
        std::filesystem::create_directories(d);
        // What the dictionary target's #include may name (its seeds do).
        std::ofstream(d / "included") << "includedValue 2.5;\nincludedDict { a 1; b (1 2 3); }\n";
        return d;
    }();
    const auto path = dir / name;
    std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
    return path.string();
}

}  // namespace sph::fuzz
