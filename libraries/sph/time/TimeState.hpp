#pragma once
// A time folder's `time` file, written by the solver beside the particle
// files: the time, the step index, the particles lost and let out so far,
// and the phase files written. A restart reads it; 0/ from the pre-processor
// has none.
#include <string>
#include <vector>

namespace sph {

struct TimeState {
    double value = 0;
    long index = 0;
    double lost = 0;
    double outflow = 0;
    bool fromSolver = false;          // false: a pre-processor's 0/
    std::vector<std::string> phases;  // the phase files the solver wrote (empty: not recorded)
    int phasesLine = 0;
};

// Reads folder/time; without one, the folder's own time (folderTime) and no
// history. A malformed file is an InputError at its line.
TimeState readTimeState(const std::string& folder, double folderTime);

// A restart from a time folder that lost one of its phase files would run on
// without that phase (a liquid-only run where the soil was): an InputError.
void checkPhases(const std::string& folder, const TimeState& s);

}  // namespace sph
