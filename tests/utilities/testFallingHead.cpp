// Tests for sphFallingHead (JIS A 1218 falling-head evaluation) through its
// binary, on a synthetic record h = h0 exp(-K t A / (a L)) whose K is known.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>

namespace fs = std::filesystem;
using Catch::Matchers::Contains;

namespace {

constexpr double K = 5.5e-5, L = 0.1, a = 2e-4, A = 1.5e-3, h0 = 0.4, datum = -0.02;

struct Case {
    fs::path root;
    Case() {
        std::random_device rd;
        root = fs::temp_directory_path() / ("sphFallingHeadTest-" + std::to_string(rd()) + std::to_string(rd()));
        // The record as a waterLevel function writes it: level = datum + head.
        const fs::path dat = root / "postProcessing/standpipe/0/standpipe.dat";
        fs::create_directories(dat.parent_path());
        fs::create_directories(root / "postProcessing/standpipe/5");  // a restart's folder: not the first
        std::ofstream out(dat);
        out << "# waterLevel 'standpipe'\n# time[s] level[m]\n";
        char line[64];
        for (int k = 0; k <= 4000; ++k) {
            const double t = 0.05 * k;
            std::snprintf(line, sizeof line, "%.17g %.17g\n", t, datum + h0 * std::exp(-K * t * A / (a * L)));
            out << line;
        }
    }
    ~Case() {
        std::error_code ec;
        fs::remove_all(root, ec);
    }
    Case(const Case&) = delete;
    Case& operator=(const Case&) = delete;

    // Exit code; the output in `log`.
    int run(const std::string& opts, std::string& log) const {
        const std::string bin = std::string(SPH_BIN_DIR) + "/sphFallingHead";
        const fs::path out = root / "log";
        const int rc = std::system((bin + " -case " + root.string() + " " + opts + " > " + out.string() + " 2>&1").c_str());
        std::ifstream in(out);
        std::stringstream s;
        s << in.rdbuf();
        log = s.str();
        return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
    }
};

double valueAfter(const std::string& log, const std::string& key) {
    const auto at = log.find(key);
    REQUIRE(at != std::string::npos);
    return std::strtod(log.c_str() + at + key.size(), nullptr);
}

const std::string geometry = "-L 0.1 -a 2e-4 -A 1.5e-3 -datum -0.02";

}  // namespace

TEST_CASE("sphFallingHead recovers K from an exponential record", "[utilities][fallingHead][apps]") {
    REQUIRE(fs::exists(std::string(SPH_BIN_DIR) + "/sphFallingHead"));
    Case c;
    std::string log;
    SECTION("by times, from -func") {
        REQUIRE(c.run("-func standpipe " + geometry + " -t1 10 -t2 150 -input 5.5e-5 -write fh.txt", log) == 0);
        CHECK(std::abs(valueAfter(log, "\nK = ") / K - 1) < 1e-6);
        CHECK(std::abs(valueAfter(log, "K/Kinput - 1 = ")) < 1e-6);
        CHECK_THAT(log, Contains("m/s") && Contains("postProcessing/standpipe/0/standpipe.dat"));
        std::ifstream in(c.root / "fh.txt");
        double t1, t2, h1, h2, k;
        REQUIRE(in >> t1 >> t2 >> h1 >> h2 >> k);
        CHECK(t1 == 10);
        CHECK(t2 == 150);
        CHECK(h1 == Approx(h0 * std::exp(-K * 10 * A / (a * L))).epsilon(1e-9));
        CHECK(std::abs(k / K - 1) < 1e-6);
        REQUIRE(c.run("-func standpipe " + geometry + " -t1 20 -t2 100 -write fh.txt", log) == 0);
        std::ifstream again(c.root / "fh.txt");  // one line appended per run
        int lines = 0;
        for (std::string l; std::getline(again, l);) lines += !l.empty();
        CHECK(lines == 2);
    }
    SECTION("by heads, from -file") {
        REQUIRE(c.run("-file postProcessing/standpipe/0/standpipe.dat " + geometry + " -h1 0.35 -h2 0.2", log) == 0);
        CHECK(std::abs(valueAfter(log, "\nK = ") / K - 1) < 1e-6);
        const double t1 = valueAfter(log, "\nt1 = "), tau = a * L / (K * A);
        CHECK(t1 == Approx(tau * std::log(h0 / 0.35)).epsilon(1e-6));
    }
}

TEST_CASE("sphFallingHead errors are clear", "[utilities][fallingHead][apps]") {
    Case c;
    std::string log;
    CHECK(c.run("-file nothing.dat -L 0.1 -t1 0 -t2 1", log) == 1);
    CHECK_THAT(log, Contains("nothing.dat"));
    CHECK(c.run("-func nothing -L 0.1 -t1 0 -t2 1", log) == 1);
    CHECK_THAT(log, Contains("postProcessing/nothing"));
    CHECK(c.run("-func standpipe " + geometry + " -t1 10 -t2 500", log) == 1);
    CHECK_THAT(log, Contains("t = 500 s lies outside") && Contains("t = 0 .. 200 s"));
    CHECK(c.run("-func standpipe " + geometry + " -h1 0.2 -h2 0.35", log) == 1);
    CHECK_THAT(log, Contains("-h1 0.2 must exceed -h2 0.35"));
    CHECK(c.run("-func standpipe " + geometry + " -h1 0.5 -h2 0.2", log) == 1);
    CHECK_THAT(log, Contains("-h1 0.5") && Contains("outside the record"));
    CHECK(c.run("-func standpipe " + geometry + " -h1 0.3 -h2 0.01", log) == 1);
    CHECK_THAT(log, Contains("-h2 0.01") && Contains("never reached"));
    CHECK(c.run("-func standpipe " + geometry + " -h1 0.3 -h2 -0.1", log) == 1);
    CHECK_THAT(log, Contains("heads must be > 0"));
    CHECK(c.run("-func standpipe -L 0.1 -datum 0.5 -t1 10 -t2 100", log) == 1);
    CHECK_THAT(log, Contains("non-positive head"));
    CHECK(c.run("-func standpipe -L 0.1 -t1 10 -h2 0.1", log) == 1);
    CHECK_THAT(log, Contains("either -t1 T -t2 T"));
    CHECK(c.run("-func standpipe -t1 10 -t2 100", log) == 1);
    CHECK_THAT(log, Contains("-L"));
    std::ofstream(c.root / "bad.dat") << "# t h\n0 1\n1 0.5\n0.5 0.4\n";
    CHECK(c.run("-file bad.dat -L 0.1 -t1 0 -t2 1", log) == 1);
    CHECK_THAT(log, Contains("bad.dat:4") && Contains("times must increase"));
}
