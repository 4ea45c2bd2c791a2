#include "sph/solver/LiquidSolver.hpp"

#include "sph/app/Libraries.hpp"
#include "sph/dictionary/Dictionary.hpp"
#include "sph/dictionary/InputError.hpp"
#include "sph/kernels/KernelList.hpp"
#include "sph/solver/CaseRunner.hpp"
#include "sph/solver/NewLiquidModel.hpp"

namespace sph {

namespace {

template <int D>
std::unique_ptr<StepModel<D>> makeLiquidModel(const std::string& caseDir, Real dp, const Particles<D>& p, const TimeControl& tc) {
    const Schemes s = Schemes::read(Dictionary::fromFile(caseDir + "/system/sphSchemes"), Kernels::names());
    const LiquidProperties lp = LiquidProperties::read(Dictionary::fromFile(caseDir + "/constant/liquidProperties"));
    const Vec<D> g = readGravity<D>(Dictionary::fromFile(caseDir + "/constant/g"));
    if (!p.solid.empty())
        throw InputError("the start folder holds solid particles; liquidSph has no soil model (use soilWaterSph)", caseDir, 0);
    if (s.pressureGradient != "default" && s.pressureGradient != "symmetric")
        throw InputError("pressureGradient " + s.pressureGradient + " is a soilWaterSph scheme; liquidSph uses the momentum-conserving symmetric form",
                         caseDir + "/system/sphSchemes", 0);
    const Box<D> box = readDomain<D>(caseDir, p, s.hCoeff * dp);
    rejectOutflowBuffer(caseDir, "liquidSph has no outflow buffer (it is soilWaterSph's open boundary for flow out of soil); "
                                 "remove the entry: particles leave through the outflow face as they cross it");
    return newLiquidModel<D>(s, lp, g, box, dp, WallBodies<D>::read(caseDir), tc.maxCo, parallelRebalance(caseDir));
}

}  // namespace

int runLiquidSolver(const std::string& application, const AppArguments& args) {
    const Dictionary controlDict = Dictionary::fromFile(args.caseDir + "/system/controlDict");
    loadLibraries(controlDict, args.caseDir);  // first: the case may name their types
    const TimeControl tc = TimeControl::read(controlDict);
    std::string start;
    const int dim = caseDimension(args.caseDir, tc, start);
    RunOptions opt{application, args.caseDir, args.commandLine};
    if (dim == 2) return runCase<2>(opt, ModelFactory<2>(makeLiquidModel<2>));
    return runCase<3>(opt, ModelFactory<3>(makeLiquidModel<3>));
}

}  // namespace sph
