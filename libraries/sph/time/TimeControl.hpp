#pragma once
// Run controls from system/controlDict (OpenFOAM names) and the decisions
// they imply: start time, step size limits, when to write, what to purge.
#include <string>
#include <vector>

namespace sph {

class Dictionary;

struct TimeControl {
    enum class StartFrom { firstTime, startTime, latestTime };
    enum class WriteControl { timeStep, runTime, adjustableRunTime };

    std::string application;
    StartFrom startFrom = StartFrom::latestTime;
    double startTime = 0;
    double endTime = 0;
    double deltaT = 0;          // fixed step, or the first/maximum step when adjusting
    bool adjustTimeStep = true;
    double maxCo = 0.25;        // acoustic CFL factor C_cfl
    double maxDeltaT = 1e300;
    WriteControl writeControl = WriteControl::adjustableRunTime;
    double writeInterval = 0;   // seconds, or steps for timeStep
    bool binary = false;
    int purgeWrite = 0;         // keep this many time folders (0: all)
    int timePrecision = 6;
    int logInterval = 100;      // steps between 'Time =' blocks in the log

    static TimeControl read(const Dictionary& controlDict);

    // OpenFOAM-style time folder name: shortest %g form with timePrecision digits.
    std::string timeName(double t) const;
    // The next write time after t (runTime controls).
    double nextWriteTime(double t) const;
};

// Time folders of a case: numeric folder names holding a 'time' file or particles, sorted.
std::vector<std::pair<double, std::string>> listTimeFolders(const std::string& caseDir);

}  // namespace sph
