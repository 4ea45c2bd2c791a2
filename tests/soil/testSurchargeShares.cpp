// The surcharge's shares (soil/Surcharge.hpp, issue 13): on a soil layer
// filled as sphFill fills it, the shares add to q over the surface whatever
// dp and the layer's width, lie in the top rows only, and are the same in
// every column. (Columns found by rounding x/dp on the fill's (k + 1/2) dp
// lattice merged two in twenty at dp 1.25 mm, width 25 mm: 5 % of the load lost.)
#include "sph/kernels/WendlandC2.hpp"
#include "sph/neighbours/VerletList.hpp"
#include "sph/soil/Surcharge.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace sph;

TEST_CASE("surcharge shares add to q over the surface at any dp and width", "[soil][mobile][surcharge]") {
    const Real q = 2000, rho = 1600, height = 0.02;
    for (const Real dp : {0.001, 0.00125, 0.002, 0.0025, 0.003}) {
        for (const Real width : {0.02, 0.025, 0.0375}) {
            const int nx = int(std::lround(width / dp)), ny = int(std::lround(height / dp));
            ParticleSet<2> S(Phase::solid);
            for (int j = 0; j < ny; ++j)
                for (int i = 0; i < nx; ++i) {
                    S.x.push_back(Vec<2>((i + 0.5) * dp, (j + 0.5) * dp));
                    S.m.push_back(rho * dp * dp);
                    S.rho.push_back(rho);
                }
            Box<2> box;
            box.lo = Vec<2>(0, -dp);
            box.hi = Vec<2>(nx * dp, 2 * height);
            box.periodic = {true, false};
            const WendlandC2<2> kernel(1.5 * dp);
            VerletList<2> pairs;
            pairs.setGrid(box, kernel.radius(), 0);
            pairs.update(S.x, true);
            const auto a = soil::surchargeShares(S, pairs, kernel, Vec<2>(0, -9.81), dp, q);
            INFO("dp " << dp << ", width " << width);
            Real total = 0, deepest = 0;
            std::vector<Real> perColumn(nx, 0);
            for (std::size_t k = 0; k < S.size(); ++k) {
                total += S.m[k] * a[k];
                perColumn[k % nx] += S.m[k] * a[k];
                if (a[k] > 0) deepest = std::max(deepest, height - S.x[k][1]);
            }
            CHECK(total == Approx(q * nx * dp).epsilon(1e-12));
            for (const Real c : perColumn) CHECK(c == Approx(q * dp).epsilon(1e-9));
            CHECK(deepest < 3 * dp);
        }
    }
}
