// decomposeCase: splits a case's start time folder into processorN/ folders
// by system/decomposeParDict (OpenFOAM's decomposePar), for liquidSph -parallel.
#include "sph/app/Arguments.hpp"
#include "sph/dictionary/Dictionary.hpp"
#include "sph/io/ParticleFile.hpp"
#include "sph/kernels/KernelList.hpp"
#include "sph/parallel/Decomposition.hpp"
#include "sph/solver/CaseRunner.hpp"
#include "sph/solver/Schemes.hpp"
#include "sph/time/TimeControl.hpp"

#include <filesystem>
#include <iomanip>
#include <iostream>

namespace fs = std::filesystem;
namespace po = boost::program_options;

namespace {

std::vector<fs::path> processorFolders(const fs::path& caseDir) {
    std::vector<fs::path> out;
    for (const auto& e : fs::directory_iterator(caseDir))
        if (e.is_directory() && e.path().filename().string().rfind("processor", 0) == 0) out.push_back(e.path());
    return out;
}

template <int D>
int decompose(const std::string& caseDir, const std::string& timeName, bool binary) {
    using namespace sph;
    const DecomposeParDict dpd = DecomposeParDict::read(caseDir);
    Particles<D> p;
    const std::string from = caseDir + "/" + timeName;
    const Real dp = readTimeFolder<D>(from, p);
    const Schemes s = Schemes::read(Dictionary::fromFile(caseDir + "/system/sphSchemes"), Kernels::names());
    const Box<D> box = readDomain<D>(caseDir, p, s.hCoeff * dp);
    // The liquid decides the cuts, as in the solver (the liquid is the work).
    const auto& pts = p.liquid.empty() ? (p.solid.empty() ? p.wall.x : p.solid.x) : p.liquid.x;
    const Decomposition<D> dec(pts, dpd.subdomains, box);

    std::cout << "Decomposing " << caseDir << "/" << timeName << " into " << dpd.subdomains << " subdomains (" << dpd.method
              << ")\n\n    subdomain      liquid       solid        wall   box\n";
    for (int q = 0; q < dec.parts(); ++q) {
        const std::string dir = caseDir + "/processor" + std::to_string(q) + "/" + timeName;
        fs::create_directories(dir);
        std::cout << "    " << std::setw(9) << q;
        for (Phase ph : allPhases) {
            const auto& all = p[ph];
            std::vector<std::uint32_t> mine;
            for (std::size_t k = 0; k < all.size(); ++k)
                if (dec.owner(all.x[k]) == q) mine.push_back(std::uint32_t(k));
            std::cout << std::setw(12) << (all.empty() ? std::string("-") : std::to_string(mine.size()));
            if (all.empty()) continue;
            ParticleSet<D> part = all;
            part.permute(mine);
            part.resize(mine.size());
            writeParticleFile<D>(dir + "/" + phaseName(ph), part, dp, binary);
        }
        if (fs::exists(from + "/time")) fs::copy_file(from + "/time", dir + "/time");
        std::cout << "   (" << dec.box(q).lo.transpose() << ") - (" << dec.box(q).hi.transpose() << ")\n";
    }
    std::cout << "\nRun: mpirun -np " << dec.parts() << " <solver> -parallel -case " << caseDir << "\n";
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    return sph::guardedMain([&] {
        bool force = false;
        std::string time;
        po::options_description extra("decomposeCase");
        extra.add_options()
            ("time", po::value<std::string>(&time), "the time folder to decompose (default: the one the solver would start from)")
            ("force", po::bool_switch(&force), "remove existing processor folders first");
        const auto args = sph::parseArguments(argc, argv,
            "Splits a case's time folder into processor0 ... processorN-1 by recursive coordinate bisection of its\n"
            "liquid (system/decomposeParDict: numberOfSubdomains N; method rcb;). Each particle goes to the\n"
            "subdomain whose box holds it; the solvers read system/ and constant/ from the case itself.", extra);
        if (!args) return 0;
        const std::string caseDir = args->caseDir;
        const auto existing = processorFolders(caseDir);
        if (!existing.empty()) {
            if (!force)
                throw sph::InputError("the case is already decomposed (" + existing.front().filename().string() +
                                      " exists): remove the processor folders or give -force", caseDir, 0);
            for (const auto& d : existing) fs::remove_all(d);
        }
        const sph::Dictionary controlDict = sph::Dictionary::fromFile(caseDir + "/system/controlDict");
        const sph::TimeControl tc = sph::TimeControl::read(controlDict);
        std::string start;
        const int dim = sph::caseDimension(caseDir, tc, start);
        if (!time.empty()) {
            if (!fs::is_directory(caseDir + "/" + time))
                throw sph::InputError("-time " + time + ": no such time folder", caseDir, 0);
            start = time;
        }
        return dim == 2 ? decompose<2>(caseDir, start, tc.binary) : decompose<3>(caseDir, start, tc.binary);
    });
}
