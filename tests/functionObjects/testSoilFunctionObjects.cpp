// Tests for the soil function objects waterContent and waterLevel on
// hand-built lattices whose answers are exact (volumes, no kernel).
#include "../support/ErrorOf.hpp"
#include "../support/ScratchDir.hpp"
#include "sph/dictionary/Dictionary.hpp"
#include "sph/dictionary/InputError.hpp"
#include "sph/functionObjects/FunctionObject.hpp"
#include "sph/functionObjects/types/WaterContent.hpp"
#include "sph/functionObjects/types/WaterLevel.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using namespace sph;
using Catch::Matchers::Contains;

namespace {

constexpr Real dp = 0.01, rho0 = 1000, rhoS = 2560;

using sph::testsupport::TempDir;

template <int D>
void add(ParticleSet<D>& s, const Vec<D>& x, Real rho) {
    const std::size_t n = s.size();
    s.resize(n + 1);
    s.id[n] = Label(n);
    s.x[n] = x;
    s.v[n].setZero();
    s.a[n].setZero();
    s.rho[n] = rho;
    s.m[n] = rho * std::pow(dp, D);
    s.p[n] = 0;
}

// nx x ny lattice points (i + 1/2) dp: liquid at bulk density n rho0, and
// (if withSoil) soil of porosity n at the same points, as sphFill makes them.
Particles<2> saturated(Real n, int nx, int ny, bool withSoil = true) {
    Particles<2> p;
    if (withSoil) {
        p.solid.addField("porosity");
        p.solid.addField("soilDensity");
    }
    for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i) {
            const Vec<2> x((i + 0.5) * dp, (j + 0.5) * dp);
            add<2>(p.liquid, x, n * rho0);
            if (!withSoil) continue;
            add<2>(p.solid, x, rhoS * (1 - n));
            p.solid.field("porosity").back() = n;
            p.solid.field("soilDensity").back() = rhoS;
        }
    return p;
}

template <int D>
SampleContext<D> context(const Particles<D>& p) {
    Vec<D> g = Vec<D>::Zero();
    g[D - 1] = -9.81;
    return SampleContext<D>{p, 1.3 * dp, 2.6 * dp, dp, rho0, g, [](Real) { return Real(0); }};
}

template <int D>
std::vector<std::unique_ptr<FunctionObject<D>>> make(const std::string& functions, const fs::path& caseDir) {
    const Dictionary d = Dictionary::fromString("functions {\n" + functions + "\n}\n", "system/controlDict");
    return makeFunctionObjects<D>(&d.subDict("functions"), caseDir.string(), "0");
}

// The header lines and the first data row of postProcessing/<name>/0/<name>.dat.
std::pair<std::vector<std::string>, std::vector<double>> readDat(const fs::path& caseDir, const std::string& name) {
    const fs::path f = caseDir / "postProcessing" / name / "0" / (name + ".dat");
    REQUIRE(fs::exists(f));
    std::ifstream in(f);
    std::vector<std::string> header;
    std::vector<double> row;
    std::string line, tok;
    while (std::getline(in, line)) {
        if (line.empty()) continue;
        if (line[0] == '#') { header.push_back(line); continue; }
        std::istringstream ss(line);
        while (ss >> tok) row.push_back(std::strtod(tok.c_str(), nullptr));
        break;
    }
    return {header, row};
}

using sph::testsupport::errorOf;

}  // namespace

TEST_CASE("waterContent of saturated soil is its porosity, n = 0.1 ... 0.9", "[functionObjects][soil]") {
    for (int k = 1; k <= 9; ++k) {
        const Real n = 0.1 * k;
        TempDir dir;
        const Particles<2> p = saturated(n, 20, 10);
        auto fos = make<2>("wc { type waterContent; min (0.02 0.02); max (0.12 0.08); }\n"
                           "all { type waterContent; min (0 0); max (0.2 0.1); }\n"
                           "half { type waterContent; min (0.1 0.05); max (0.3 0.15); }", dir.root);
        for (auto& fo : fos) fo->execute(context(p), 0.5);
        const auto [header, row] = readDat(dir.root, "wc");
        CHECK(header.back() == "# time[s] theta porosity");
        REQUIRE(row.size() == 3);
        CHECK(row[0] == 0.5);
        CHECK(std::abs(row[1] - n) < 1e-12);
        CHECK(std::abs(row[2] - n) < 1e-12);
        const auto all = readDat(dir.root, "all").second;
        CHECK(std::abs(all[1] - n) < 1e-12);
        CHECK(std::abs(all[2] - n) < 1e-12);
        // A quarter of this box holds saturated soil, the rest nothing.
        const auto half = readDat(dir.root, "half").second;
        CHECK(std::abs(half[1] - n / 4) < 1e-12);
        CHECK(std::abs(half[2] - (1 - (1 - n) / 4)) < 1e-12);
    }
}

TEST_CASE("waterContent: free water is theta 1, porosity nan without soil fields", "[functionObjects][soil]") {
    TempDir dir;
    Particles<2> p = saturated(1.0, 10, 10, false);  // bulk density rho0: free water
    auto fos = make<2>("wc { type waterContent; min (0 0); max (0.1 0.1); }", dir.root);
    fos[0]->execute(context(p), 0);
    const auto row = readDat(dir.root, "wc").second;
    CHECK(std::abs(row[1] - 1) < 1e-12);
    CHECK(std::isnan(row[2]));
    // Soil fields present but no solid in the box: all pore space.
    p.solid.addField("soilDensity");
    const fo::WaterContent<2>& wc = dynamic_cast<const fo::WaterContent<2>&>(*fos[0]);
    CHECK(wc.porosity(context(p)) == 1);
}

TEST_CASE("waterLevel of a block of height H on base 0 is H, and drains by volume", "[functionObjects][soil]") {
    TempDir dir;
    const int nx = 10, ny = 37;
    const Real H = ny * dp;
    Particles<2> p = saturated(1.0, nx, ny, false);
    auto fos = make<2>("tube { type waterLevel; min (0 0); max (0.1 1); }\n"
                       "inner { type waterLevel; min (0.03 0); max (0.07 2); up y; }", dir.root);
    for (auto& fo : fos) fo->execute(context(p), 1.5);
    const auto [header, row] = readDat(dir.root, "tube");
    CHECK(header.back() == "# time[s] level[m]");
    REQUIRE(row.size() == 2);
    CHECK(row[0] == 1.5);
    CHECK(std::abs(row[1] - H) < 1e-12);
    CHECK(std::abs(readDat(dir.root, "inner").second[1] - H) < 1e-12);
    // One particle less: the level falls by its volume over the width, not by dp.
    const auto& level = dynamic_cast<const fo::WaterLevel<2>&>(*fos[0]);
    std::vector<char> drop(p.liquid.size(), 0);
    drop.back() = 1;
    p.liquid.erase(drop);
    CHECK(std::abs(level.level(context(p)) - (H - dp * dp / 0.1)) < 1e-12);
}

TEST_CASE("waterLevel falls continuously as a row sinks through the box's lower face", "[functionObjects][soil]") {
    TempDir dir;
    const int nx = 10, ny = 20;
    Particles<2> p = saturated(1.0, nx, ny, false);
    for (auto& x : p.liquid.x) x[1] += 0.5;  // the column stands on y = 0.5
    auto fos = make<2>("tube { type waterLevel; min (0 0.5); max (0.1 1); }", dir.root);
    const auto& level = dynamic_cast<const fo::WaterLevel<2>&>(*fos[0]);
    const Real H = ny * dp;
    // Sinking the whole column by s lowers the level by s while the bottom row
    // crosses the face (not by dp at once).
    CHECK(std::abs(level.level(context(p)) - (0.5 + H)) < 1e-12);
    for (int k = 1; k <= 10; ++k) {
        for (auto& x : p.liquid.x) x[1] -= 0.1 * dp;
        CHECK(std::abs(level.level(context(p)) - (0.5 + H - k * 0.1 * dp)) < 1e-12);
    }
}

TEST_CASE("waterLevel in 3D, up from gravity", "[functionObjects][soil]") {
    TempDir dir;
    Particles<3> p;
    const int nz = 12;
    for (int k = 0; k < nz; ++k)
        for (int j = 0; j < 4; ++j)
            for (int i = 0; i < 5; ++i) add<3>(p.liquid, Vec<3>((i + 0.5) * dp, (j + 0.5) * dp, 0.1 + (k + 0.5) * dp), rho0);
    auto fos = make<3>("tube { type waterLevel; min (0 0 0.1); max (0.05 0.04 0.5); }", dir.root);
    fos[0]->execute(context(p), 0);
    CHECK(std::abs(readDat(dir.root, "tube").second[1] - (0.1 + nz * dp)) < 1e-12);
}

TEST_CASE("soil function object input errors name the line", "[functionObjects][soil]") {
    TempDir dir;
    SECTION("a box corner with the wrong number of components") {
        const InputError e = errorOf([&] { make<2>("wc {\n type waterContent;\n min (0 0 0);\n max (1 1); }", dir.root); });
        CHECK(e.line() == 4);
        CHECK_THAT(e.what(), Contains("system/controlDict:4") && Contains("min") && Contains("expected 2 components"));
        const InputError e3 = errorOf([&] { make<3>("l { type waterLevel;\n min (0 0 0);\n max (1 1); }", dir.root); });
        CHECK(e3.line() == 4);
        CHECK_THAT(e3.what(), Contains("max") && Contains("expected 3 components"));
    }
    SECTION("min must lie below max in every component") {
        const InputError e = errorOf([&] { make<2>("wc { type waterContent;\n min (0 0.5);\n max (1 0.5); }", dir.root); });
        CHECK(e.line() == 4);
        CHECK_THAT(e.what(), Contains("max") && Contains("must exceed min") && Contains("y: min 0.5, max 0.5"));
        const InputError e2 = errorOf([&] { make<2>("l { type waterLevel;\n min (2 0);\n max (1 1); }", dir.root); });
        CHECK(e2.line() == 4);
        CHECK_THAT(e2.what(), Contains("x: min 2, max 1"));
    }
    SECTION("up is an axis name, and keywords are checked") {
        const InputError e = errorOf([&] { make<2>("l { type waterLevel; min (0 0); max (1 1);\n up z; }", dir.root); });
        CHECK(e.line() == 3);
        CHECK_THAT(e.what(), Contains("x, y"));
        const InputError k = errorOf([&] { make<2>("l { type waterContent; min (0 0); max (1 1);\n up y; }", dir.root); });
        CHECK(k.line() == 3);
        CHECK_THAT(k.what(), Contains("unknown keyword 'up'"));
    }
}
