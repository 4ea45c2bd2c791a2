// controlDict's `libs (...)` (app/Libraries.hpp): a plugin library's types
// become selectable by name once it is loaded; a missing library, a missing
// symbol or a name registered twice stops with the file, the line, the
// library and the loader's message.
#include "../support/ErrorOf.hpp"

#include "sph/app/Libraries.hpp"
#include "sph/dictionary/Dictionary.hpp"
#include "sph/functionObjects/FunctionObjectFactory.hpp"
#include "sph/soil/PermeabilityLaw.hpp"

#include <catch2/catch.hpp>

using namespace sph;
using Catch::Matchers::Contains;

namespace {

const std::string pluginDir = SPH_TEST_PLUGIN_DIR;

Dictionary controlDict(const std::string& libs) {
    return Dictionary::fromString("application liquidSph;\n\nlibs (" + libs + ");\n", "case/system/controlDict");
}

}  // namespace

TEST_CASE("a loaded plugin's types are selectable by name", "[app][libs]") {
    CHECK_FALSE(FunctionObjectSelection<2>::has("testCount"));
    CHECK_FALSE(PermeabilityLawSelection::has("testHalf"));
    const auto loaded = loadLibraries(controlDict("\"" + pluginDir + "/libsphTestPlugin.so\""), "case");
    REQUIRE(loaded.size() == 1);
    CHECK(FunctionObjectSelection<2>::has("testCount"));
    CHECK(FunctionObjectSelection<3>::has("testCount"));
    REQUIRE(PermeabilityLawSelection::has("testHalf"));
    CHECK(PermeabilityLawSelection::make("testHalf", Dictionary::fromString("type testHalf;"))->relative(0.2) == 0.5);
    // Loading it again (fillDict and controlDict may both name it) registers nothing twice.
    CHECK_NOTHROW(loadLibraries(controlDict("\"" + pluginDir + "/libsphTestPlugin.so\""), "case"));
    CHECK(runTimeSelectionDuplicates().empty());
}

TEST_CASE("no libs entry loads nothing", "[app][libs]") {
    CHECK(loadLibraries(Dictionary::fromString("application liquidSph;\n"), ".").empty());
}

TEST_CASE("a missing library names the file, the line, the library and the loader's message", "[app][libs]") {
    const InputError e = testsupport::errorOf([] { loadLibraries(controlDict("\"libsphNoSuchModels.so\""), "case"); });
    CHECK(e.line() == 3);
    CHECK_THAT(e.what(), Contains("case/system/controlDict") && Contains("libsphNoSuchModels.so") &&
                             Contains("cannot open shared object file") && Contains("LD_LIBRARY_PATH"));
}

TEST_CASE("a library path with a '/' is relative to the case", "[app][libs]") {
    const InputError e = testsupport::errorOf([] { loadLibraries(controlDict("\"lib/libmine.so\""), "/tmp/someCase"); });
    CHECK_THAT(e.what(), Contains("/tmp/someCase/lib/libmine.so"));
}

TEST_CASE("a library with a missing symbol is refused at load", "[app][libs]") {
    const InputError e = testsupport::errorOf([] { loadLibraries(controlDict("\"" + pluginDir + "/libsphMissingSymbolPlugin.so\""), "case"); });
    CHECK_THAT(e.what(), Contains("libsphMissingSymbolPlugin.so") && Contains("undefined symbol") && Contains("sphTestSymbolDefinedNowhere"));
}

TEST_CASE("a library that registers a taken name is refused", "[app][libs]") {
    const InputError e = testsupport::errorOf([] { loadLibraries(controlDict("\"" + pluginDir + "/libsphDuplicatePlugin.so\""), "case"); });
    CHECK(e.line() == 3);
    CHECK_THAT(e.what(), Contains("libsphDuplicatePlugin.so") && Contains("'Hazen'") && Contains("already registered"));
}
