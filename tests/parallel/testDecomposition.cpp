// Recursive coordinate bisection: balanced parts, boxes that tile the domain,
// periodic axes never cut, and the saved cuts read back to the same owners.
#include "sph/dictionary/InputError.hpp"
#include "sph/parallel/Decomposition.hpp"
#include "sph/parallel/ParticleBuffer.hpp"

#include "../support/ScratchDir.hpp"

#include <catch2/catch.hpp>

#include <fstream>
#include <random>

using namespace sph;
using Catch::Matchers::Contains;

namespace {

std::vector<Vec<2>> lattice(int nx, int ny, Real dp) {
    std::vector<Vec<2>> x;
    for (int i = 0; i < nx; ++i)
        for (int j = 0; j < ny; ++j) x.emplace_back((i + 0.5) * dp, (j + 0.5) * dp);
    return x;
}

}  // namespace

TEST_CASE("recursive bisection balances the particles and tiles the domain", "[parallel]") {
    Box<2> domain;
    domain.lo = Vec<2>(-0.1, -0.1);
    domain.hi = Vec<2>(1.1, 0.6);
    const auto pts = lattice(50, 25, 0.02);  // 1 x 0.5 m of particles
    for (int parts : {1, 2, 3, 4, 7, 16}) {
        INFO(parts << " subdomains");
        const Decomposition<2> dec(pts, parts, domain);
        REQUIRE(dec.parts() == parts);
        std::vector<int> count(parts, 0);
        for (const auto& x : pts) {
            const int q = dec.owner(x);
            REQUIRE(q >= 0);
            REQUIRE(q < parts);
            ++count[q];
            // The owner's box holds the point.
            CHECK(dec.distance(q, x) == 0);
        }
        const double mean = double(pts.size()) / parts;
        for (int c : count) CHECK(std::abs(c - mean) <= 0.1 * mean + 25);  // within a lattice column of the mean
        double area = 0;
        for (int q = 0; q < parts; ++q) area += (dec.box(q).hi - dec.box(q).lo).prod();
        CHECK(area == Approx((domain.hi - domain.lo).prod()).epsilon(1e-12));
        // Neighbourhood is symmetric.
        for (int q = 0; q < parts; ++q)
            for (int r : dec.neighbours(q, 0.07)) {
                const auto back = dec.neighbours(r, 0.07);
                CHECK(std::find(back.begin(), back.end(), q) != back.end());
            }
    }
}

TEST_CASE("recursive bisection never cuts a periodic axis", "[parallel]") {
    Box<2> domain;
    domain.lo = Vec<2>(0, 0);
    domain.hi = Vec<2>(4, 1);  // x is the long axis, but periodic
    domain.periodic = {true, false};
    const auto pts = lattice(100, 25, 0.04);
    const Decomposition<2> dec(pts, 4, domain);
    for (int q = 0; q < 4; ++q) {
        CHECK(dec.box(q).lo.x() == 0);
        CHECK(dec.box(q).hi.x() == 4);
    }
    domain.periodic = {true, true};
    CHECK_THROWS_WITH(Decomposition<2>(pts, 2, domain), Contains("every axis of the domain is periodic"));
}

TEST_CASE("saved cuts read back to the same decomposition", "[parallel]") {
    Box<3> domain;
    domain.lo = Vec<3>(0, 0, 0);
    domain.hi = Vec<3>(1, 2, 3);
    std::mt19937 gen(4);
    std::uniform_real_distribution<Real> u(0, 1);
    std::vector<Vec<3>> pts;
    for (int k = 0; k < 2000; ++k) pts.emplace_back(u(gen), 2 * u(gen), 3 * u(gen));
    const Decomposition<3> dec(pts, 6, domain);
    sph::testsupport::TempDir dir("decomposition");
    const std::string f = dir.str() + "/decomposition";
    std::ofstream(f) << dec.write();
    const auto back = Decomposition<3>::read(f, domain);
    REQUIRE(back.parts() == 6);
    for (const auto& x : pts) CHECK(back.owner(x) == dec.owner(x));
    for (int q = 0; q < 6; ++q) CHECK((back.box(q).lo - dec.box(q).lo).norm() == 0);
    std::ofstream(f) << "subdomains 6;\nnodes ((0 0.5 1 2 -1) (-1 0 -1 -1 0));\n";
    CHECK_THROWS_WITH(Decomposition<3>::read(f, domain), Contains("nodes"));
}

TEST_CASE("decomposeParDict: defaults and refusals name the entry", "[parallel][input]") {
    sph::testsupport::TempDir dir("decomposeParDict");
    CHECK_THROWS_WITH(DecomposeParDict::read(dir.str()), Contains("system/decomposeParDict"));
    std::filesystem::create_directories(dir.str() + "/system");
    const std::string f = dir.str() + "/system/decomposeParDict";
    std::ofstream(f) << "numberOfSubdomains 4;\n";
    const auto d = DecomposeParDict::read(dir.str());
    CHECK(d.subdomains == 4);
    CHECK(d.method == "rcb");
    CHECK(d.rebalance == 0.2);
    std::ofstream(f) << "numberOfSubdomains 2.5;\n";
    CHECK_THROWS_WITH(DecomposeParDict::read(dir.str()), Contains("numberOfSubdomains") && Contains("whole number"));
    std::ofstream(f) << "numberOfSubdomains 2;\nmethod metis;\n";
    CHECK_THROWS_WITH(DecomposeParDict::read(dir.str()), Contains("metis") && Contains("rcb"));
    std::ofstream(f) << "numberOfSubdomains 2;\nrebalance -1;\n";
    CHECK_THROWS_WITH(DecomposeParDict::read(dir.str()), Contains("rebalance"));
}

TEST_CASE("particle buffers carry every field, extra fields included", "[parallel]") {
    ParticleSet<2> s(Phase::liquid);
    s.resize(3);
    auto& agent = s.addField("agent");
    for (int k = 0; k < 3; ++k) {
        s.id[k] = 10 + k;
        s.x[k] = Vec<2>(k, -k);
        s.v[k] = Vec<2>(0.5 * k, 1);
        s.rho[k] = 1000 + k;
        s.m[k] = 0.1;
        s.p[k] = 7 * k;
        agent[k] = k == 1;
    }
    const ParticleSet<2> t = unpackParticles<2>(packParticles(s, {2, 1}), Phase::liquid);
    REQUIRE(t.size() == 2);
    CHECK(t.id[0] == 12);
    CHECK(t.x[1] == Vec<2>(1, -1));
    CHECK(t.p[0] == 14);
    CHECK(t.extra.at("agent")[1] == 1);
    const ParticleSet<2> g = unpackParticles<2>(packParticles(s, {0}, {"position", "density"}), Phase::liquid);
    REQUIRE(g.size() == 1);
    CHECK(g.rho[0] == 1000);
    CHECK(g.v[0] == Vec<2>::Zero());  // left out: zero
}
