#include "sph/time/TimeControl.hpp"

#include "sph/dictionary/Dictionary.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

namespace sph {

TimeControl TimeControl::read(const Dictionary& d) {
    d.checkKeys({"application", "startFrom", "startTime", "stopAt", "endTime", "deltaT", "adjustTimeStep",
                 "maxCo", "maxDeltaT", "writeControl", "writeInterval", "writeFormat", "writePrecision",
                 "writeCompression", "timeFormat", "timePrecision", "purgeWrite", "runTimeModifiable",
                 "logInterval", "functions", "libs"});
    TimeControl t;
    t.application = d.get<std::string>("application");
    const auto sf = d.getWord("startFrom", {"firstTime", "startTime", "latestTime"});
    t.startFrom = sf == "firstTime" ? StartFrom::firstTime : sf == "startTime" ? StartFrom::startTime : StartFrom::latestTime;
    t.startTime = d.getOrDefault<double>("startTime", 0.0);
    t.endTime = d.getPositive("endTime");
    if (t.startFrom == StartFrom::startTime && t.startTime >= t.endTime)
        d.fail("startTime", "must be smaller than endTime");
    t.deltaT = d.getPositive("deltaT");
    t.adjustTimeStep = d.getOrDefault<bool>("adjustTimeStep", true);
    t.maxCo = d.found("maxCo") ? d.getInRange("maxCo", 1e-6, 2.0) : 0.25;
    t.maxDeltaT = d.found("maxDeltaT") ? d.getPositive("maxDeltaT") : 1e300;
    const auto wc = d.getWord("writeControl", {"timeStep", "runTime", "adjustableRunTime"});
    t.writeControl = wc == "timeStep" ? WriteControl::timeStep : wc == "runTime" ? WriteControl::runTime : WriteControl::adjustableRunTime;
    t.writeInterval = d.getPositive("writeInterval");
    if (t.writeControl == WriteControl::timeStep && t.writeInterval != std::floor(t.writeInterval))
        d.fail("writeInterval", "must be a whole number of steps with writeControl timeStep");
    t.binary = d.getWordOrDefault("writeFormat", {"ascii", "binary"}, "ascii") == "binary";
    t.purgeWrite = d.getOrDefault<int>("purgeWrite", 0);
    if (t.purgeWrite < 0) d.fail("purgeWrite", "must be >= 0 (0 keeps every time folder)");
    t.timePrecision = d.getOrDefault<int>("timePrecision", 6);
    if (t.timePrecision < 1 || t.timePrecision > 17) d.fail("timePrecision", "must be between 1 and 17");
    t.logInterval = d.getOrDefault<int>("logInterval", 100);
    if (t.logInterval < 1) d.fail("logInterval", "must be >= 1");
    return t;
}

std::string TimeControl::timeName(double t) const {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.*g", timePrecision, t);
    return buf;
}

double TimeControl::nextWriteTime(double t) const {
    const double k = std::floor(t / writeInterval + 1e-9);
    return (k + 1) * writeInterval;
}

std::vector<std::pair<double, std::string>> listTimeFolders(const std::string& caseDir) {
    namespace fs = std::filesystem;
    std::vector<std::pair<double, std::string>> out;
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(caseDir, ec)) {
        if (!e.is_directory()) continue;
        const std::string name = e.path().filename().string();
        char* end = nullptr;
        const double t = std::strtod(name.c_str(), &end);
        if (name.empty() || *end != '\0' || !std::isfinite(t)) continue;
        if (!fs::exists(e.path() / "liquid") && !fs::exists(e.path() / "wall") && !fs::exists(e.path() / "solid")) continue;
        out.emplace_back(t, name);
    }
    std::sort(out.begin(), out.end());
    return out;
}

}  // namespace sph
