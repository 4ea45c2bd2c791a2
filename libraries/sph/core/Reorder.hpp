#pragma once
// Per-particle data follows a renumbering: new index k holds old order[k].
#include <cstdint>
#include <vector>

namespace sph {

// v's first order.size() entries become v[order[0]], v[order[1]], ...; the rest
// (a particle set shrinking by erase) are left for the caller to drop.
template <class V>
void reorder(V& v, const std::vector<std::uint32_t>& order) {
    V g = v;
    for (std::size_t k = 0; k < order.size(); ++k) g[k] = v[order[k]];
    v.swap(g);
}

}  // namespace sph
