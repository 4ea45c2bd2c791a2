// Time-folder particle files: bit-exact round trip in ascii and binary (the
// restart relies on it), header contents, and clear errors for truncated files.
#include "../solver/CaseFixture.hpp"
#include "sph/dictionary/InputError.hpp"
#include "sph/io/ParticleFile.hpp"

#include <catch2/catch.hpp>

#include <cstring>
#include <limits>

using namespace sph;
using namespace sph::test;
using Catch::Matchers::Contains;

namespace {

bool sameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// Values that a careless %g or float conversion would not round-trip.
template <int D>
ParticleSet<D> awkwardSet(std::size_t n, std::uint32_t seed) {
    std::mt19937_64 gen(seed);
    std::uniform_real_distribution<double> u(-1, 1);
    const double specials[] = {0.1, 1.0 / 3, -0.0, 1e-300, std::numeric_limits<double>::denorm_min(),
                               std::numeric_limits<double>::max(), -2.2250738585072014e-308, 123456789.123456789,
                               std::nextafter(1.0, 2.0), 6.02214076e23};
    std::size_t sp = 0;
    auto value = [&]() {
        const double r = u(gen);
        if (r > 0.8) return specials[sp++ % std::size(specials)];
        return u(gen) * std::pow(10.0, std::floor(20 * r));
    };
    ParticleSet<D> s(Phase::wall);
    s.addField("porosity");
    s.addField("saturation");
    s.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        s.id[i] = Label(i * 7919) - 50 + (i % 3 == 0 ? Label(1) << 40 : 0);
        for (int d = 0; d < D; ++d) {
            s.x[i][d] = value();
            s.v[i][d] = value();
            s.a[i][d] = value();
        }
        s.rho[i] = value();
        s.m[i] = std::abs(value()) + 1e-3;  // the reader insists on positive mass
        s.p[i] = value();
        s.field("porosity")[i] = value();
        s.field("saturation")[i] = value();
    }
    return s;
}

template <int D>
void checkRoundTrip(bool binary) {
    TempDir dir("pfile");
    ParticleSet<D> s = awkwardSet<D>(257, 42 + D);
    const double dp = 0.0033333333333333335;
    const std::string f = (dir / "wall").string();
    writeParticleFile<D>(f, s, dp, binary);

    ParticleSet<D> r;  // default phase liquid: the file decides
    const ParticleFileHeader h = readParticleFile<D>(f, r);
    CHECK(h.dimension == D);
    CHECK(h.count == s.size());
    CHECK(sameBits(h.spacing, dp));
    CHECK(h.format == (binary ? "binary" : "ascii"));
    CHECK(h.phase == Phase::wall);
    CHECK(r.phase == Phase::wall);

    const ParticleFileHeader hh = readParticleHeader(f);
    CHECK(hh.dimension == D);
    CHECK(hh.count == s.size());

    REQUIRE(r.size() == s.size());
    REQUIRE(r.hasField("porosity"));
    REQUIRE(r.hasField("saturation"));
    CHECK(r.extra.size() == 2);
    std::size_t bad = 0;
    for (std::size_t i = 0; i < s.size(); ++i) {
        bad += r.id[i] != s.id[i];
        for (int d = 0; d < D; ++d)
            bad += !sameBits(r.x[i][d], s.x[i][d]) + !sameBits(r.v[i][d], s.v[i][d]) + !sameBits(r.a[i][d], s.a[i][d]);
        bad += !sameBits(r.rho[i], s.rho[i]) + !sameBits(r.m[i], s.m[i]) + !sameBits(r.p[i], s.p[i]);
        bad += !sameBits(r.field("porosity")[i], s.field("porosity")[i]);
        bad += !sameBits(r.field("saturation")[i], s.field("saturation")[i]);
    }
    CHECK(bad == 0);

    // Writing what was read gives the same bytes.
    const std::string g = (dir / "again").string();
    writeParticleFile<D>(g, r, dp, binary);
    CHECK(readBytes(f) == readBytes(g));
}

std::string writeSample(const TempDir& dir, const std::string& name, bool binary) {
    ParticleSet<2> s = awkwardSet<2>(40, 7);
    s.phase = Phase::liquid;
    const std::string f = (dir / name).string();
    writeParticleFile<2>(f, s, 0.01, binary);
    return f;
}

void expectInputErrorNaming(const std::string& f) {
    ParticleSet<2> r;
    try {
        readParticleFile<2>(f, r);
        FAIL("reading the truncated file '" << f << "' did not throw");
    } catch (const InputError& e) {
        CHECK(e.file() == f);
        CHECK_THAT(std::string(e.what()), Contains(f));
    }
}

}  // namespace

TEST_CASE("particle file: bit-exact round trip", "[io]") {
    SECTION("2D ascii") { checkRoundTrip<2>(false); }
    SECTION("2D binary") { checkRoundTrip<2>(true); }
    SECTION("3D ascii") { checkRoundTrip<3>(false); }
    SECTION("3D binary") { checkRoundTrip<3>(true); }
}

TEST_CASE("particle file: ascii layout", "[io]") {
    TempDir dir("playout");
    ParticleSet<2> s(Phase::liquid);
    addParticle(s, 3, Vec<2>(0.1, 0.2), 1000, 0.1, 0);
    const std::string f = (dir / "liquid").string();
    writeParticleFile<2>(f, s, 0.01, false);
    const std::string text = readBytes(f);
    CHECK_THAT(text, Contains("object      liquid;"));
    CHECK_THAT(text, Contains("dimension   2;"));
    CHECK_THAT(text, Contains("count       1;"));
    CHECK_THAT(text, Contains("fields      ( id:label position:vector velocity:vector acceleration:vector density:scalar "
                              "mass:scalar pressure:scalar );\ndata\n"));
    // %.17g: 0.1 is written with all the digits that make it exact.
    CHECK_THAT(text, Contains("\n3 0.10000000000000001 0.20000000000000001 0 0 0 0 1000 0.10000000000000001 0\n"));
}

TEST_CASE("particle file: truncated files give an InputError naming the file", "[io]") {
    TempDir dir("ptrunc");
    for (bool binary : {false, true}) {
        DYNAMIC_SECTION((binary ? "binary" : "ascii")) {
            const std::string name = binary ? "liquid.bin" : "liquid.txt";
            const std::string full = readBytes(writeSample(dir, name, binary));
            const std::size_t data = full.find("\ndata\n") + 6;
            REQUIRE(data > 6);
            // Inside the header, right after "data", and at several points of the payload.
            std::vector<std::size_t> cuts{data / 2, data - 3, data, data + 1};
            for (double frac : {0.1, 0.37, 0.5, 0.9}) cuts.push_back(data + std::size_t(frac * double(full.size() - data)));
            cuts.push_back(full.size() - (binary ? 1 : 0));  // binary: one byte short
            if (!binary) {
                // ascii: cut just before the last row starts
                cuts.push_back(full.rfind('\n', full.size() - 2) + 1);
            }
            for (std::size_t cut : cuts) {
                if (cut >= full.size()) continue;
                INFO("truncated to " << cut << " of " << full.size() << " bytes (data starts at " << data << ")");
                const std::string f = (dir / ("cut_" + std::to_string(cut) + name)).string();
                writeText(f, full.substr(0, cut));
                expectInputErrorNaming(f);
            }
        }
    }
}

TEST_CASE("particle file: missing file and wrong dimension", "[io]") {
    TempDir dir("pother");
    ParticleSet<2> r;
    const std::string missing = (dir / "nothere").string();
    CHECK_THROWS_AS(readParticleFile<2>(missing, r), InputError);
    try { readParticleFile<2>(missing, r); } catch (const InputError& e) { CHECK_THAT(std::string(e.what()), Contains(missing)); }

    const std::string f = writeSample(dir, "liquid", false);
    ParticleSet<3> r3;
    try {
        readParticleFile<3>(f, r3);
        FAIL("a 2D file was read as 3D");
    } catch (const InputError& e) {
        CHECK_THAT(std::string(e.what()), Contains(f));
        CHECK_THAT(std::string(e.what()), Contains("dimension"));
    }
}

TEST_CASE("particle file: an id that is not a whole 64-bit number is refused on its line", "[io]") {
    // The fuzzer's find: an id of 1.7e19 was converted to a 64-bit integer (undefined behaviour).
    for (const char* name : {"label-out-of-range.ascii", "label-not-whole.ascii"}) {
        INFO(name);
        const std::string f = std::string(SPH_FUZZ_DIR) + "/regressions/particleFile/" + name;
        ParticleSet<2> r(Phase::solid);
        try {
            readParticleFile<2>(f, r);
            FAIL("read without an error");
        } catch (const InputError& e) {
            CHECK(e.file() == f);
            CHECK(e.line() >= 13);
            CHECK_THAT(std::string(e.what()), Contains("whole number"));
        }
    }
}
