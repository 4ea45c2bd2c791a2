#pragma once
// The free surfaces of a seepage case as ponds: each connected set of surface
// particles (a standpipe, a tailwater) is one body of hydrostatic free water
// whose surface is one level, the mean of its particles' tops
// (DarcySeepageModel.hpp mirrors the head across it).
#include "sph/core/Types.hpp"

#include <numeric>
#include <vector>

namespace sph {

struct Ponds {
    std::vector<int> id;      // per particle: its pond, or -1 off the surface
    std::vector<Real> level;  // per pond
};

// surface[i]: particle i is on a free surface; top[i]: the height of its top;
// neighbours(i, visit) calls visit(j) for each neighbour j of i.
template <class Neighbours>
Ponds findPonds(const std::vector<char>& surface, const std::vector<Real>& top, Neighbours&& neighbours) {
    const std::size_t N = surface.size();
    std::vector<std::size_t> parent(N);
    std::iota(parent.begin(), parent.end(), std::size_t(0));
    auto root = [&](std::size_t i) {
        while (parent[i] != i) i = parent[i] = parent[parent[i]];
        return i;
    };
    for (std::size_t i = 0; i < N; ++i) {
        if (!surface[i]) continue;
        neighbours(i, [&](std::size_t j) {
            if (!surface[j]) return;
            const std::size_t a = root(i), b = root(j);
            if (a != b) parent[std::max(a, b)] = std::min(a, b);
        });
    }
    Ponds out{std::vector<int>(N, -1), {}};
    std::vector<int> pondOfRoot(N, -1);
    std::vector<std::size_t> count;
    for (std::size_t i = 0; i < N; ++i) {
        if (!surface[i]) continue;
        int& p = pondOfRoot[root(i)];
        if (p < 0) { p = int(out.level.size()); out.level.push_back(0); count.push_back(0); }
        out.id[i] = p;
        out.level[p] += top[i];
        ++count[p];
    }
    for (std::size_t p = 0; p < out.level.size(); ++p) out.level[p] /= Real(count[p]);
    return out;
}

}  // namespace sph
