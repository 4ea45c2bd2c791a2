// NeighbourList: the same neighbours, in the same order, with the same
// separations (periodic images included) as a direct cell-list query; the
// capacity grows when a particle has more neighbours than it holds.
#include "sph/neighbours/NeighbourList.hpp"

#include <catch2/catch.hpp>

#include <random>

using namespace sph;

namespace {

template <int D>
void compare(bool periodic, int n, Real spread) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<Real> u(0, 1);
    Box<D> box;
    box.lo = Vec<D>::Zero();
    box.hi = Vec<D>::Ones();
    box.periodic.fill(periodic);
    std::vector<Vec<D>> x(n);
    for (auto& p : x) for (int d = 0; d < D; ++d) p[d] = spread * u(rng);
    const Real r = 0.12;
    CellList<D> cells;
    cells.setGrid(box, r);
    cells.build(x);
    NeighbourList<D> list;
    list.build(x, cells, r);
    for (int i = 0; i < n; ++i) {
        std::vector<std::pair<std::uint32_t, Vec<D>>> direct, listed;
        cells.forNeighbours(x[i], x, r, [&](std::uint32_t j, const Vec<D>& xij, Real) {
            if (j != std::uint32_t(i)) direct.emplace_back(j, xij);
        });
        list.forEach(i, x, [&](std::uint32_t j, const Vec<D>& xij, Real r2) {
            listed.emplace_back(j, xij);
            REQUIRE(r2 == xij.squaredNorm());
        });
        REQUIRE(listed.size() == direct.size());
        for (std::size_t k = 0; k < direct.size(); ++k) {
            REQUIRE(listed[k].first == direct[k].first);
            REQUIRE((listed[k].second - direct[k].second).norm() == 0);  // bit-identical separations
        }
    }
}

}  // namespace

TEST_CASE("neighbour list equals the cell-list query, bounded and periodic", "[neighbours]") {
    compare<2>(false, 2000, 1.0);
    compare<2>(true, 2000, 1.0);
    compare<3>(true, 3000, 1.0);
}

TEST_CASE("neighbour list grows past its initial capacity", "[neighbours]") {
    // 600 particles packed in a 0.1 box: each has ~600 neighbours, far above 48.
    compare<2>(false, 600, 0.1);
}
