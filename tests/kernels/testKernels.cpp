// Kernel checks for every kernel of KernelList, in 2D and 3D: normalisation by
// quadrature, compact support and continuity, F(r) = (dW/dr)/r against a finite
// difference of W, and the lattice sums the solver relies on (h = 1.5 dp).
// Reference values come from first principles (integral = 1, partition of
// unity, the gradient of a linear field), never from the kernels themselves.
#include "sph/kernels/CubicSpline.hpp"
#include "sph/kernels/KernelList.hpp"
#include "sph/kernels/WendlandC2.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <random>
#include <string>
#include <vector>

using namespace sph;

namespace {

template <class K>
struct KernelDim;
template <template <int> class KT, int D>
struct KernelDim<KT<D>> {
    static constexpr int value = D;
};

// Surface of the unit sphere in D dimensions: 2 pi (2D), 4 pi (3D).
template <int D>
constexpr Real sphereSurface() {
    return D == 2 ? 2 * Real(M_PI) : 4 * Real(M_PI);
}

// Composite Simpson of W(r) * |S^{D-1}| r^{D-1} over [0, 2h]; 4000 intervals
// put a node on r = h, where the cubic spline changes branch.
template <class K>
Real radialIntegral(const K& k) {
    constexpr int D = KernelDim<K>::value;
    const int n = 4000;
    const Real R = 2 * k.h(), dr = R / n;
    auto f = [&](Real r) { return k.W(r) * sphereSurface<D>() * std::pow(r, D - 1); };
    Real s = f(0) + f(R);
    for (int i = 1; i < n; ++i) s += (i % 2 ? 4 : 2) * f(i * dr);
    return s * dr / 3;
}

// Lattice of spacing dp around a point at `offset` (in units of dp) from a node:
// returns sum_j V W(|x - x_j|) and the tensor -sum_j V (x_j - x) (x - x_j)^T F,
// the SPH gradient of the linear field f = x (identity when complete).
template <class K>
std::pair<Real, std::array<std::array<Real, 3>, 3>> latticeSums(const K& k, Real dp, const std::array<Real, 3>& offset) {
    constexpr int D = KernelDim<K>::value;
    const Real V = std::pow(dp, D);
    const int m = static_cast<int>(std::ceil(2 * k.h() / dp)) + 2;
    Real sum = 0;
    std::array<std::array<Real, 3>, 3> G{};
    const int mz = D == 3 ? m : 0;
    for (int i = -m; i <= m; ++i)
        for (int j = -m; j <= m; ++j)
            for (int l = -mz; l <= mz; ++l) {
                // x - x_j with x at offset*dp and x_j at (i, j, l) dp
                std::array<Real, 3> xij{(offset[0] - i) * dp, (offset[1] - j) * dp, D == 3 ? (offset[2] - l) * dp : 0};
                Real r2 = 0;
                for (int d = 0; d < D; ++d) r2 += xij[d] * xij[d];
                const Real r = std::sqrt(r2);
                sum += V * k.W(r);
                const Real F = k.F(r);
                for (int a = 0; a < D; ++a)
                    for (int b = 0; b < D; ++b) G[a][b] += V * xij[a] * xij[b] * F;  // (x_j - x) = -xij
            }
    return {sum, G};
}

template <class K>
void checkKernel(Real h) {
    constexpr int D = KernelDim<K>::value;
    const K k(h);
    INFO(K::typeName << " " << D << "D, h = " << h);
    REQUIRE(k.h() == h);
    REQUIRE(k.radius() == Approx(2 * h).epsilon(1e-15));

    SECTION("normalised: integral of W over the support is 1") {
        CHECK(radialIntegral(k) == Approx(1).epsilon(1e-4));
    }

    SECTION("compact support of radius 2h, positive and decreasing inside") {
        // At r = 2h exactly, q = r (1/h) may round to 2 - 1 ulp: zero up to that rounding.
        CHECK(std::abs(k.W(2 * h)) <= 1e-40 * k.W(0));
        CHECK(std::abs(k.F(2 * h)) <= 1e-25 * std::abs(k.F(0)));
        CHECK(k.W(2 * h * (1 - 1e-6)) > 0);
        CHECK(k.W(2 * h * (1 + 1e-12)) == 0);
        CHECK(k.W(3 * h) == 0);
        CHECK(k.F(3 * h) == 0);
        CHECK(k.W(100 * h) == 0);
        const int n = 20000;
        Real prev = k.W(0);
        CHECK(prev > 0);
        for (int i = 1; i < n; ++i) {
            const Real r = 2 * h * i / n;
            const Real w = k.W(r);
            INFO("r/h = " << r / h);
            REQUIRE(w > 0);
            REQUIRE(w <= prev);
            prev = w;
        }
    }

    SECTION("W and F are continuous, including at r = h and at r = 2h") {
        const Real W0 = k.W(0), F0 = std::abs(k.F(0));
        for (Real q : {Real(1), Real(2)}) {
            INFO("q = " << q);
            const Real lo = q * h * (1 - 1e-10), hi = q * h * (1 + 1e-10);
            CHECK(std::abs(k.W(lo) - k.W(hi)) < 1e-8 * W0);
            CHECK(std::abs(k.F(lo) - k.F(hi)) < 1e-8 * F0);
        }
        // No jump anywhere: steps of 1e-5 h change W by at most max|dW/dr| * 1e-5 h.
        const int n = 220000;
        const Real dr = 2.2 * h / n;
        Real maxSlope = 0;
        for (int i = 1; i < n; ++i) maxSlope = std::max(maxSlope, std::abs(k.F(i * dr) * i * dr));
        Real worst = 0;
        for (int i = 0; i < n; ++i) worst = std::max(worst, std::abs(k.W((i + 1) * dr) - k.W(i * dr)) / dr);
        CHECK(worst <= 1.01 * maxSlope);
        CHECK(worst * dr < 1e-4 * W0);
    }

    SECTION("F(r) r is a central difference of W to 1e-6 relative") {
        const Real d = 1e-5 * h;
        for (int i = 1; i < 200; ++i) {
            const Real r = 0.01 * i * h;
            const Real fd = (k.W(r + d) - k.W(r - d)) / (2 * d);
            INFO("r/h = " << r / h << ", F r = " << k.F(r) * r << ", dW/dr (fd) = " << fd);
            REQUIRE(fd < 0);
            REQUIRE(std::abs(k.F(r) * r - fd) <= 1e-6 * std::abs(fd));
        }
        // At r = 0, F is the limit W''(0): W(d) - W(0) = W''(0) d^2 / 2 + O(d^3).
        const Real d0 = 1e-5 * h;
        const Real second = 2 * (k.W(d0) - k.W(0)) / (d0 * d0);
        CHECK(std::isfinite(k.F(0)));
        CHECK(k.F(0) == Approx(second).epsilon(1e-4));
        CHECK(k.F(1e-9 * h) == Approx(k.F(0)).epsilon(1e-6));
    }
}

template <class K>
void checkLattice() {
    constexpr int D = KernelDim<K>::value;
    const Real dp = 0.01;
    const K k(1.5 * dp);
    // Gradient completeness on the lattice: 1 % for Wendland C2 (the default),
    // 2 % for the cubic spline, whose second moment is less accurate here.
    const Real gradTol = std::string(K::typeName) == "WendlandC2" ? 0.01 : 0.02;
    std::mt19937 gen(12345);
    std::uniform_real_distribution<Real> u(0, 1);
    std::vector<std::array<Real, 3>> offsets{{0, 0, 0}, {0.5, 0.5, 0.5}, {0.5, 0, 0}, {0.25, 0.75, 0.1}};
    for (int s = 0; s < 8; ++s) offsets.push_back({u(gen), u(gen), u(gen)});
    for (const auto& off : offsets) {
        INFO(K::typeName << " " << D << "D, point at offset (" << off[0] << ", " << off[1] << ", " << off[2] << ") dp");
        const auto [sum, G] = latticeSums(k, dp, off);
        CHECK(sum == Approx(1).epsilon(0.01));
        for (int a = 0; a < D; ++a)
            for (int b = 0; b < D; ++b) {
                INFO("component " << a << b);
                CHECK(std::abs(-G[a][b] - (a == b ? 1 : 0)) < gradTol);
            }
    }
}

}  // namespace

TEMPLATE_TEST_CASE("kernel: normalisation, support, continuity and derivative", "[kernels]",
                   CubicSpline<2>, CubicSpline<3>, WendlandC2<2>, WendlandC2<3>) {
    // Non-unit smoothing lengths catch a wrong power of h in the normalisation.
    for (Real h : {Real(1), Real(0.015), Real(3.7)}) {
        DYNAMIC_SECTION("h = " << h) { checkKernel<TestType>(h); }
    }
}

TEMPLATE_TEST_CASE("kernel: lattice sums at h = 1.5 dp", "[kernels]",
                   CubicSpline<2>, CubicSpline<3>, WendlandC2<2>, WendlandC2<3>) {
    checkLattice<TestType>();
}

TEST_CASE("kernel list: names and dispatch by name", "[kernels]") {
    const auto names = Kernels::names();
    REQUIRE(names == std::vector<std::string>{"cubicSpline", "WendlandC2"});
    for (const auto& n : names) {
        Real w0 = -1;
        const bool found = withKernel<2>(n, 0.5, [&](auto k) { w0 = k.W(0); });
        CHECK(found);
        CHECK(w0 == (n == "cubicSpline" ? CubicSpline<2>(0.5).W(0) : WendlandC2<2>(0.5).W(0)));
    }
    CHECK_FALSE(withKernel<3>("quinticSpline", 0.5, [](auto) {}));
}
