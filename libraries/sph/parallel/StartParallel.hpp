#pragma once
// A solver's -parallel: starts MPI and installs its communicator as the run's
// (sph/parallel/Pstream.hpp). Built into libsphParallel, with MPI when CMake
// found it; without, -parallel fails with one clear message.
namespace sph {

// Only the master process prints to standard output; errors print on every one.
void startParallel(int& argc, char**& argv);
bool parallelBuilt();

}  // namespace sph
