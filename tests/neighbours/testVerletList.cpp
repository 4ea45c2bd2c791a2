// VerletList: after every move, the pairs it gives are exactly the pairs within
// r (periodic images included), in index order, while it rebuilds only when
// some particle has moved half the skin; a wrap across a periodic face rebuilds.
// A renumbering of the particles is followed without a build (as are the
// targets of a CrossList).
#include "sph/neighbours/VerletList.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <numeric>
#include <random>

#include "sph/neighbours/CrossList.hpp"

using namespace sph;

namespace {

template <int D>
void followRandomWalk(bool periodic) {
    std::mt19937 rng(11);
    std::uniform_real_distribution<Real> u(0, 1), step(-1, 1);
    Box<D> box;
    box.lo = Vec<D>::Zero();
    box.hi = Vec<D>::Ones();
    box.periodic.fill(periodic);
    const int n = D == 2 ? 1000 : 1500;
    std::vector<Vec<D>> x(n);
    for (auto& p : x) for (int d = 0; d < D; ++d) p[d] = u(rng);
    const Real r = 0.1, skin = 0.02, move = 0.002;  // at most skin/2 after 5 steps
    VerletList<D> list;
    list.setGrid(box, r, skin);
    CellList<D> cells;
    cells.setGrid(box, r);
    const int steps = 40;
    for (int s = 0; s <= steps; ++s) {
        if (s > 0) {
            for (auto& p : x) {
                for (int d = 0; d < D; ++d) p[d] += move / std::sqrt(Real(D)) * step(rng);
                if (periodic) box.wrap(p);
                else for (int d = 0; d < D; ++d) p[d] = std::clamp(p[d], Real(0), Real(1));
            }
        }
        // Every 7 steps the particles are renumbered (as the solver's cell-order
        // sort does), and the list follows the new numbers without a build.
        if (s > 0 && s % 7 == 0) {
            std::vector<std::uint32_t> order(n);
            std::iota(order.begin(), order.end(), 0u);
            std::shuffle(order.begin(), order.end(), rng);
            std::vector<Vec<D>> renumbered(n);
            for (int k = 0; k < n; ++k) renumbered[k] = x[order[k]];
            x.swap(renumbered);
            const long before = list.builds();
            REQUIRE(list.permute(order));
            CHECK(list.builds() == before);
        }
        list.update(x, s == 0);
        cells.build(x);
        for (int i = 0; i < n; ++i) {
            std::vector<std::pair<std::uint32_t, Vec<D>>> direct, listed;
            cells.forNeighbours(x[i], x, r, [&](std::uint32_t j, const Vec<D>& xij, Real) {
                if (j != std::uint32_t(i)) direct.emplace_back(j, xij);
            });
            std::sort(direct.begin(), direct.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
            list.forEach(i, x, [&](std::uint32_t j, const Vec<D>& xij, Real) { listed.emplace_back(j, xij); });
            REQUIRE(listed.size() == direct.size());
            for (std::size_t k = 0; k < direct.size(); ++k) {
                REQUIRE(listed[k].first == direct[k].first);
                REQUIRE((listed[k].second - direct[k].second).norm() < 1e-12);
            }
        }
    }
    // Each particle moves at most `move` per step; the list may live skin/2/move
    // = 5 steps. Without periodic wraps it must not rebuild more than every 5
    // steps (the random walk rarely reaches that bound, so also fewer than 40).
    if (!periodic) {
        CHECK(list.builds() <= 1 + steps / 5);
        CHECK(list.builds() >= 2);
    } else {
        CHECK(list.builds() >= 2);
    }
}

}  // namespace

TEST_CASE("Verlet list gives the exact pairs of every step, bounded and periodic", "[neighbours]") {
    followRandomWalk<2>(false);
    followRandomWalk<2>(true);
    followRandomWalk<3>(false);
    followRandomWalk<3>(true);
}

TEST_CASE("CrossList: renumbered targets give the list built on the new numbers", "[neighbours]") {
    std::mt19937 rng(5);
    std::uniform_real_distribution<Real> u(0, 1);
    Box<3> box;
    box.hi = Vec<3>::Ones();
    box.periodic = {true, false, false};
    std::vector<Vec<3>> q(300), t(2000);
    for (auto& p : q) p = Vec<3>(u(rng), u(rng), u(rng));
    for (auto& p : t) p = Vec<3>(u(rng), u(rng), u(rng));
    const Real r = 0.12;
    CellList<3> cells;
    cells.setGrid(box, r / 2);  // finer than the radius: cells two deep are read
    cells.build(t);
    CrossList<3> moved;
    moved.build(q, t, cells, r);
    std::vector<std::uint32_t> order(t.size());
    std::iota(order.begin(), order.end(), 0u);
    std::shuffle(order.begin(), order.end(), rng);
    std::vector<Vec<3>> t2(t.size());
    for (std::size_t k = 0; k < t.size(); ++k) t2[k] = t[order[k]];
    moved.permuteTargets(order);
    cells.build(t2);
    CrossList<3> fresh;
    fresh.build(q, t2, cells, r);
    REQUIRE(moved.entries() == fresh.entries());
    REQUIRE(moved.entries() > 1000);
    for (std::size_t i = 0; i < q.size(); ++i) {
        std::vector<std::pair<std::uint32_t, Vec<3>>> a, b;
        moved.forEach(i, q, t2, [&](std::uint32_t j, const Vec<3>& xij, Real) { a.emplace_back(j, xij); });
        fresh.forEach(i, q, t2, [&](std::uint32_t j, const Vec<3>& xij, Real) { b.emplace_back(j, xij); });
        REQUIRE(a.size() == b.size());
        for (std::size_t k = 0; k < a.size(); ++k) {
            REQUIRE(a[k].first == b[k].first);
            REQUIRE((a[k].second - b[k].second).norm() < 1e-12);
        }
    }
}
