#pragma once
// The time loop every solver shares: pick the start time folder, read the
// particles, step, write time folders and VTK, run function objects, log in
// OpenFOAM style, stop cleanly on SIGINT/SIGTERM and on a blow-up.
#include "sph/solver/StepModel.hpp"
#include "sph/time/TimeControl.hpp"

#include <functional>
#include <memory>
#include <optional>
#include <string>

namespace sph {

class Dictionary;

template <int D>
using ModelFactory = std::function<std::unique_ptr<StepModel<D>>(const std::string& caseDir, Real dp,
                                                                  const Particles<D>& particles, const TimeControl&)>;

struct RunOptions {
    std::string application;   // name the log and controlDict use
    std::string caseDir;
    std::string commandLine;
};

// Returns the process exit code: 0 on success, 2 on a blow-up.
template <int D>
int runCase(const RunOptions& opt, const ModelFactory<D>& factory);

// Dimension of the case from its start folder's particle files.
int caseDimension(const std::string& caseDir, const TimeControl& tc, std::string& startFolder);

// Reads every phase file in a time folder (missing phases are empty); returns dp.
template <int D>
Real readTimeFolder(const std::string& folder, Particles<D>& p);

// constant/domain (optional): min, max, periodic (x y z), outflow faces and
// outflowBuffer; default: bounding box of the particles with a margin.
template <int D>
Box<D> readDomain(const std::string& caseDir, const Particles<D>& p, Real h);

// For models without the outflow buffer: fails at constant/domain's
// outflowBuffer entry (file and line) if the case gives one.
void rejectOutflowBuffer(const std::string& caseDir, const std::string& why);

// A parallel run's rebalance threshold from system/decomposeParDict, whose
// numberOfSubdomains must be the process count; none in a serial run.
std::optional<Real> parallelRebalance(const std::string& caseDir);

}  // namespace sph
