#pragma once
// The fuzz targets' bodies: each takes one input, feeds it to a reader, and
// returns 0. A reader may reject the input only with an InputError (what a
// user sees as one clear message); any other exception, a crash, a sanitizer
// report or a broken property (a dictionary that does not read back as
// written) is a finding. Built into libFuzzer executables (fuzz/CMakeLists.txt,
// clang) and into the unit tests, which run every seed and every regression
// input (tests/app/testFuzzInputs.cpp).
#include <cstddef>
#include <cstdint>
#include <string>

namespace sph::fuzz {

int dictionary(const std::uint8_t* data, std::size_t size);    // parser, #include, $macro, typed access, round trip
int particleFile(const std::uint8_t* data, std::size_t size);  // time-folder particle file, ascii and binary, 2D and 3D
int stl(const std::uint8_t* data, std::size_t size);           // STL surface, ascii and binary
int timeFile(const std::uint8_t* data, std::size_t size);      // a time folder's time file

// A scratch folder of this process (created once) and `name` in it holding the input.
std::string writeInput(const std::string& name, const std::uint8_t* data, std::size_t size);

}  // namespace sph::fuzz

#ifdef SPH_LIBFUZZER
#define SPH_FUZZ_ENTRY(fn) \
    extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) { return sph::fuzz::fn(data, size); }
#else
#define SPH_FUZZ_ENTRY(fn)
#endif
