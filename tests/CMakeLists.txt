find_package(Catch2 REQUIRED)
include(Catch)

# One executable; tests/ mirrors libraries/sph/.
file(GLOB_RECURSE SPH_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/*.cpp)
list(FILTER SPH_TEST_SOURCES EXCLUDE REGEX "/app/plugins/")
add_executable(sphTests testMain.cpp ${SPH_TEST_SOURCES})
target_link_libraries(sphTests PRIVATE sphCore Catch2::Catch2 ${VTK_LIBRARIES})
# Catch2's single header and Eigen, parsed once instead of in every test file
# (about 1.5 s of each file's compile). testMain.cpp defines Catch's main
# before including it, so it takes the header itself.
target_precompile_headers(sphTests PRIVATE <catch2/catch.hpp> <Eigen/Core> <vector> <string> <map>)
set_source_files_properties(testMain.cpp PROPERTIES SKIP_PRECOMPILE_HEADERS ON)
target_compile_definitions(sphTests PRIVATE SPH_BIN_DIR="${CMAKE_BINARY_DIR}/bin"
                                            SPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
vtk_module_autoinit(TARGETS sphTests MODULES ${VTK_LIBRARIES})
if(SOILSPH_HAVE_MPI)
  # The parallel runs' tests start the solvers under mpirun (tests/parallel).
  target_compile_definitions(sphTests PRIVATE SPH_MPIEXEC="${MPIEXEC_EXECUTABLE}")
endif()
catch_discover_tests(sphTests PROPERTIES LABELS unit)
target_link_libraries(sphTests PRIVATE sphGeometry)

# The fuzz targets' bodies, so that their seeds and regression inputs run in
# every build (app/testFuzzInputs.cpp); fuzz/CMakeLists.txt builds them for libFuzzer.
file(GLOB SPH_FUZZ_TARGETS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/fuzz/targets/*.cpp)
target_sources(sphTests PRIVATE ${SPH_FUZZ_TARGETS})
target_compile_definitions(sphTests PRIVATE SPH_FUZZ_DIR="${PROJECT_SOURCE_DIR}/fuzz")

# Plugin libraries that the loader's tests (app/testLibraries.cpp) load with dlopen.
foreach(plugin TestPlugin DuplicatePlugin MissingSymbolPlugin)
  add_library(sph${plugin} MODULE app/plugins/${plugin}.cpp)
  target_link_libraries(sph${plugin} PRIVATE sphCore)
  set_target_properties(sph${plugin} PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/plugins)
  add_dependencies(sphTests sph${plugin})
endforeach()
target_compile_definitions(sphTests PRIVATE SPH_TEST_PLUGIN_DIR="${CMAKE_CURRENT_BINARY_DIR}/plugins")

# The example plugin (issue 15): built out of tree against an install of this
# build, and its case run from the installed tutorials.
add_test(NAME "example plugin builds against the installed toolkit and runs its case"
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/app/examplePlugin.sh ${CMAKE_BINARY_DIR})
set_tests_properties("example plugin builds against the installed toolkit and runs its case" PROPERTIES LABELS plugin TIMEOUT 600)

# ctest's discovery splits a test name at ';' into names that match no test
# case, and those pass having run nothing: refuse such names.
add_test(NAME "no test case name holds a semicolon"
         COMMAND sh -c "! '$<TARGET_FILE:sphTests>' --list-test-names-only | grep -n ';'")
set_tests_properties("no test case name holds a semicolon" PROPERTIES LABELS unit)
