// Tests for sphGreenAmpt (Green-Ampt reference for a ponded column) through its
// binary: the table it writes against sph::GreenAmpt, its stop at the pond's
// exhaustion, and one clear error for bad input.
#include "../support/ScratchDir.hpp"

#include "sph/soil/GreenAmpt.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using Catch::Matchers::Contains;
using Catch::Matchers::StartsWith;

namespace {

const std::string dict =
    "FoamFile { version 2.0; format ascii; class dictionary; object greenAmptDict; }\n"
    "hydraulicConductivity 1e-3;\n"
    "deltaTheta 0.4;\n"
    "pondingDepth 0.1;\n"
    "wettingFrontHead 0.05;\n"
    "soilSurface 0.3;\n"
    "endTime ENDTIME;\n"
    "writeInterval 5;\n";

std::string withEndTime(const std::string& t) {
    std::string d = dict;
    return d.replace(d.find("ENDTIME"), 7, t);
}

struct Case : sph::testsupport::TempDir {
    Case() : TempDir("sphGreenAmptTest") {}
    int run(std::string& log, const std::string& opts = "") const {
        const std::string bin = std::string(SPH_BIN_DIR) + "/sphGreenAmpt";
        const fs::path out = root / "log";
        const int rc = std::system((bin + " -case " + str() + " " + opts + " > " + out.string() + " 2>&1").c_str());
        std::ifstream in(out);
        std::stringstream s;
        s << in.rdbuf();
        log = s.str();
        return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
    }
    std::vector<std::vector<double>> rows() const {
        std::ifstream in(root / "postProcessing/greenAmpt/greenAmpt.dat");
        std::vector<std::vector<double>> out;
        for (std::string line; std::getline(in, line);) {
            if (line.empty() || line[0] == '#') continue;
            std::istringstream s(line);
            std::vector<double> r;
            for (double v; s >> v;) r.push_back(v);
            out.push_back(r);
        }
        return out;
    }
};

sph::GreenAmpt reference() {
    sph::GreenAmptInput in;
    in.K = 1e-3;
    in.deltaTheta = 0.4;
    in.pondingDepth = 0.1;
    in.wettingFrontHead = 0.05;
    in.soilSurface = 0.3;
    return sph::GreenAmpt(in);
}

}  // namespace

TEST_CASE("sphGreenAmpt writes the Green-Ampt table", "[utilities][greenAmpt][apps]") {
    REQUIRE(fs::exists(std::string(SPH_BIN_DIR) + "/sphGreenAmpt"));
    const sph::GreenAmpt ga = reference();
    const double tEx = ga.pondExhaustedTime();  // 51.1 s
    Case c;
    std::string log;
    SECTION("stops when the pond is absorbed") {
        c.write("system/greenAmptDict", withEndTime("100"));
        REQUIRE(c.run(log) == 0);
        CHECK_THAT(log, Contains("Pond exhausted at t = ") && Contains("the table stops there"));
        const auto rows = c.rows();
        REQUIRE(rows.size() == 12);  // 0, 5, ..., 50 and the exhaustion time
        for (std::size_t k = 0; k < rows.size(); ++k) {
            const auto& r = rows[k];
            REQUIRE(r.size() == 5);
            const double t = k + 1 < rows.size() ? 5.0 * k : tEx;
            CHECK(r[0] == t);
            CHECK(r[1] == ga.depthAtTime(t));
            CHECK(r[2] == ga.pondingDepthAtTime(t));
            CHECK(r[3] == Approx(0.3 + r[2]).epsilon(1e-15));
            CHECK(r[4] == Approx(0.3 - r[1]).epsilon(1e-15));
        }
        CHECK(rows.back()[1] == 0.25);
        CHECK(rows.back()[2] == 0);
        std::ifstream in(c.root / "postProcessing/greenAmpt/greenAmpt.dat");
        std::string head;
        std::getline(in, head);
        CHECK_THAT(head, StartsWith("# greenAmpt"));
    }
    SECTION("ends at endTime while there is water, and overwrites its own output") {
        c.write("system/greenAmptDict", withEndTime("100"));
        REQUIRE(c.run(log) == 0);
        c.write("system/greenAmptDict", withEndTime("20"));
        REQUIRE(c.run(log) == 0);
        CHECK_THAT(log, Contains("Pond not exhausted by endTime"));
        const auto rows = c.rows();
        REQUIRE(rows.size() == 5);
        CHECK(rows.back()[0] == 20);
        CHECK(rows.back()[2] > 0);
    }
}

TEST_CASE("sphGreenAmpt errors are clear", "[utilities][greenAmpt][apps]") {
    Case c;
    std::string log;
    CHECK(c.run(log) == 1);
    CHECK_THAT(log, Contains("system/greenAmptDict") && Contains("FATAL ERROR"));
    auto bad = [&](const std::string& from, const std::string& to) {
        std::string d = withEndTime("100");
        d.replace(d.find(from), from.size(), to);
        c.write("system/greenAmptDict", d);
        return c.run(log);
    };
    CHECK(bad("deltaTheta 0.4", "deltaTheta 1.2") == 1);
    CHECK_THAT(log, Contains("greenAmptDict:3") && Contains("0 < deltaTheta <= 1"));
    CHECK(bad("pondingDepth 0.1;\n", "") == 1);
    CHECK_THAT(log, Contains("'pondingDepth' is missing"));
    CHECK(bad("hydraulicConductivity 1e-3", "hydraulicConductivity -1e-3") == 1);
    CHECK_THAT(log, Contains("greenAmptDict:2") && Contains("hydraulicConductivity"));
    CHECK(bad("wettingFrontHead 0.05", "wettingFrontHead -0.05") == 1);
    CHECK_THAT(log, Contains("greenAmptDict:5") && Contains(">= 0"));
    CHECK(bad("soilSurface", "soilSurfce") == 1);
    CHECK_THAT(log, Contains("did you mean 'soilSurface'"));
    CHECK_FALSE(fs::exists(c.root / "postProcessing"));  // nothing written on bad input
    // wettingFrontHead is optional (no suction).
    CHECK(bad("wettingFrontHead 0.05;\n", "") == 0);
    CHECK_THAT(log, Contains("hf = 0 m"));
}
