// NeighbourList: the same neighbours, in the same order, with the same
// separations (periodic images included) as a direct cell-list query; the
// capacity grows when a particle has more neighbours than it holds; made
// symmetric (per-particle radii), each pair within the larger radius is in both rows.
#include "sph/neighbours/NeighbourList.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <random>

using namespace sph;

namespace {

// The unit box, periodic on every axis or on none.
template <int D>
Box<D> unitBox(bool periodic) {
    Box<D> box;
    box.lo = Vec<D>::Zero();
    box.hi = Vec<D>::Ones();
    box.periodic.fill(periodic);
    return box;
}

template <int D>
void compare(bool periodic, int n, Real spread) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<Real> u(0, 1);
    const Box<D> box = unitBox<D>(periodic);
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

namespace {

// Random points with radii from 0.05 to 0.2 (an adaptive h that varies five
// times over the set); the rows from `rows` on play a parallel run's ghosts.
template <int D>
void symmetricCase(bool periodic, std::size_t rows) {
    std::mt19937 rng(11);
    std::uniform_real_distribution<Real> u(0, 1);
    const Box<D> box = unitBox<D>(periodic);
    const int n = 400;
    std::vector<Vec<D>> x(n);
    std::vector<Real> radius(n);
    for (int i = 0; i < n; ++i) {
        for (int d = 0; d < D; ++d) x[i][d] = u(rng);
        radius[i] = 0.05 + 0.15 * u(rng) * u(rng);
    }
    CellList<D> cells;
    cells.setGrid(box, 0.05);
    cells.build(x);
    NeighbourList<D> list;
    list.build(x, cells, [&](std::size_t i) { return radius[i]; });
    list.sortByIndex();
    list.symmetrize(rows);
    // Every pair within the larger of its two radii, and only those, in the rows below `rows`, in index order.
    std::size_t expected = 0;
    for (int i = 0; i < n; ++i) {
        std::vector<std::uint32_t> listed;
        list.forEach(std::size_t(i), x, [&](std::uint32_t j, const Vec<D>& xij, Real r2) {
            listed.push_back(j);
            CHECK(std::sqrt(r2) < std::max(radius[i], radius[j]));
            Vec<D> d = x[i] - x[j];  // the nearest image
            for (int k = 0; k < D; ++k) if (periodic) d[k] -= std::round(d[k]);
            CHECK((xij - d).norm() < 1e-12);
        });
        if (std::size_t(i) >= rows) {
            CHECK(listed.empty());
            continue;
        }
        CHECK(std::is_sorted(listed.begin(), listed.end()));
        std::vector<std::uint32_t> direct;
        for (int j = 0; j < n; ++j) {
            if (j == i) continue;
            Vec<D> d = x[i] - x[j];
            for (int k = 0; k < D; ++k) if (periodic) d[k] -= std::round(d[k]);
            if (d.norm() < std::max(radius[i], radius[j])) direct.push_back(std::uint32_t(j));
        }
        CHECK(listed == direct);
        expected += direct.size();
    }
    CHECK(list.pairs() == Approx(double(expected)));
}

}  // namespace

TEST_CASE("neighbour list made symmetric: each pair within the larger of its two radii is in both rows, ghost rows empty",
          "[neighbours]") {
    for (bool periodic : {false, true}) {
        INFO("periodic " << periodic);
        symmetricCase<2>(periodic, 400);
        symmetricCase<2>(periodic, 300);  // the last 100: ghosts
        symmetricCase<3>(periodic, 400);
    }
}
