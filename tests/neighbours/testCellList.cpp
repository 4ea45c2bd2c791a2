// CellList against brute force: random particles (fixed seeds) in 2D and 3D,
// bounded and periodic axes. The pairs (i, j) within r must be exactly the
// brute-force set (minimum image on periodic axes), each reported once, with
// x_ij = x_i - x_j of that image and r2 = |x_ij|^2.
#include "sph/neighbours/CellList.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <random>
#include <sstream>
#include <tuple>
#include <vector>

using namespace sph;

namespace {

template <int D>
struct Hit {
    std::uint32_t i, j;
    Vec<D> xij;
    Real r2;
};

template <int D>
std::vector<Vec<D>> randomPoints(std::size_t n, const Box<D>& box, std::mt19937& gen) {
    std::vector<Vec<D>> x(n);
    for (auto& p : x)
        for (int d = 0; d < D; ++d) {
            std::uniform_real_distribution<Real> u(box.lo[d], box.hi[d]);
            do p[d] = u(gen); while (p[d] >= box.hi[d]);  // periodic axes hold [lo, hi)
        }
    return x;
}

// Minimum-image brute force: every query i against every built j.
template <int D>
std::vector<Hit<D>> bruteForce(const std::vector<Vec<D>>& xi, const std::vector<Vec<D>>& xj, const Box<D>& box, Real r) {
    std::vector<Hit<D>> out;
    for (std::uint32_t i = 0; i < xi.size(); ++i)
        for (std::uint32_t j = 0; j < xj.size(); ++j) {
            Vec<D> d = xi[i] - xj[j];
            for (int k = 0; k < D; ++k) {
                if (!box.periodic[k]) continue;
                const Real L = box.hi[k] - box.lo[k];
                if (d[k] > L / 2) d[k] -= L;
                else if (d[k] < -L / 2) d[k] += L;
            }
            const Real r2 = d.squaredNorm();
            if (r2 < r * r) out.push_back({i, j, d, r2});
        }
    return out;
}

template <int D>
std::vector<Hit<D>> cellSearch(const std::vector<Vec<D>>& xi, const std::vector<Vec<D>>& xj, const Box<D>& box,
                               Real cellSize, Real r) {
    CellList<D> cl;
    cl.setGrid(box, cellSize);
    cl.build(xj);
    // order() is a permutation of the built particles.
    auto ord = cl.order();
    std::sort(ord.begin(), ord.end());
    for (std::uint32_t k = 0; k < ord.size(); ++k) REQUIRE(ord[k] == k);
    std::vector<Hit<D>> out;
    for (std::uint32_t i = 0; i < xi.size(); ++i)
        cl.forNeighbours(xi[i], xj, r, [&](std::uint32_t j, const Vec<D>& xij, Real r2) { out.push_back({i, j, xij, r2}); });
    return out;
}

template <int D>
void compare(const std::vector<Vec<D>>& xi, const std::vector<Vec<D>>& xj, const Box<D>& box, Real cellSize, Real r) {
    auto bf = bruteForce<D>(xi, xj, box, r);
    auto cl = cellSearch<D>(xi, xj, box, cellSize, r);
    auto key = [](const Hit<D>& a, const Hit<D>& b) { return std::tie(a.i, a.j) < std::tie(b.i, b.j); };
    std::sort(bf.begin(), bf.end(), key);
    std::sort(cl.begin(), cl.end(), key);
    // The test must see real work: a few neighbours per particle on average.
    REQUIRE(bf.size() > 4 * xi.size());

    // Duplicates (a cell visited twice) would show up as equal adjacent keys.
    for (std::size_t k = 1; k < cl.size(); ++k) {
        INFO("pair (" << cl[k].i << ", " << cl[k].j << ") reported twice");
        REQUIRE(!(cl[k - 1].i == cl[k].i && cl[k - 1].j == cl[k].j));
    }
    // Exact set equality; report the first difference.
    std::size_t a = 0, b = 0, missing = 0, extra = 0;
    std::ostringstream firstDiff;
    while (a < bf.size() || b < cl.size()) {
        if (b == cl.size() || (a < bf.size() && key(bf[a], cl[b]))) {
            if (!missing++ && !extra) firstDiff << "missed pair (" << bf[a].i << ", " << bf[a].j << ") at r = " << std::sqrt(bf[a].r2);
            ++a;
        } else if (a == bf.size() || key(cl[b], bf[a])) {
            if (!extra++ && !missing) firstDiff << "spurious pair (" << cl[b].i << ", " << cl[b].j << ") at r = " << std::sqrt(cl[b].r2);
            ++b;
        } else {
            const Real tol = 1e-12 * (box.hi - box.lo).maxCoeff();
            INFO("pair (" << bf[a].i << ", " << bf[a].j << "): xij " << cl[b].xij.transpose() << " expected " << bf[a].xij.transpose());
            REQUIRE((cl[b].xij - bf[a].xij).cwiseAbs().maxCoeff() <= tol);
            REQUIRE(std::abs(cl[b].r2 - cl[b].xij.squaredNorm()) <= 1e-14 * r * r);
            REQUIRE(cl[b].r2 < r * r);
            ++a, ++b;
        }
    }
    INFO(firstDiff.str());
    CHECK(missing == 0);
    CHECK(extra == 0);
    CHECK(cl.size() == bf.size());
}

template <int D>
Box<D> makeBox(const Vec<D>& lo, const Vec<D>& hi, std::array<bool, D> periodic) {
    Box<D> b;
    b.lo = lo;
    b.hi = hi;
    b.periodic = periodic;
    return b;
}

}  // namespace

TEST_CASE("CellList 2D matches brute force", "[neighbours]") {
    std::mt19937 gen(20240611);
    const Vec<2> lo(-0.3, 0.1), hi(0.7, 0.8);
    const Real r = 0.06;
    for (auto per : {std::array<bool, 2>{false, false}, {true, false}, {false, true}, {true, true}}) {
        DYNAMIC_SECTION("periodic x " << per[0] << ", y " << per[1]) {
            const Box<2> box = makeBox<2>(lo, hi, per);
            const auto x = randomPoints<2>(900, box, gen);
            SECTION("cell size = r") { compare<2>(x, x, box, r, r); }
            SECTION("cell size > r (search radius below the cell size)") { compare<2>(x, x, box, 1.7 * r, r); }
            SECTION("queries from another set (walls asking for liquid)") {
                const auto q = randomPoints<2>(300, box, gen);
                compare<2>(q, x, box, r, r);
            }
        }
    }
}

TEST_CASE("CellList 3D matches brute force", "[neighbours]") {
    std::mt19937 gen(77);
    const Vec<3> lo(0, -0.5, 1), hi(0.5, 0.1, 1.4);
    const Real r = 0.09;
    for (auto per : {std::array<bool, 3>{false, false, false}, {true, false, false}, {false, true, true}, {true, true, true}}) {
        DYNAMIC_SECTION("periodic x " << per[0] << ", y " << per[1] << ", z " << per[2]) {
            const Box<3> box = makeBox<3>(lo, hi, per);
            const auto x = randomPoints<3>(1200, box, gen);
            SECTION("cell size = r") { compare<3>(x, x, box, r, r); }
            SECTION("cell size > r") { compare<3>(x, x, box, 1.3 * r, r); }
        }
    }
}

TEST_CASE("CellList: periodic images across the seam and narrow periodic boxes", "[neighbours]") {
    SECTION("a pair across the periodic seam has the image offset in x_ij") {
        const Box<2> box = makeBox<2>(Vec<2>(0, 0), Vec<2>(1, 1), {true, false});
        const std::vector<Vec<2>> x{Vec<2>(0.01, 0.5), Vec<2>(0.98, 0.5)};
        CellList<2> cl;
        cl.setGrid(box, 0.1);
        cl.build(x);
        std::vector<std::pair<std::uint32_t, Vec<2>>> hits;
        cl.forNeighbours(x[0], x, 0.1, [&](std::uint32_t j, const Vec<2>& xij, Real) { hits.push_back({j, xij}); });
        REQUIRE(hits.size() == 2);
        std::sort(hits.begin(), hits.end(), [](auto& a, auto& b) { return a.first < b.first; });
        CHECK(hits[0].second.norm() == 0);
        CHECK(hits[1].second.x() == Approx(0.03).margin(1e-14));  // 0.01 - (0.98 - 1)
        CHECK(hits[1].second.y() == 0);
    }
    // Periodic axes only a few search radii long: cells are forced to be at least
    // three per axis; every pair within r must still be found once.
    for (Real cells : {Real(4.0), Real(3.0), Real(2.5), Real(2.05)}) {
        DYNAMIC_SECTION("periodic x of length " << cells << " r") {
            std::mt19937 gen(5);
            const Real r = 0.1;
            const Box<2> box = makeBox<2>(Vec<2>(0, 0), Vec<2>(cells * r, 1.0), {true, false});
            const auto x = randomPoints<2>(400, box, gen);
            compare<2>(x, x, box, r, r);
        }
    }
}

TEST_CASE("Box: contains and wrap", "[neighbours]") {
    const Box<2> box = makeBox<2>(Vec<2>(0, 0), Vec<2>(2, 1), {true, false});
    CHECK(box.contains(Vec<2>(5, 0.5)));    // periodic x: any x
    CHECK_FALSE(box.contains(Vec<2>(1, 1.5)));
    CHECK(box.contains(Vec<2>(1, 1)));      // closed on bounded axes
    Vec<2> a(-0.25, 0.5), b(2.0, 0.5), c(1.5, 0.5);
    box.wrap(a); box.wrap(b); box.wrap(c);
    CHECK(a.x() == 1.75);
    CHECK(b.x() == 0.0);
    CHECK(c.x() == 1.5);
    Vec<2> d(0.5, 3);
    box.wrap(d);
    CHECK(d.y() == 3);  // bounded axis untouched
}
