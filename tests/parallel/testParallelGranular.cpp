// soilWaterSph -parallel with a dry moving soil under mpirun (issue 17): a
// column of the columnCollapse tutorial's bars collapsing across the cuts,
// decomposed into 1 subdomain, is the serial run bit for bit; into 2 and 4
// it loses and duplicates no soil or wall particle and keeps the serial
// run's positions and toe; a paddle turning in the soil keeps them too, and
// its loads; so does a 3D column on 4 processes, and a column started under
// a surcharge; a block sliding on a Coulomb floor keeps its spring-sliders
// across a cut; a restart equals the uninterrupted run byte for byte.
#ifdef SPH_MPIEXEC
#include "ParallelFixture.hpp"

#include <catch2/catch.hpp>

#include <map>
#include <set>
#include <sstream>

using namespace sph;
using namespace sph::test;

namespace {

ParticleSet<2> soilAt(const TempDir& c, const std::string& time) { return phaseAt(c, time, Phase::solid); }

Real largestShift(const ParticleSet<2>& a, const ParticleSet<2>& b) {
    Real d = 0;
    for (std::size_t k = 0; k < a.size(); ++k) d = std::max(d, (a.x[k] - b.x[k]).norm());
    return d;
}

Real toe(const ParticleSet<2>& S) {
    Real x = 0;
    for (const auto& p : S.x) x = std::max(x, p.x());
    return x;
}

const std::string set = "'" SPH_BIN_DIR "/sphDictionary' ";

// The columnCollapse tutorial (Bui et al. 2008: 0.2 x 0.1 m of bars, phi 19.8
// deg, geostatic start) at H/dp 25, to endTime, written every `write` s.
void makeCollapse(const TempDir& c, const std::string& endTime, const std::string& write) {
    for (const char* sub : {"system", "constant"})
        fs::copy(fs::path(SPH_SOURCE_DIR) / "tutorials/soilWaterSph/columnCollapse" / sub, c.path() / sub, fs::copy_options::recursive);
    requireOk(shell(c.path(), set + "system/fillDict -entry dp -set 0.004 && " + set + "system/controlDict -entry endTime -set " +
                                  endTime + " && " + set + "system/controlDict -entry writeInterval -set " + write + " && " + set +
                                  "system/controlDict -entry writeFormat -set binary && '" SPH_BIN_DIR "/sphFill'",
                    "log.fill"),
              "setting up the collapse");
}

}  // namespace

TEST_CASE("parallel dry soil: a column collapse, 1 subdomain is the serial run, 2 and 4 keep every particle and the serial run's "
          "positions",
          "[parallel][mpi][soil][mobile]") {
    TempDir serial("par-collapse");
    makeCollapse(serial, "0.3", "0.3");
    requireOk(runSoilWaterSph(serial.path(), false), "serial run");
    Particles<2> ref;
    readTimeFolder<2>((serial / "0.3").string(), ref);
    const ParticleSet<2> refS = soilAt(serial, "0.3");
    REQUIRE(toe(refS) > 0.4);  // the column (0.2 m long) has run out across the cuts

    for (int n : {1, 2, 4}) {
        DYNAMIC_SECTION(n << " subdomains") {
            TempDir c("par-collapse-" + std::to_string(n));
            copyCase(serial, c);
            runDecomposed(c, n, "soilWaterSph", n == 4 ? "rebalance 0.1;\n" : "");
            const ParticleSet<2> S = soilAt(c, "0.3");
            REQUIRE(S.id == refS.id);  // none lost, none duplicated
            Particles<2> all;
            readTimeFolder<2>((c / "0.3").string(), all);
            CHECK(all.wall.size() == ref.wall.size());
            CHECK(std::set<Label>(all.wall.id.begin(), all.wall.id.end()).size() == all.wall.size());
            if (n == 1) {
                CHECK(S.x == refS.x);
                CHECK(S.v == refS.v);
                CHECK(S.rho == refS.rho);
                CHECK(S.extra.at("stressXX") == refS.extra.at("stressXX"));
                CHECK(S.extra.at("plasticStrain") == refS.extra.at("plasticStrain"));
            } else {
                // Measured 6e-13 m (2) and 1.6e-13 m (4, rebalanced): the sums' order differs across the cuts.
                CHECK(largestShift(S, refS) < 1e-9);
                CHECK(toe(S) == Approx(toe(refS)).epsilon(1e-6));
            }
        }
    }
}

TEST_CASE("parallel dry soil: a 3D column collapse on 4 processes keeps the serial run's positions and every particle",
          "[parallel][mpi][soil][mobile]") {
    // The columnCollapse tutorial's bars as a 3D column 10 x 10 x 12 dp (dp 1 cm)
    // against the wall at x = 0, collapsing along x; cut along x and z.
    TempDir serial("par-collapse3D"), c("par-collapse3D-4");
    for (const TempDir* d : {&serial, &c}) {
        for (const char* sub : {"system", "constant"})
            fs::copy(fs::path(SPH_SOURCE_DIR) / "tutorials/soilWaterSph/columnCollapse" / sub, d->path() / sub, fs::copy_options::recursive);
        d->write("system/fillDict", header("fillDict") + "dimension 3;\ndp 0.01;\nregions\n{\n"
                 "    tank   { shape box; min (0 0 0); max (0.4 0.15 0.12); phase wall; mode wallLayers; open (ymax); }\n"
                 "    column { shape box; min (0 0 0); max (0.1 0.1 0.12); phase solid; mode fill; porosity 0.2; soilDensity 3312.5; }\n}\n");
        d->write("constant/g", header("g") + "value (0 -9.81 0);\n");
        requireOk(shell(d->path(), set + "system/controlDict -entry endTime -set 0.15 && " + set +
                                       "system/controlDict -entry writeInterval -set 0.15 && " + set +
                                       "system/controlDict -entry writeFormat -set binary && '" SPH_BIN_DIR "/sphFill'",
                        "log.fill"),
                  "setting up the 3D collapse");
    }
    requireOk(runSoilWaterSph(serial.path(), false), "serial run");
    runDecomposed(c, 4, "soilWaterSph", "rebalance 0.1;\n");
    Particles<3> ref, all;
    readTimeFolder<3>((serial / "0.15").string(), ref);
    readTimeFolder<3>((c / "0.15").string(), all);
    REQUIRE(all.solid.size() == ref.solid.size());
    CHECK(all.wall.size() == ref.wall.size());
    std::map<Label, Vec<3>> at;
    for (std::size_t k = 0; k < ref.solid.size(); ++k) at[ref.solid.id[k]] = ref.solid.x[k];
    Real shift = 0, moved = 0;
    for (std::size_t k = 0; k < all.solid.size(); ++k) {
        REQUIRE(at.count(all.solid.id[k]));
        shift = std::max(shift, (all.solid.x[k] - at[all.solid.id[k]]).norm());
        moved = std::max(moved, all.solid.x[k].x());
    }
    CHECK(moved > 0.15);   // the column (0.1 m long) has run out across the cuts
    CHECK(shift < 1e-9);   // measured 6.5e-15 m at 0.3 s (5 rebalances)
}

TEST_CASE("parallel dry soil: a paddle turning in the soil, its loads and the soil as in the serial run", "[parallel][mpi][soil][mobile]") {
    TempDir serial("par-paddle"), c("par-paddle-4");
    for (const TempDir* d : {&serial, &c}) {
        d->write("system/fillDict", header("fillDict") + "dimension 2;\ndp 0.005;\nwallLayers 3;\nregions\n{\n"
                 "    soil   { shape box; min (0 0); max (0.2 0.1); phase solid; mode fill; porosity 0.4; soilDensity 2650; }\n"
                 "    trough { shape box; min (0 0); max (0.2 0.2); phase wall; mode wallLayers; fields { body 0; } }\n"
                 "    hub    { shape cylinder; centre (0.1 0.1); radius 0.015; phase wall; mode fill; fields { body 1; } }\n"
                 "    blade1 { shape rotatedBox; centre (0.1 0.1); size (0.17 0.01); angle 45; phase wall; mode fill; fields { body 1; } }\n"
                 "    blade2 { shape rotatedBox; centre (0.1 0.1); size (0.17 0.01); angle -45; phase wall; mode fill; fields { body 1; } }\n}\n");
        ControlDict cd;
        cd.endTime = 0.3;
        cd.writeInterval = 0.3;
        cd.writeFormat = "binary";
        cd.application = "soilWaterSph";
        cd.extra = "functions\n{\n    loads { type wallForces; writeControl runTime; writeInterval 0.05; }\n}\n";
        d->write("system/controlDict", cd.text());
        d->write("system/sphSchemes", header("sphSchemes") + "kernel WendlandC2;\nsmoothingLength 1.5;\n");
        d->write("constant/g", gravity(0, -9.81));
        d->write("constant/domain", header("domain") + "min (-0.03 -0.03);\nmax (0.23 0.23);\n");
        d->write("constant/wallMotion", header("wallMotion") + "shaft { body 1; type rotating; origin (0.1 0.1); omega 3; }\n");
        d->write("constant/soilProperties", header("soilProperties") + "skeleton elastoplastic;\n"
                 "constitutiveLaw { type DruckerPrager; E 1e5; nu 0.3; phi 30; c 0; psi 0; }\n"
                 "mobileSoil { beta 0.1; initialStress geostatic; }\n");
        requireOk(shell(d->path(), "'" SPH_BIN_DIR "/sphFill'", "log.fill"), "sphFill");
    }
    requireOk(runSoilWaterSph(serial.path(), false), "serial run");
    runDecomposed(c, 4, "soilWaterSph", "rebalance 0.1;\n");
    const ParticleSet<2> ref = soilAt(serial, "0.3"), S = soilAt(c, "0.3");
    REQUIRE(S.id == ref.id);
    CHECK(largestShift(S, ref) < 1e-9);  // measured 1.8e-12 m, with 5 rebalances
    CHECK(c.read("log.soilWaterSph").find("Rebalanced") != std::string::npos);
    // The shaft's torque and power, summed over the processes, at every record.
    const auto a = rows(serial.read("postProcessing/loads/0/loads.dat")), b = rows(c.read("postProcessing/loads/0/loads.dat"));
    REQUIRE(a.size() == b.size());
    REQUIRE(a.size() >= 6);
    Real scale = 0;
    for (const auto& r : a) for (double x : r) scale = std::max(scale, std::abs(x));
    for (std::size_t k = 0; k < a.size(); ++k) {
        REQUIRE(a[k].size() == b[k].size());
        for (std::size_t j = 0; j < a[k].size(); ++j) CHECK(std::abs(a[k][j] - b[k][j]) < 1e-6 * scale);
    }
}

TEST_CASE("parallel dry soil: a block sliding on a Coulomb floor keeps its spring-sliders across a cut", "[parallel][mpi][soil][mobile]") {
    // The slidingBlock tutorial's block (delta 20 deg) on a floor tilted by 25
    // deg, from rest; the cut runs across the block, along the floor.
    TempDir serial("par-block"), c("par-block-2");
    for (const TempDir* d : {&serial, &c}) {
        for (const char* sub : {"system", "constant"})
            fs::copy(fs::path(SPH_SOURCE_DIR) / "tutorials/soilWaterSph/slidingBlock" / sub, d->path() / sub, fs::copy_options::recursive);
        requireOk(shell(d->path(), set + "constant/soilProperties -entry mobileSoil/delta -set 20 && " + set +
                                       "constant/soilProperties -entry mobileSoil/damping -remove && " + set +
                                       "constant/g -entry value -set '(4.1459 -8.8910)' && " + set +
                                       "system/controlDict -entry endTime -set 0.04 && " + set +
                                       "system/controlDict -entry writeInterval -set 0.04 && " + set +
                                       "system/controlDict -entry writeFormat -set binary && '" SPH_BIN_DIR "/sphFill'",
                        "log.fill"),
                  "setting up the block");
    }
    requireOk(runSoilWaterSph(serial.path(), false), "serial run");
    runDecomposed(c, 2, "soilWaterSph");
    const ParticleSet<2> ref = soilAt(serial, "0.04"), S = soilAt(c, "0.04");
    REQUIRE(S.id == ref.id);
    const ParticleSet<2> start = soilAt(serial, "0");
    REQUIRE(largestShift(ref, start) > 0.1 * 0.001);  // it slides
    // Measured 3.5e-16 m. (The block's roundoff grows e-fold every 3 ms
    // from here on, in serial runs too: at 0.1 s another numbering of the
    // serial run differs by 3e-9 m, the parallel run by 1e-5 m.)
    CHECK(largestShift(S, ref) < 1e-12);
    Particles<2> all;
    readTimeFolder<2>((c / "0.04").string(), all);
    REQUIRE(all.wall.hasField("soilFrictionX"));
    Particles<2> whole;
    readTimeFolder<2>((serial / "0.04").string(), whole);
    Real fmax = 0, dfmax = 0;
    for (std::size_t k = 0; k < whole.wall.size(); ++k) {
        const auto j = std::size_t(std::find(all.wall.id.begin(), all.wall.id.end(), whole.wall.id[k]) - all.wall.id.begin());
        REQUIRE(j < all.wall.size());
        fmax = std::max(fmax, std::abs(whole.wall.extra.at("soilFrictionX")[k]));
        dfmax = std::max(dfmax, std::abs(whole.wall.field("soilFrictionX")[k] - all.wall.field("soilFrictionX")[j]));
    }
    CHECK(fmax > 0);
    CHECK(dfmax < 1e-9 * fmax);
}

TEST_CASE("parallel dry soil: a fresh start under a surcharge keeps the serial run's positions",
          "[parallel][mpi][soil][mobile]") {
    // The collapse's column loaded on its top with 2 kPa, ramped over 0.015 s:
    // its start spreads the load per column over the top rows, which the
    // processes sum over each column together.
    TempDir serial("par-surcharge");
    makeCollapse(serial, "0.1", "0.1");
    requireOk(shell(serial.path(), set + "constant/soilProperties -entry mobileSoil/surcharge -set 2000 && " + set +
                                       "constant/soilProperties -entry mobileSoil/surchargeRamp -set 0.015",
                    "log.set"),
              "the surcharge");
    requireOk(runSoilWaterSph(serial.path(), false), "serial run");
    const ParticleSet<2> ref = soilAt(serial, "0.1");
    REQUIRE(largestShift(ref, soilAt(serial, "0")) > 0.01);
    for (int n : {1, 2}) {
        DYNAMIC_SECTION(n << " subdomains") {
            TempDir c("par-surcharge-" + std::to_string(n));
            copyCase(serial, c);
            runDecomposed(c, n, "soilWaterSph");
            const ParticleSet<2> S = soilAt(c, "0.1");
            REQUIRE(S.id == ref.id);
            if (n == 1) CHECK(S.x == ref.x);
            else CHECK(largestShift(S, ref) < 1e-9);  // measured 1.2e-13 m
        }
    }
}

TEST_CASE("parallel dry soil: a restart equals the uninterrupted run byte for byte", "[parallel][mpi][soil][mobile][restart]") {
    TempDir full("par-collapse-full"), split("par-collapse-split");
    makeCollapse(full, "0.2", "0.05");
    makeCollapse(split, "0.1", "0.05");
    runDecomposed(full, 2, "soilWaterSph", "rebalance 0.01;\n");
    decomposeInto(split, 2, "rebalance 0.01;\n");
    requireOk(shell(split.path(), "'" SPH_BIN_DIR "/decomposeCase'", "log.decomposeCase"), "decomposeCase");
    requireOk(mpirun(split.path(), 2, "log.first", "soilWaterSph"), "first part");
    requireOk(shell(split.path(), set + "system/controlDict -entry endTime -set 0.2", "log.set"), "endTime");
    const RunResult second = mpirun(split.path(), 2, "log.second", "soilWaterSph");
    requireOk(second, "restart");
    CHECK_THAT(second.output, Catch::Matchers::Contains("(restart)"));
    CHECK(full.read("log.soilWaterSph").find("Rebalanced") != std::string::npos);
    for (const char* t : {"0.15", "0.2"})
        for (int q = 0; q < 2; ++q)
            for (const char* f : {"solid", "wall", "decomposition"}) {
                const std::string rel = "processor" + std::to_string(q) + "/" + t + "/" + f;
                INFO(rel);
                CHECK(split.read(rel) == full.read(rel));
            }
}
#endif
