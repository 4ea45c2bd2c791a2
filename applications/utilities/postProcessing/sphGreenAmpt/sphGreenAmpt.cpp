// sphGreenAmpt: the Green-Ampt reference for a water column ponded on dry soil
// in a vertical tube (falling ponding depth), to compare the SPH absorption run
// against theory. Reads system/greenAmptDict, writes
// postProcessing/greenAmpt/greenAmpt.dat (overwritten on each run):
//     time  frontDepth z  pondingDepth H  upperEnd y0 + H  lowerEnd y0 - z
// with H = H0 - deltaTheta z and the closed form (sph/soil/GreenAmpt.hpp)
//     t(z) = (deltaTheta/K) [z/b - (a/b^2) ln(1 + b z/a)],  a = H0 + hf,  b = 1 - deltaTheta.
// The table stops when the pond is absorbed (z = H0/deltaTheta, H = 0): past
// that the surface is not ponded and the solution does not apply.
#include "sph/app/Arguments.hpp"
#include "sph/dictionary/Dictionary.hpp"
#include "sph/dictionary/InputError.hpp"
#include "sph/functionObjects/types/DatFormat.hpp"
#include "sph/soil/GreenAmpt.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <vector>

namespace fs = std::filesystem;
namespace po = boost::program_options;

namespace sph {

namespace {

using fo::numText;

constexpr double maxRows = 1e7;

struct Settings {
    GreenAmptInput in;
    double endTime = 0, writeInterval = 0;
};

Settings readSettings(const Dictionary& d) {
    d.checkKeys({"hydraulicConductivity", "deltaTheta", "pondingDepth", "wettingFrontHead", "soilSurface", "endTime",
                 "writeInterval"});
    Settings s;
    s.in.K = d.getPositive("hydraulicConductivity");
    s.in.deltaTheta = d.get<double>("deltaTheta");
    if (!(s.in.deltaTheta > 0 && s.in.deltaTheta <= 1))
        d.fail("deltaTheta", "expected 0 < deltaTheta <= 1 (theta_s - theta_i, the water content gained across "
                             "the front), got " + d.valueText("deltaTheta"));
    s.in.pondingDepth = d.getPositive("pondingDepth");
    s.in.wettingFrontHead = d.getOrDefault<double>("wettingFrontHead", 0.0);
    if (!(s.in.wettingFrontHead >= 0))
        d.fail("wettingFrontHead", "expected the suction head at the front, >= 0 (m), got " +
                                       d.valueText("wettingFrontHead"));
    s.in.soilSurface = d.get<double>("soilSurface");
    s.endTime = d.getPositive("endTime");
    s.writeInterval = d.getPositive("writeInterval");
    if (s.endTime / s.writeInterval > maxRows)
        d.fail("writeInterval", "endTime / writeInterval = " + numText(s.endTime / s.writeInterval) +
                                    " rows, more than " + numText(maxRows) + ": give a larger writeInterval");
    return s;
}

struct Row {
    double t, z, H, upper, lower;
};

std::vector<Row> table(const GreenAmpt& ga, double endTime, double dt) {
    const double tEx = ga.pondExhaustedTime(), y0 = ga.input().soilSurface;
    const bool exhausted = tEx <= endTime;
    const double tStop = std::min(endTime, tEx);
    std::vector<Row> rows;
    auto add = [&](double t) {
        const double z = ga.depthAtTime(t), H = ga.pondingDepthAtTime(t);
        rows.push_back({t, z, H, y0 + H, y0 - z});
    };
    const long last = long(std::floor(endTime / dt + 1e-9));
    for (long k = 0; k <= last; ++k) {
        const double t = std::min(k * dt, endTime);
        // A grid time at (or within rounding of) the exhaustion time: the exhaustion row stands for it.
        if (exhausted && t >= tEx - 1e-9 * dt) break;
        add(t);
    }
    if (exhausted) add(tStop);
    return rows;
}

int run(const AppArguments& args, const std::string& dictOpt) {
    const fs::path dictPath = fs::path(dictOpt).is_relative() ? fs::path(args.caseDir) / dictOpt : fs::path(dictOpt);
    if (!fs::is_regular_file(dictPath))
        throw InputError("sphGreenAmpt: cannot open dictionary file '" + dictPath.string() +
                         "' (hydraulicConductivity, deltaTheta, pondingDepth, wettingFrontHead, soilSurface, "
                         "endTime, writeInterval)");
    const Settings s = readSettings(Dictionary::fromFile(dictPath.string()));
    const GreenAmpt ga(s.in);
    const GreenAmptInput& in = ga.input();
    const double tEx = ga.pondExhaustedTime();
    const bool exhausted = tEx <= s.endTime;
    const std::vector<Row> rows = table(ga, s.endTime, s.writeInterval);

    const std::string formula =
        ga.b() > 0 ? "t(z) = (deltaTheta/K) [z/b - (a/b^2) ln(1 + b z/a)]" : "t(z) = deltaTheta z^2 / (2 K a) (b = 0)";
    std::ostringstream inputs, ab, pond;
    inputs << "K = " << numText(in.K) << " m/s, deltaTheta = " << numText(in.deltaTheta)
           << ", H0 = " << numText(in.pondingDepth) << " m, hf = " << numText(in.wettingFrontHead)
           << " m, soilSurface = " << numText(in.soilSurface) << " m";
    ab << "a = H0 + hf = " << numText(ga.a()) << " m, b = 1 - deltaTheta = " << numText(ga.b());
    pond << "pond exhausted at t = " << numText(tEx) << " s (z = H0/deltaTheta = " << numText(ga.exhaustedDepth())
         << " m)";

    const fs::path dir = fs::path(args.caseDir) / "postProcessing" / "greenAmpt";
    const fs::path file = dir / "greenAmpt.dat";
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec || !fs::is_directory(dir)) throw InputError("sphGreenAmpt: cannot create the folder '" + dir.string() + "'");
    if (fs::exists(file) && !fs::is_regular_file(file))
        throw InputError("sphGreenAmpt: '" + file.string() + "' exists and is not a file: not replaced");
    {
        std::ofstream out(file, std::ios::trunc);
        out << "# greenAmpt: Green-Ampt ponded infiltration, falling pond H = H0 - deltaTheta z (sphGreenAmpt, "
            << dictPath.filename().string() << ")\n"
            << "# " << inputs.str() << "\n"
            << "# " << formula << ", " << ab.str() << "\n"
            << "# " << pond.str() << (exhausted ? ": the table stops there" : ", after endTime") << "\n"
            << "# time[s] frontDepth[m] pondingDepth[m] upperEnd[m] lowerEnd[m]\n";
        for (const Row& r : rows)
            out << numText(r.t) << ' ' << numText(r.z) << ' ' << numText(r.H) << ' ' << numText(r.upper) << ' '
                << numText(r.lower) << '\n';
        out.close();
        if (!out) throw InputError("sphGreenAmpt: cannot write '" + file.string() + "'");
    }

    const Row& end = rows.back();
    std::cout << "sphGreenAmpt: Green-Ampt ponded infiltration into dry soil, falling pond H = H0 - deltaTheta z\n"
              << "Dictionary  " << dictPath.string() << "\n"
              << inputs.str() << "\n"
              << ab.str() << "\n"
              << formula << "\n"
              << (exhausted ? "Pond exhausted at t = " : "Pond not exhausted by endTime: it would be at t = ")
              << numText(tEx) << " s (z = H0/deltaTheta = " << numText(ga.exhaustedDepth()) << " m)"
              << (exhausted ? "; the table stops there (the ponded solution ends with the pond)" : "") << "\n"
              << "Last row    t = " << numText(end.t) << " s: z = " << numText(end.z) << " m, H = " << numText(end.H)
              << " m\n"
              << "Wrote " << rows.size() << " rows (t = 0 .. " << numText(end.t) << " s) to " << file.string() << "\n";
    return 0;
}

}  // namespace

}  // namespace sph

int main(int argc, char** argv) {
    return sph::guardedMain([&] {
        std::string dict;
        po::options_description extra("sphGreenAmpt");
        extra.add_options()
            ("dict", po::value<std::string>(&dict)->default_value("system/greenAmptDict"),
             "read this dictionary instead (relative to the case)");
        const auto args = sph::parseArguments(argc, argv,
            "Green-Ampt reference for a water column ponded on dry soil in a vertical tube (falling pond):\n"
            "H(t) = H0 - deltaTheta z(t), dz/dt = (K/deltaTheta)(H + z + hf)/z, integrated in closed form\n"
            "t(z) = (deltaTheta/K) [z/b - (a/b^2) ln(1 + b z/a)], a = H0 + hf, b = 1 - deltaTheta.\n"
            "Reads system/greenAmptDict: hydraulicConductivity (K, m/s), deltaTheta (0 < . <= 1), pondingDepth\n"
            "(H0, m), wettingFrontHead (hf, m, default 0), soilSurface (y0, m), endTime (s), writeInterval (s).\n"
            "Writes postProcessing/greenAmpt/greenAmpt.dat (replaced each run): time, frontDepth z, pondingDepth H,\n"
            "upperEnd y0 + H, lowerEnd y0 - z, every writeInterval up to endTime; the table stops when the\n"
            "pond is absorbed (z = H0/deltaTheta), where the solution ends.", extra);
        if (!args) return 0;
        return sph::run(*args, dict);
    });
}
