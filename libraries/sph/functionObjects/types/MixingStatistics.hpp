#pragma once
// How well a liquid agent is spread over cells (mixingIndex): the coefficient
// of variation of a per-cell value and Lacey's (1954) index
//   M = (s0^2 - s^2)/(s0^2 - sr^2),
// s^2 the variance of the cells' agent fraction of the liquid, s0^2 = p (1 - p)
// that of the fully segregated state (every cell all agent or none), and
// sr^2 = p (1 - p)/n that of a random mixture of n particles per cell, p the
// agent fraction over all the cells. M is 0 segregated and 1 random.
#include "sph/core/Types.hpp"

#include <cmath>
#include <limits>
#include <vector>

namespace sph::fo {

struct MixingCell {
    Real agent = 0;    // sum of agent x mass over the cell's liquid
    Real liquid = 0;   // sum of mass over the cell's liquid
    Real count = 0;    // liquid particles in the cell
    Real value = 0;    // the measure whose CV is reported (fraction, or volume per bulk volume)
};

struct MixingStatistics {
    std::size_t cells = 0;
    Real mean = 0, variance = 0, cv = 0;  // of MixingCell::value over the cells (population variance)
    Real agentFraction = 0;               // p
    Real lacey = std::numeric_limits<Real>::quiet_NaN();  // nan when p is 0 or 1 (nothing to mix)
};

inline MixingStatistics mixingStatistics(const std::vector<MixingCell>& cells) {
    MixingStatistics m;
    Real agent = 0, liquid = 0, count = 0;
    std::size_t n = 0;
    for (const auto& c : cells) {
        if (c.liquid <= 0) continue;  // a cell with no liquid has no fraction
        agent += c.agent;
        liquid += c.liquid;
        count += c.count;
        m.mean += c.value;
        ++n;
    }
    m.cells = n;
    if (n == 0) {
        m.mean = m.variance = m.cv = m.agentFraction = std::numeric_limits<Real>::quiet_NaN();
        return m;
    }
    m.mean /= Real(n);
    const Real p = agent / liquid, nBar = count / Real(n);
    Real sv = 0, sf = 0;
    for (const auto& c : cells) {
        if (c.liquid <= 0) continue;
        sv += (c.value - m.mean) * (c.value - m.mean);
        const Real f = c.agent / c.liquid - p;
        sf += f * f;
    }
    m.variance = sv / Real(n);
    m.cv = m.mean != 0 ? std::sqrt(m.variance) / m.mean : std::numeric_limits<Real>::quiet_NaN();
    m.agentFraction = p;
    const Real s0 = p * (1 - p), sr = s0 / nBar;
    if (s0 > 0 && s0 > sr) m.lacey = (s0 - sf / Real(n)) / (s0 - sr);
    return m;
}

}  // namespace sph::fo
