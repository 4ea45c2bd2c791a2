// Every seed and every regression input of the fuzz targets (fuzz/), run
// through the same target bodies in the ordinary build: a crash the fuzzer
// once found stays fixed on every build, sanitized or not.
#include "../../fuzz/targets/FuzzTargets.hpp"

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <vector>

namespace fs = std::filesystem;

namespace {

using Target = int (*)(const std::uint8_t*, std::size_t);

std::size_t runAll(const std::string& name, Target target) {
    std::size_t n = 0;
    for (const char* kind : {"seeds", "regressions"}) {
        const fs::path dir = fs::path(SPH_FUZZ_DIR) / kind / name;
        if (!fs::is_directory(dir)) continue;
        for (const auto& e : fs::directory_iterator(dir)) {
            std::ifstream in(e.path(), std::ios::binary);
            const std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
            INFO(e.path().string());
            CHECK(target(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size()) == 0);
            ++n;
        }
    }
    return n;
}

}  // namespace

TEST_CASE("fuzz inputs: the dictionary target's seeds and regressions", "[app][fuzz]") {
    CHECK(runAll("dictionary", sph::fuzz::dictionary) >= 1);
}

TEST_CASE("fuzz inputs: the particle-file target's seeds and regressions", "[app][fuzz]") {
    CHECK(runAll("particleFile", sph::fuzz::particleFile) >= 7);
}

TEST_CASE("fuzz inputs: the STL target's seeds and regressions", "[app][fuzz]") {
    CHECK(runAll("stl", sph::fuzz::stl) >= 3);
}

TEST_CASE("fuzz inputs: the time-file target's seeds and regressions", "[app][fuzz]") {
    CHECK(runAll("timeFile", sph::fuzz::timeFile) >= 1);
}
