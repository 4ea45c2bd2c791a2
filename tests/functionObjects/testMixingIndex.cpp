// The mixing index (issue 14): Lacey's index is 0 for a segregated agent, 1
// for a random mixture within its sampling spread, and in between for a half
// mixed state; the function object bins particles into its cells, counts the
// cells it is told to, and names a missing field.
#include "../support/ScratchDir.hpp"
#include "sph/dictionary/Dictionary.hpp"
#include "sph/dictionary/InputError.hpp"
#include "sph/functionObjects/FunctionObject.hpp"
#include "sph/functionObjects/types/MixingStatistics.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>
#include <algorithm>
#include <random>
#include <sstream>

using namespace sph;
using namespace sph::fo;
using Catch::Matchers::Contains;
using sph::testsupport::TempDir;

namespace {

// nCells cells of n particles of unit mass; agent(c, k) says whether particle k of cell c is agent.
template <class F>
std::vector<MixingCell> cellsOf(int nCells, int n, F&& agent) {
    std::vector<MixingCell> cells(nCells);
    for (int c = 0; c < nCells; ++c) {
        for (int k = 0; k < n; ++k) {
            cells[c].agent += agent(c, k) ? 1 : 0;
            cells[c].liquid += 1;
            cells[c].count += 1;
        }
        cells[c].value = cells[c].agent / cells[c].liquid;
    }
    return cells;
}

}  // namespace

TEST_CASE("mixing statistics: segregated 0, random 1, half mixed between", "[functionObjects][mixing]") {
    std::mt19937 rng(7);
    for (Real p : {0.5, 0.2}) {
        INFO("agent fraction " << p);
        const int nCells = 400, n = 25;
        // Segregated: the first p of the cells hold only agent.
        const auto seg = mixingStatistics(cellsOf(nCells, n, [&](int c, int) { return c < p * nCells; }));
        CHECK(seg.agentFraction == Approx(p).epsilon(1e-12));
        CHECK(seg.lacey == Approx(0).margin(1e-12));
        CHECK(seg.cv == Approx(std::sqrt(p * (1 - p)) / p).epsilon(1e-12));
        // Random: each particle agent with probability p. M's sampling spread is
        // sqrt(2/nCells) sr^2/(s0^2 - sr^2) = 0.003 here.
        std::bernoulli_distribution coin(p);
        const auto rnd = mixingStatistics(cellsOf(nCells, n, [&](int, int) { return coin(rng); }));
        CHECK(rnd.lacey == Approx(1).margin(0.02));
        // Half the cells random, half segregated: M near 1/2.
        const auto half = mixingStatistics(cellsOf(nCells, n, [&](int c, int) {
            return c < nCells / 2 ? coin(rng) : (c - nCells / 2) < p * nCells / 2;
        }));
        CHECK(half.lacey > 0.35);
        CHECK(half.lacey < 0.65);
        // Perfectly even (every cell at p exactly, beyond random): M above 1.
        const auto even = mixingStatistics(cellsOf(nCells, n, [&](int, int k) { return k < p * n; }));
        CHECK(even.lacey > 1);
    }
    // Nothing to mix: no agent at all.
    CHECK(std::isnan(mixingStatistics(cellsOf(10, 5, [](int, int) { return false; })).lacey));
}

TEST_CASE("mixingIndex: bins the liquid into its cells and writes Lacey's index over time", "[functionObjects][mixing]") {
    TempDir dir;
    const Dictionary d = Dictionary::fromString(
        "functions { mix { type mixingIndex; field agent; min (0 0); max (1 1); cells (4 4); writeControl timeStep; writeInterval 1; } }",
        "system/controlDict");
    auto fos = makeFunctionObjects<2>(&d.subDict("functions"), dir.str(), "0");
    Particles<2> p;
    p.liquid.addField("agent");
    const int m = 40;  // 40 x 40 particles, 10 x 10 per cell
    for (int j = 0; j < m; ++j)
        for (int i = 0; i < m; ++i) {
            const std::size_t k = p.liquid.size();
            p.liquid.resize(k + 1);
            p.liquid.id[k] = Label(k);
            p.liquid.x[k] = Vec<2>((i + 0.5) / m, (j + 0.5) / m);
            p.liquid.v[k].setZero();
            p.liquid.a[k].setZero();
            p.liquid.rho[k] = 1000;
            p.liquid.m[k] = 1000.0 / (m * m);
            p.liquid.field("agent")[k] = i < m / 2 ? 1 : 0;  // the left half is agent: segregated
        }
    const SampleContext<2> ctx{p, 0.03, 0.06, 1.0 / m, 1000, Vec<2>(0, -9.81), [](Real) { return Real(0); }};
    fos[0]->execute(ctx, 0);
    std::mt19937 rng(3);
    std::shuffle(p.liquid.field("agent").begin(), p.liquid.field("agent").end(), rng);  // now random
    fos[0]->execute(ctx, 1);
    std::ifstream in(dir.str() + "/postProcessing/mix/0/mix.dat");
    std::string line;
    std::vector<std::vector<double>> rows;
    while (std::getline(in, line)) {
        if (line.empty() || line[0] == '#') {
            if (line.rfind("# time", 0) == 0) CHECK(line == "# time[s] cells mean variance CV agentFraction laceyIndex");
            continue;
        }
        std::istringstream s(line);
        std::vector<double> v;
        for (double x; s >> x;) v.push_back(x);
        rows.push_back(v);
    }
    REQUIRE(rows.size() == 2);
    CHECK(rows[0][1] == 16);                               // every cell has liquid (no soil in the case)
    CHECK(rows[0][5] == Approx(0.5).epsilon(1e-12));       // agent fraction
    CHECK(rows[0][6] == Approx(0).margin(1e-12));          // segregated
    CHECK(rows[1][6] == Approx(1).margin(0.35));           // random, 16 cells of 100: sampling spread ~0.35
    CHECK(rows[1][6] > 0.6);

    // A case whose liquid has no such field: the message names it and the fix.
    const Dictionary bad = Dictionary::fromString("functions { mix { type mixingIndex; field dye; min (0 0); max (1 1); cells (2 2); } }",
                                                  "system/controlDict");
    auto fo2 = makeFunctionObjects<2>(&bad.subDict("functions"), dir.str(), "0");
    try {
        fo2[0]->execute(ctx, 0);
        FAIL("no error");
    } catch (const InputError& e) {
        CHECK_THAT(std::string(e.what()), Contains("no field 'dye'") && Contains("fields { dye 1; }"));
    }
    const Dictionary badCells = Dictionary::fromString("functions { mix { type mixingIndex; field agent; min (0 0); max (1 1); cells (2); } }",
                                                       "system/controlDict");
    CHECK_THROWS_WITH(makeFunctionObjects<2>(&badCells.subDict("functions"), dir.str(), "0"), Contains("expected 2 counts"));
}
