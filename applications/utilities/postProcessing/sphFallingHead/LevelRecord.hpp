#pragma once
// A recorded water level, time against level (a waterLevel function object's
// .dat, or any two-column file with '#' comments), and the two look-ups a
// falling-head evaluation needs: the level at a time, the time at a level.
#include <string>
#include <vector>

namespace sph {

struct LevelRecord {
    std::string file;
    std::vector<double> t, level;  // t strictly increasing

    // Linear interpolation; an InputError outside [t.front(), t.back()].
    double levelAt(double time) const;
    // The first time at or after `after` when the level falls to `value`
    // (linear in the crossing interval); an InputError if it never does.
    double timeAtLevel(double value, double after) const;
};

// Throws an InputError naming the file (missing) or the line (malformed row,
// non-increasing time, fewer than two rows).
LevelRecord readLevelRecord(const std::string& path);

}  // namespace sph
