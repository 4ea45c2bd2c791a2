#pragma once
// Numbers in .dat files: the shortest text that reads back to the same double
// (full precision without 0.10000000000000001 noise), "nan" for no value.
#include <charconv>
#include <limits>
#include <ostream>
#include <string>

namespace sph::fo {

struct Num {
    double v;
};

inline std::string numText(double v) {
    if (v != v) return "nan";  // one spelling, whatever the sign bit of the NaN
    char buf[32];
    const auto r = std::to_chars(buf, buf + sizeof buf, v);
    return std::string(buf, r.ptr);
}

inline std::ostream& operator<<(std::ostream& o, Num n) { return o << numText(n.v); }

inline constexpr double noValue = std::numeric_limits<double>::quiet_NaN();

}  // namespace sph::fo
