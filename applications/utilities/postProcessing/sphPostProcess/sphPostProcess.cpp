// sphPostProcess: runs the function objects of system/controlDict on saved
// time folders, as if each were a solver write (OpenFOAM's postProcess).
#include "sph/app/Arguments.hpp"
#include "sph/app/Libraries.hpp"
#include "sph/dictionary/Dictionary.hpp"
#include "sph/dictionary/InputError.hpp"
#include "sph/functionObjects/FunctionObject.hpp"
#include "sph/kernels/KernelList.hpp"
#include "sph/liquid/LiquidProperties.hpp"
#include "sph/solver/CaseRunner.hpp"
#include "sph/solver/Schemes.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <sstream>

namespace po = boost::program_options;

namespace sph {

namespace {

// -time: comma-separated values or ranges lo:hi, either end open (":0.3", "0.2:").
class TimeSelection {
public:
    explicit TimeSelection(const std::string& spec) {
        std::stringstream ss(spec);
        std::string part;
        while (std::getline(ss, part, ',')) {
            const auto colon = part.find(':');
            Range r;
            if (colon == std::string::npos) {
                r.lo = r.hi = number(part, spec);
            } else {
                if (part.find(':', colon + 1) != std::string::npos) bad(spec);
                const std::string lo = part.substr(0, colon), hi = part.substr(colon + 1);
                if (lo.empty() && hi.empty()) bad(spec);
                r.lo = lo.empty() ? -HUGE_VAL : number(lo, spec);
                r.hi = hi.empty() ? HUGE_VAL : number(hi, spec);
            }
            ranges_.push_back(r);
        }
        if (ranges_.empty()) bad(spec);
    }

    bool contains(double t) const {
        // Folder names are rounded (timePrecision), so an end matches within a relative 1e-9.
        const double eps = 1e-9 * std::max(1.0, std::abs(t));
        for (const auto& r : ranges_)
            if (t >= r.lo - eps && t <= r.hi + eps) return true;
        return false;
    }

private:
    struct Range { double lo, hi; };

    [[noreturn]] static void bad(const std::string& spec) {
        throw InputError("sphPostProcess: -time '" + spec +
                         "': expected a time or a range, e.g. 0.1, 0.1:0.5, :0.3, 0.2: (comma-separated for several)");
    }
    static double number(const std::string& s, const std::string& spec) {
        char* end = nullptr;
        const double v = std::strtod(s.c_str(), &end);
        if (s.empty() || *end != '\0' || !std::isfinite(v)) bad(spec);
        return v;
    }

    std::vector<Range> ranges_;
};

// The exact time a solver wrote (the folder name is rounded); the name itself for a pre-processor's 0/.
double folderTime(const std::string& folder, double nameValue) {
    const std::string f = folder + "/time";
    return std::filesystem::exists(f) ? Dictionary::fromFile(f).get<double>("value") : nameValue;
}

std::string joined(const std::vector<std::string>& words) {
    std::string s;
    for (const auto& w : words) s += (s.empty() ? "" : ", ") + w;
    return s;
}

// controlDict's functions, or only the one named by -func.
Dictionary selectFunctions(const Dictionary& controlDict, const std::string& only) {
    const Dictionary* all = controlDict.subDictPtr("functions");
    if (!all || all->keys().empty())
        throw InputError("no function objects: add a 'functions { name { type ...; } }' dictionary "
                         "(types: " + joined(functionObjectTypes()) + ")",
                         controlDict.fileName(), 0);
    Dictionary out = *all;
    if (only.empty()) return out;
    const auto keys = all->keys();
    if (std::find(keys.begin(), keys.end(), only) == keys.end())
        throw InputError("sphPostProcess: -func '" + only + "' is not in functions; available: " + joined(keys),
                         controlDict.fileName(), controlDict.lineOf("functions"));
    for (const auto& k : keys)
        if (k != only) out.remove(k);
    return out;
}

template <int D>
int postProcess(const AppArguments& args, const Dictionary& controlDict) {
    const std::string caseDir = args.caseDir;
    const std::string only = args.vm.count("func") ? args.vm["func"].as<std::string>() : "";
    const Dictionary functions = selectFunctions(controlDict, only);

    auto times = listTimeFolders(caseDir);
    if (times.empty()) throw InputError("sphPostProcess: case '" + caseDir + "' has no time folder with particles");
    if (args.vm.count("time")) {
        const TimeSelection sel(args.vm["time"].as<std::string>());
        std::vector<std::pair<double, std::string>> kept;
        for (const auto& e : times) if (sel.contains(e.first)) kept.push_back(e);
        if (kept.empty()) {
            std::string avail;
            for (const auto& e : times) avail += " " + e.second;
            throw InputError("sphPostProcess: no time folder in -time '" + args.vm["time"].as<std::string>() +
                             "'; available:" + avail);
        }
        times.swap(kept);
    }
    if (args.vm.count("latestTime")) times.erase(times.begin(), times.end() - 1);

    const Schemes schemes = Schemes::read(Dictionary::fromFile(caseDir + "/system/sphSchemes"), Kernels::names());
    const LiquidProperties lp = LiquidProperties::read(Dictionary::fromFile(caseDir + "/constant/liquidProperties"));
    const Vec<D> g = readGravity<D>(Dictionary::fromFile(caseDir + "/constant/g"));

    auto fos = makeFunctionObjects<D>(&functions, caseDir, times.front().second);
    std::cout << "Function objects:";
    for (const auto& fo : fos) std::cout << ' ' << fo->name();
    std::cout << "\n\n";

    for (const auto& [value, name] : times) {
        const std::string folder = caseDir + "/" + name;
        std::cout << "Time = " << name << "\n";
        Particles<D> p;
        const Real dp = readTimeFolder<D>(folder, p);
        const Real h = schemes.hCoeff * dp;
        SampleContext<D> ctx{p, h, 0, dp, lp.rho0, g, {}};
        withKernel<D>(schemes.kernel, h, [&](auto k) {
            ctx.radius = k.radius();
            ctx.W = [k](Real r) { return k.W(r); };
        });
        const double t = folderTime(folder, value);
        for (auto& fo : fos) fo->execute(ctx, t);
    }
    std::cout << "\nEnd\n";
    return 0;
}

int run(const AppArguments& args) {
    const Dictionary controlDict = Dictionary::fromFile(args.caseDir + "/system/controlDict");
    loadLibraries(controlDict, args.caseDir);  // first: the case may name their types
    TimeControl tc = TimeControl::read(controlDict);
    tc.startFrom = TimeControl::StartFrom::firstTime;  // any saved folder tells the dimension
    std::string first;
    return caseDimension(args.caseDir, tc, first) == 2 ? postProcess<2>(args, controlDict)
                                                       : postProcess<3>(args, controlDict);
}

}  // namespace

}  // namespace sph

int main(int argc, char** argv) {
    return sph::guardedMain([&] {
        po::options_description opts("Post-processing");
        opts.add_options()
            ("time", po::value<std::string>(), "times to process: 0.1, 0.1:0.5, :0.3, 0.2: (comma-separated for several)")
            ("latestTime", "process only the latest (selected) time folder")
            ("func", po::value<std::string>(), "run only this entry of controlDict's functions");
        const auto args = sph::parseArguments(argc, argv,
            "Runs the function objects of system/controlDict (functions { }) on every saved time folder,\n"
            "in time order, each treated as a write time. Needs system/sphSchemes, constant/g and\n"
            "constant/liquidProperties; writes postProcessing/<name>/<first time>/<name>.dat.",
            opts);
        if (!args) return 0;
        return sph::run(*args);
    });
}
