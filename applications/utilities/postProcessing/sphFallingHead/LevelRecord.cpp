#include "LevelRecord.hpp"

#include "sph/dictionary/InputError.hpp"
#include "sph/functionObjects/types/DatFormat.hpp"

#include <cmath>
#include <fstream>
#include <sstream>

namespace sph {

namespace {

std::string range(const LevelRecord& r) {
    return "the record '" + r.file + "' (t = " + fo::numText(r.t.front()) + " .. " + fo::numText(r.t.back()) + " s)";
}

}  // namespace

LevelRecord readLevelRecord(const std::string& path) {
    std::ifstream in(path);
    if (!in) throw InputError("cannot open the level record '" + path + "'");
    LevelRecord r;
    r.file = path;
    std::string line;
    for (int n = 1; std::getline(in, line); ++n) {
        const auto hash = line.find('#');
        std::istringstream ss(line.substr(0, hash));
        std::string a, b, extra;
        if (!(ss >> a)) continue;  // blank or comment
        char* endA = nullptr;
        char* endB = nullptr;
        const bool two = bool(ss >> b) && !(ss >> extra);
        const double t = std::strtod(a.c_str(), &endA), h = two ? std::strtod(b.c_str(), &endB) : 0;
        if (!two || *endA || *endB || !std::isfinite(t) || !std::isfinite(h))
            throw InputError("expected two numbers per row (time level), got '" + line + "'", path, n);
        if (!r.t.empty() && !(t > r.t.back()))
            throw InputError("times must increase: t = " + fo::numText(t) + " after " + fo::numText(r.t.back()) +
                                 " (a restart's rows belong in their own start-time folder)", path, n);
        r.t.push_back(t);
        r.level.push_back(h);
    }
    if (r.t.size() < 2) throw InputError("the level record '" + path + "' holds fewer than two rows");
    return r;
}

double LevelRecord::levelAt(double time) const {
    if (!(time >= t.front() && time <= t.back()))
        throw InputError("t = " + fo::numText(time) + " s lies outside " + range(*this));
    std::size_t k = 1;
    while (k + 1 < t.size() && t[k] < time) ++k;
    const double w = (time - t[k - 1]) / (t[k] - t[k - 1]);
    return level[k - 1] + w * (level[k] - level[k - 1]);
}

double LevelRecord::timeAtLevel(double value, double after) const {
    const double start = levelAt(after);
    if (start < value)
        throw InputError("level " + fo::numText(value) + " m: the level at t = " + fo::numText(after) + " s is already " +
                         fo::numText(start) + " m, so the time lies outside " + range(*this));
    // From the segment holding `after` on, the first one that reaches `value`.
    double t0 = after, h0 = start;
    for (std::size_t k = 0; k < t.size(); ++k) {
        if (t[k] <= after) continue;
        if (level[k] <= value) return h0 == level[k] ? t0 : t0 + (h0 - value) / (h0 - level[k]) * (t[k] - t0);
        t0 = t[k];
        h0 = level[k];
    }
    throw InputError("level " + fo::numText(value) + " m: never reached after t = " + fo::numText(after) +
                     " s (last level " + fo::numText(level.back()) + " m), so the time lies outside " + range(*this));
}

}  // namespace sph
