# libFuzzer targets for the readers of user files (issue 15, part 4). A build
# of its own, with clang (libFuzzer is clang's):
#   cmake -S fuzz -B build-fuzz -DCMAKE_CXX_COMPILER=clang++
#   cmake --build build-fuzz && ctest --test-dir build-fuzz -L fuzz
# Each target is built with AddressSanitizer and UndefinedBehaviorSanitizer from
# the library sources it reads through (not the whole toolkit, which keeps the
# build to a minute). ctest runs each for FUZZ_SECONDS (default 60) from its
# seeds (fuzz/seeds/<target>, and for the dictionary every dictionary of the
# tutorials) and its regression inputs (fuzz/regressions/<target>). A crash
# leaves its input in build-fuzz/artifacts/: copy it into
# fuzz/regressions/<target>/ and fix the reader; the unit tests then run it
# on every build (tests/app/testFuzzInputs.cpp).
cmake_minimum_required(VERSION 3.16)
project(soilSPHFuzz LANGUAGES CXX)
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "libFuzzer needs clang: cmake -S fuzz -B build-fuzz -DCMAKE_CXX_COMPILER=clang++")
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(FUZZ_SECONDS 60 CACHE STRING "Seconds each fuzz target runs under ctest")

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(VTK REQUIRED COMPONENTS CommonCore CommonDataModel IOGeometry FiltersCore)

set(LIB ${CMAKE_CURRENT_SOURCE_DIR}/../libraries/sph)
set(SAN -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
add_compile_options(-g -O1 ${SAN} -fsanitize=fuzzer-no-link -DSPH_LIBFUZZER)
add_link_options(${SAN} -fsanitize=fuzzer)
include_directories(${CMAKE_CURRENT_SOURCE_DIR}/../libraries)
link_libraries(Eigen3::Eigen)

set(DICTIONARY ${LIB}/dictionary/Tokenizer.cpp ${LIB}/dictionary/Dictionary.cpp ${LIB}/dictionary/DictionaryParser.cpp
    ${LIB}/dictionary/DictionaryAccess.cpp targets/Scratch.cpp)
add_executable(fuzzDictionary targets/Dictionary.cpp ${DICTIONARY})
add_executable(fuzzParticleFile targets/ParticleFile.cpp ${LIB}/io/ParticleFile.cpp ${DICTIONARY})
add_executable(fuzzTimeFile targets/TimeFile.cpp ${LIB}/time/TimeState.cpp ${DICTIONARY})
add_executable(fuzzStl targets/Stl.cpp ${LIB}/geometry/StlShape.cpp ${LIB}/geometry/ShapeFactory.cpp
               ${LIB}/geometry/SoilSpec.cpp ${LIB}/core/RunTimeSelection.cpp ${DICTIONARY})
target_link_libraries(fuzzStl PRIVATE ${VTK_LIBRARIES})
vtk_module_autoinit(TARGETS fuzzStl MODULES ${VTK_LIBRARIES})

enable_testing()
foreach(t dictionary particleFile stl timeFile)
  string(SUBSTRING ${t} 0 1 first)
  string(TOUPPER ${first} first)
  string(SUBSTRING ${t} 1 -1 rest)
  add_test(NAME fuzz.${t}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/runFuzzer.sh $<TARGET_FILE:fuzz${first}${rest}> ${t} ${FUZZ_SECONDS})
  set_tests_properties(fuzz.${t} PROPERTIES LABELS fuzz TIMEOUT 900)
endforeach()
