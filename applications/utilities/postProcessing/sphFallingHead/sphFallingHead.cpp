// sphFallingHead: the falling-head permeability test (JIS A 1218) evaluated
// from a recorded standpipe level, exactly as in the laboratory (check C3):
//     K = (a L / (A (t2 - t1))) ln(h1 / h2),   h = level - datum.
#include "LevelRecord.hpp"

#include "sph/app/Arguments.hpp"
#include "sph/dictionary/InputError.hpp"
#include "sph/functionObjects/types/DatFormat.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>

namespace fs = std::filesystem;
namespace po = boost::program_options;

namespace sph {

namespace {

using fo::numText;

struct Options {
    std::string file, func, write;
    double L = 0, a = 1, A = 1, datum = 0;
    std::optional<double> t1, t2, h1, h2, input;
};

[[noreturn]] void fail(const std::string& msg) { throw InputError("sphFallingHead: " + msg); }

// postProcessing/<func>/<first start-time folder>/<func>.dat: the first run's record.
fs::path functionRecord(const fs::path& caseDir, const std::string& func) {
    const fs::path dir = caseDir / "postProcessing" / func;
    std::optional<std::pair<double, fs::path>> first;
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(dir, ec)) {
        const std::string name = e.path().filename().string();
        char* end = nullptr;
        const double t = std::strtod(name.c_str(), &end);
        if (!e.is_directory() || name.empty() || *end || !std::isfinite(t)) continue;
        if (!first || t < first->first) first = {t, e.path()};
    }
    if (!first) fail("-func " + func + ": no start-time folder in '" + dir.string() + "'");
    return first->second / (func + ".dat");
}

fs::path recordPath(const std::string& caseDir, const Options& o) {
    if (o.file.empty() == o.func.empty()) fail("give exactly one of -file PATH or -func NAME");
    if (!o.func.empty()) return functionRecord(caseDir, o.func);
    const fs::path f(o.file);
    return f.is_relative() ? fs::path(caseDir) / f : f;
}

// boost reads "-datum -0.05" as two options: join a negative number to its option.
std::vector<std::string> joinNegativeValues(int argc, char** argv) {
    std::vector<std::string> out;
    for (int k = 0; k < argc; ++k) {
        const std::string a = argv[k];
        char* end = nullptr;
        if (k > 1 && !out.empty() && out.back()[0] == '-' && out.back().find('=') == std::string::npos &&
            a.size() > 1 && a[0] == '-' && (std::strtod(a.c_str(), &end), *end == '\0'))
            out.back() += "=" + a;
        else
            out.push_back(a);
    }
    return out;
}

int run(const AppArguments& args, const Options& o) {
    if (!(o.L > 0)) fail("-L (sample length, m) must be given and > 0");
    if (!(o.a > 0) || !(o.A > 0)) fail("-a and -A (standpipe and sample areas) must be > 0");
    const bool byTime = o.t1 || o.t2, byHead = o.h1 || o.h2;
    if (byTime == byHead || (byTime && !(o.t1 && o.t2)) || (byHead && !(o.h1 && o.h2)))
        fail("give either -t1 T -t2 T (times) or -h1 H -h2 H (heads above the datum)");

    const LevelRecord rec = readLevelRecord(recordPath(args.caseDir, o).string());
    double t1, t2, h1, h2;
    if (byTime) {
        t1 = *o.t1;
        t2 = *o.t2;
        if (!(t2 > t1)) fail("-t2 " + numText(t2) + " must be later than -t1 " + numText(t1));
        h1 = rec.levelAt(t1) - o.datum;
        h2 = rec.levelAt(t2) - o.datum;
    } else {
        h1 = *o.h1;
        h2 = *o.h2;
        if (!(h1 > 0 && h2 > 0)) fail("heads must be > 0 (above the datum): -h1 " + numText(h1) + ", -h2 " + numText(h2));
        if (!(h1 > h2)) fail("-h1 " + numText(h1) + " must exceed -h2 " + numText(h2) + " (the head falls)");
        // Errors name the head asked for; the record's own words give the level.
        auto timeAt = [&](const char* opt, double h, double after) {
            try {
                return rec.timeAtLevel(o.datum + h, after);
            } catch (const InputError& e) {
                fail(std::string(opt) + " " + numText(h) + " m above the datum " + numText(o.datum) + " m: " + e.message());
            }
        };
        t1 = timeAt("-h1", h1, rec.t.front());
        t2 = timeAt("-h2", h2, t1);
    }
    if (!(h1 > 0) || !(h2 > 0))
        fail("non-positive head: h1 = " + numText(h1) + ", h2 = " + numText(h2) + " m above the datum " +
             numText(o.datum) + " m (is -datum the outlet level?)");
    if (!(h1 > h2))
        fail("h1 = " + numText(h1) + " <= h2 = " + numText(h2) + " m: the level does not fall between t1 = " +
             numText(t1) + " and t2 = " + numText(t2) + " s");
    if (!(t2 > t1)) fail("t2 = " + numText(t2) + " s is not after t1 = " + numText(t1) + " s");

    const double K = o.a * o.L / (o.A * (t2 - t1)) * std::log(h1 / h2);
    std::cout << "sphFallingHead: falling-head test (JIS A 1218), K = (a L / (A (t2 - t1))) ln(h1/h2)\n"
              << "Record  " << rec.file << " (" << rec.t.size() << " rows, t = " << numText(rec.t.front()) << " .. "
              << numText(rec.t.back()) << " s)\n"
              << "L = " << numText(o.L) << " m, a = " << numText(o.a) << ", A = " << numText(o.A)
              << " (a/A = " << numText(o.a / o.A) << "), datum = " << numText(o.datum) << " m\n"
              << "t1 = " << numText(t1) << " s, h1 = " << numText(h1) << " m\n"
              << "t2 = " << numText(t2) << " s, h2 = " << numText(h2) << " m\n"
              << "K = " << numText(K) << " m/s\n";
    if (o.input) {
        if (!(*o.input > 0)) fail("-input (the case's K, m/s) must be > 0");
        std::cout << "K/Kinput - 1 = " << numText(K / *o.input - 1) << " (input K = " << numText(*o.input) << " m/s)\n";
    }
    if (!o.write.empty()) {
        const fs::path w = fs::path(o.write).is_relative() ? fs::path(args.caseDir) / o.write : fs::path(o.write);
        std::ofstream out(w, std::ios::app);
        if (!out) fail("cannot open '" + w.string() + "' for -write");
        out << numText(t1) << ' ' << numText(t2) << ' ' << numText(h1) << ' ' << numText(h2) << ' ' << numText(K) << '\n';
        std::cout << "Appended t1 t2 h1 h2 K to " << w.string() << "\n";
    }
    return 0;
}

}  // namespace

}  // namespace sph

int main(int argc, char** argv) {
    return sph::guardedMain([&] {
        sph::Options o;
        double t1 = 0, t2 = 0, h1 = 0, h2 = 0, input = 0;
        po::options_description extra("sphFallingHead");
        extra.add_options()
            ("file", po::value<std::string>(&o.file), "the level record, two columns: time level (relative to the case)")
            ("func", po::value<std::string>(&o.func), "or a waterLevel function's record: postProcessing/NAME/<first start time>/NAME.dat")
            ("L", po::value<double>(&o.L), "sample length [m]")
            ("a", po::value<double>(&o.a)->default_value(1), "standpipe cross-section (only a/A counts)")
            ("A", po::value<double>(&o.A)->default_value(1), "sample cross-section")
            ("datum", po::value<double>(&o.datum)->default_value(0), "level of zero head, e.g. the outlet or tail-water level [m]")
            ("t1", po::value<double>(&t1), "start time [s] (with -t2)")
            ("t2", po::value<double>(&t2), "end time [s]")
            ("h1", po::value<double>(&h1), "or the start head above the datum [m] (with -h2): t1, t2 interpolated in the record")
            ("h2", po::value<double>(&h2), "end head [m]")
            ("input", po::value<double>(&input), "the case's K [m/s]: also print K/Kinput - 1")
            ("write", po::value<std::string>(&o.write), "append one line 't1 t2 h1 h2 K' to this file (relative to the case)");
        auto words = sph::joinNegativeValues(argc, argv);
        std::vector<char*> av;
        for (auto& w : words) av.push_back(w.data());
        const auto args = sph::parseArguments(int(av.size()), av.data(),
            "Evaluates the falling-head permeability test (JIS A 1218) from a recorded water level, as in the\n"
            "laboratory: K = (a L / (A (t2 - t1))) ln(h1/h2), h = level - datum. Give -L, the record\n"
            "(-file or -func), and -t1/-t2 or -h1/-h2. Prints K in m/s.", extra);
        if (!args) return 0;
        const auto& vm = args->vm;
        if (vm.count("t1")) o.t1 = t1;
        if (vm.count("t2")) o.t2 = t2;
        if (vm.count("h1")) o.h1 = h1;
        if (vm.count("h2")) o.h2 = h2;
        if (vm.count("input")) o.input = input;
        return sph::run(*args, o);
    });
}
