cmake_minimum_required(VERSION 3.16)
# Test names with spaces (ctest -R "example plugin").
if(POLICY CMP0110)
  cmake_policy(SET CMP0110 NEW)
endif()
project(soilSPH VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
# -O3 -march=native: the hot pair loops vectorise; builds are per machine anyway.
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG -march=native")

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(OpenMP REQUIRED)
find_package(Boost 1.74 REQUIRED COMPONENTS program_options)
find_package(VTK REQUIRED COMPONENTS IOGeometry IOLegacy CommonCore CommonDataModel)

# Applications land in build/bin so tutorials can put one folder on PATH.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
add_compile_options(-Wall -Wextra)

# -DSOILSPH_SANITIZE=ON: everything built with AddressSanitizer and
# UndefinedBehaviorSanitizer, any report fatal (CI runs the test suite so).
# The debug information is the build type's: CI's -g1 (line tables, enough
# for the reports' file:line) builds in two thirds of the time of full -g.
option(SOILSPH_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
if(SOILSPH_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined -fno-sanitize-recover=all)
endif()

# Installed layout (cmake --install build --prefix DIR): bin/, lib/ (shared
# libraries), include/sph/, lib/cmake/soilSPH/ (find_package), etc/bashrc,
# share/soilSPH/{tutorials,data}. Installed programs find the libraries
# relative to themselves, so the tree can be moved.
include(GNUInstallDirs)
file(RELATIVE_PATH SPH_BIN_TO_LIB ${CMAKE_INSTALL_FULL_BINDIR} ${CMAKE_INSTALL_FULL_LIBDIR})
set(CMAKE_INSTALL_RPATH "$ORIGIN/${SPH_BIN_TO_LIB};$ORIGIN")

add_subdirectory(libraries)
add_subdirectory(applications)
add_subdirectory(benchmarks)
include(cmake/Install.cmake)

option(SOILSPH_BUILD_TESTS "Build the Catch2 test suite" ON)
if(SOILSPH_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

option(SOILSPH_STRESS_TESTS "Register the stability stress suite (ctest -L stress)" OFF)
if(SOILSPH_STRESS_TESTS)
  enable_testing()
  add_subdirectory(stress)
endif()
