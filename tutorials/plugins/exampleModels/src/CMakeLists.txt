# A user library of models, built out of tree against an installed soilSPH:
#   cmake -S src -B build -DCMAKE_PREFIX_PATH=<prefix>   (or . <prefix>/etc/bashrc first)
#   cmake --build build
# A case loads it with  libs ("<path to>/libexampleModels.so");  in system/controlDict.
cmake_minimum_required(VERSION 3.16)
project(exampleModels LANGUAGES CXX)

find_package(soilSPH 0.1 REQUIRED)

# MODULE: a library that is only ever dlopen'ed. Its types register themselves
# when the solver loads it; no soilSPH file is edited.
add_library(exampleModels MODULE LiquidCentroid.cpp PowerLawPermeability.cpp)
target_link_libraries(exampleModels PRIVATE soilSPH::sphCore)
target_compile_options(exampleModels PRIVATE -O2 -Wall -Wextra)
