// reconstructCase: merges the processorN/ time folders of a parallel run back
// into the case's own time folders (OpenFOAM's reconstructPar).
#include "sph/app/Arguments.hpp"
#include "sph/dictionary/Dictionary.hpp"
#include "sph/io/ParticleFile.hpp"
#include "sph/parallel/ParallelParticles.hpp"
#include "sph/solver/CaseRunner.hpp"
#include "sph/time/TimeControl.hpp"

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <set>

namespace fs = std::filesystem;
namespace po = boost::program_options;

namespace {

template <int D>
void reconstruct(const std::string& caseDir, int parts, const std::string& name, bool binary) {
    using namespace sph;
    Particles<D> all;
    Real dp = 0;
    for (int q = 0; q < parts; ++q) {
        const std::string dir = caseDir + "/processor" + std::to_string(q) + "/" + name;
        if (!fs::is_directory(dir)) throw InputError("time " + name + " is missing from processor" + std::to_string(q), dir, 0);
        Particles<D> part;
        dp = readTimeFolder<D>(dir, part);
        for (Phase ph : allPhases) all[ph].append(part[ph]);
    }
    const std::string tmp = caseDir + "/." + name + ".reconstructing";
    fs::remove_all(tmp);
    fs::create_directories(tmp);
    for (Phase ph : allPhases) {
        auto& s = all[ph];
        sortById(s);
        removePlanFields(s);
        for (std::size_t k = 1; k < s.size(); ++k)
            if (s.id[k] == s.id[k - 1])
                throw InputError(std::string("particle ") + std::to_string(s.id[k]) + " (" + phaseName(ph) + ") is in two processor folders",
                                 caseDir + "/processor*/" + name, 0);
        if (fs::exists(caseDir + "/processor0/" + name + "/" + phaseName(ph)))
            writeParticleFile<D>(tmp + "/" + phaseName(ph), s, dp, binary);
    }
    if (fs::exists(caseDir + "/processor0/" + name + "/time")) fs::copy_file(caseDir + "/processor0/" + name + "/time", tmp + "/time");
    fs::rename(tmp, caseDir + "/" + name);
    std::cout << "Reconstructed " << name << ": liquid " << all.liquid.size() << ", solid " << all.solid.size() << ", wall "
              << all.wall.size() << "\n";
}

}  // namespace

int main(int argc, char** argv) {
    return sph::guardedMain([&] {
        bool latest = false;
        std::string time;
        po::options_description extra("reconstructCase");
        extra.add_options()
            ("latestTime", po::bool_switch(&latest), "only the latest time")
            ("time", po::value<std::string>(&time), "only this time");
        const auto args = sph::parseArguments(argc, argv,
            "Merges processor0 ... processorN-1 back into the case's time folders (particles in id order). A time the\n"
            "case already holds is kept, not overwritten. The run's VTK/ series is written by the solver itself.", extra);
        if (!args) return 0;
        const std::string caseDir = args->caseDir;
        int parts = 0;
        while (fs::is_directory(caseDir + "/processor" + std::to_string(parts))) ++parts;
        if (parts == 0) throw sph::InputError("no processor0 folder: nothing to reconstruct (decomposeCase, then a -parallel run)", caseDir, 0);
        const sph::TimeControl tc = sph::TimeControl::read(sph::Dictionary::fromFile(caseDir + "/system/controlDict"));
        auto times = sph::listTimeFolders(caseDir + "/processor0");
        if (!time.empty()) {
            times.erase(std::remove_if(times.begin(), times.end(), [&](const auto& e) { return e.second != time; }), times.end());
            if (times.empty()) throw sph::InputError("-time " + time + ": processor0 has no such time", caseDir + "/processor0", 0);
        }
        if (latest && !times.empty()) times.erase(times.begin(), times.end() - 1);
        int dim = 0;
        for (const auto& [t, n] : times) {
            if (fs::exists(caseDir + "/" + n)) { std::cout << "Kept " << n << " (the case already holds it)\n"; continue; }
            if (dim == 0)
                for (sph::Phase ph : sph::allPhases) {
                    const std::string f = caseDir + "/processor0/" + n + "/" + sph::phaseName(ph);
                    if (fs::exists(f)) { dim = sph::readParticleHeader(f).dimension; break; }
                }
            if (dim == 2) reconstruct<2>(caseDir, parts, n, tc.binary);
            else reconstruct<3>(caseDir, parts, n, tc.binary);
        }
        return 0;
    });
}
