#include "sph/time/TimeState.hpp"

#include "sph/dictionary/Dictionary.hpp"
#include "sph/dictionary/InputError.hpp"

#include <cmath>
#include <filesystem>

namespace fs = std::filesystem;

namespace sph {

TimeState readTimeState(const std::string& folder, double folderTime) {
    TimeState s;
    s.value = folderTime;
    const std::string f = folder + "/time";
    if (!fs::exists(f)) return s;
    const Dictionary d = Dictionary::fromFile(f);
    s.value = d.get<double>("value");
    if (!std::isfinite(s.value)) d.fail("value", "must be a finite time");
    s.index = d.get<long>("index");
    if (s.index < 0) d.fail("index", "must be >= 0 (the step count)");
    s.lost = d.getOrDefault<double>("lost", 0.0);
    if (!(s.lost >= 0)) d.fail("lost", "must be >= 0 (the liquid mass lost so far)");
    s.outflow = d.getOrDefault<double>("outflow", 0.0);
    if (!(s.outflow >= 0)) d.fail("outflow", "must be >= 0 (the liquid mass let out so far)");
    if (d.found("phases")) {
        s.phases = d.get<std::vector<std::string>>("phases");
        s.phasesLine = d.lineOf("phases");
        for (const auto& ph : s.phases)
            if (ph != "liquid" && ph != "solid" && ph != "wall")
                d.fail("phases", "unknown phase '" + ph + "'; valid choices are: liquid, solid, wall");
    }
    s.fromSolver = true;
    return s;
}

void checkPhases(const std::string& folder, const TimeState& s) {
    for (const auto& ph : s.phases)
        if (!fs::exists(folder + "/" + ph))
            throw InputError("time folder '" + folder + "' has no '" + ph + "' file, which its time file lists; restore it, "
                             "or remove the folder (sphListTimes -rm) to restart from an earlier one", folder + "/time", s.phasesLine);
}

}  // namespace sph
