#include "sph/seepage/SeepageSolver.hpp"

#include "sph/app/Libraries.hpp"
#include "sph/dictionary/Dictionary.hpp"
#include "sph/dictionary/InputError.hpp"
#include "sph/kernels/KernelList.hpp"
#include "sph/liquid/LiquidProperties.hpp"
#include "sph/seepage/DarcySeepageModel.hpp"
#include "sph/soil/SkeletonProperties.hpp"
#include "sph/solver/CaseRunner.hpp"
#include "sph/walls/WallBodies.hpp"

#include <filesystem>
#include <iostream>

namespace sph {

namespace {

// constant/liquidProperties: the Darcy limit reads rho0 (and mu for the log); c0 has no role.
Real readDensity(const std::string& file, Real& mu) {
    const Dictionary d = Dictionary::fromFile(file);
    d.checkKeys({"rho0", "mu", "c0", "B", "gamma", "equationOfState"});
    mu = d.found("mu") ? d.getInRange("mu", 0, 1e6) : 1e-3;
    if (d.found("c0") || d.found("B") || d.found("equationOfState"))
        std::cout << "Note: " << file << ": the speed of sound and equation of state are not used (the Darcy limit has no sound waves)\n";
    return d.getInRange("rho0", 100, 50000);
}

template <int D>
std::unique_ptr<StepModel<D>> makeSeepageModel(const std::string& caseDir, Real dp, const Particles<D>& p, const TimeControl& tc) {
    const Schemes s = Schemes::read(Dictionary::fromFile(caseDir + "/system/sphSchemes"), Kernels::names());
    const SeepageControls c = SeepageControls::readCase(caseDir);
    const Vec<D> g = readGravity<D>(Dictionary::fromFile(caseDir + "/constant/g"));
    const Box<D> box = readDomain<D>(caseDir, p, s.hCoeff * dp);
    const std::string spFile = caseDir + "/constant/soilProperties";
    if (!g.norm()) throw InputError("seepage is driven by gravity: constant/g is zero", caseDir + "/constant/g", 0);
    if (p.solid.empty())
        throw InputError("seepageSph is seepage through soil, and this case has no solid particles (a liquid alone runs with "
                         "liquidSph)", caseDir + "/system/controlDict", 0);
    if (p.liquid.empty())
        throw InputError("seepageSph moves water, and this case has no liquid particles", caseDir + "/system/controlDict", 0);
    const SoilProperties sp = std::filesystem::exists(spFile) ? SoilProperties::read(Dictionary::fromFile(spFile)) : SoilProperties{};
    if (std::filesystem::exists(spFile)) {
        const Dictionary d = Dictionary::fromFile(spFile);
        if (SkeletonProperties::read(d).mobile)
            d.fail("skeleton", "seepageSph holds the skeleton fixed; a moving soil runs with soilWaterSph");
        if (sp.unsaturated.modelsOn())
            d.fail(d.found("suction") ? "suction" : "permeability",
                   "seepageSph is saturated seepage; suction and phase permeability run with soilWaterSph");
        if (sp.nonlinearDrag()) d.fail("drag", "seepageSph is Darcy's law (drag darcy); a nonlinear drag runs with soilWaterSph");
        if (!sp.porosityCorrection) d.fail("model", "model previous is the liquid's EOS without the porosity; seepageSph has no EOS");
    }
    if (WallBodies<D>::read(caseDir).moving())
        throw InputError("seepageSph holds its walls fixed", caseDir + "/constant/wallMotion", 0);
    const bool outflow = std::any_of(box.outflow.begin(), box.outflow.end(), [](bool o) { return o; });
    if (outflow && box.outflowBuffer <= 0) {
        const Dictionary d = Dictionary::fromFile(caseDir + "/constant/domain");
        d.fail("outflow", "seepageSph holds p = 0 at an outflow face through a buffer: give outflowBuffer (a kernel support "
                          "of the pore water, e.g. 0.02 for dp 2 mm at n 0.1)");
    }
    Real mu = 0;
    const Real rho0 = readDensity(caseDir + "/constant/liquidProperties", mu);
    std::unique_ptr<StepModel<D>> model;
    withKernel<D>(s.kernel, s.hCoeff * dp, [&](auto kernel) {
        auto m = std::make_unique<DarcySeepageModel<D, decltype(kernel)>>(s, c, sp, rho0, g, box, dp);
        m->setMaxCo(tc.maxCo);
        model = std::move(m);
    });
    const auto& K = p.solid.extra.count("conductivity") ? p.solid.extra.at("conductivity") : std::vector<Real>{};
    if (!K.empty()) {
        const auto [lo, hi] = std::minmax_element(K.begin(), K.end());
        std::cout << "Soil: hydraulic conductivity K in [" << *lo << ", " << *hi << "] m/s = intrinsic permeability kappa = K mu/(rho0 g) in ["
                  << *lo * mu / (rho0 * g.norm()) << ", " << *hi * mu / (rho0 * g.norm()) << "] m^2\n";
    }
    return model;
}

}  // namespace

int runSeepageSolver(const std::string& application, const AppArguments& args) {
    const Dictionary controlDict = Dictionary::fromFile(args.caseDir + "/system/controlDict");
    loadLibraries(controlDict, args.caseDir);
    const TimeControl tc = TimeControl::read(controlDict);
    std::string start;
    const int dim = caseDimension(args.caseDir, tc, start);
    RunOptions opt{application, args.caseDir, args.commandLine};
    if (dim == 2) return runCase<2>(opt, ModelFactory<2>(makeSeepageModel<2>));
    return runCase<3>(opt, ModelFactory<3>(makeSeepageModel<3>));
}

}  // namespace sph
