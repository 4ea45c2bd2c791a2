#include "sph/soil/SoilWaterSolver.hpp"

#include "sph/app/Libraries.hpp"
#include "sph/dictionary/Dictionary.hpp"
#include "sph/dictionary/InputError.hpp"
#include "sph/kernels/KernelList.hpp"
#include "sph/solver/CaseRunner.hpp"
#include "sph/solver/NewLiquidModel.hpp"
#include "sph/soil/NewSoilModels.hpp"
#include "sph/soil/SkeletonProperties.hpp"

#include "sph/parallel/Pstream.hpp"

#include <algorithm>
#include <filesystem>
#include <limits>
#include <iostream>
#include <optional>

namespace sph {

namespace {

template <int D>
std::unique_ptr<StepModel<D>> makeSoilWaterModel(const std::string& caseDir, Real dp, const Particles<D>& p,
                                                 const TimeControl& tc) {
    const Schemes s = Schemes::read(Dictionary::fromFile(caseDir + "/system/sphSchemes"), Kernels::names());
    const Vec<D> g = readGravity<D>(Dictionary::fromFile(caseDir + "/constant/g"));
    const Box<D> box = readDomain<D>(caseDir, p, s.hCoeff * dp);
    const std::string spFile = caseDir + "/constant/soilProperties";
    std::unique_ptr<StepModel<D>> model;
    const std::optional<Real> rebalance = parallelRebalance(caseDir);
    // In parallel each process holds its part of the liquid and the soil: the choices below are the whole run's.
    const bool noSolid = Pstream::sum(double(p.solid.size())) == 0, noLiquid = Pstream::sum(double(p.liquid.size())) == 0;

    // A moving skeleton (issue 13). Dry: the soil alone, with no liquid file read.
    const SkeletonProperties sk = std::filesystem::exists(spFile) ? SkeletonProperties::read(Dictionary::fromFile(spFile)) : SkeletonProperties{};
    if (sk.mobile) {
        const Dictionary spDict = Dictionary::fromFile(spFile);
        SoilProperties::read(spDict);  // every key checked, so a misspelt one stops here too
        if (noSolid)
            throw InputError("skeleton elastoplastic moves the soil, and this case has no solid particles", spFile, spDict.lineOf("skeleton"));
    }
    if (sk.mobile && noLiquid) {
        rejectOutflowBuffer(caseDir, "the outflow buffer is an open boundary for water, and this dry soil case has no liquid; remove the entry");
        return newGranularModel<D>(s, sk, g, box, dp, WallBodies<D>::read(caseDir), tc.maxCo, rebalance);
    }
    if (sk.mobile && rebalance)
        throw InputError("soilWaterSph -parallel runs a fixed skeleton and a dry moving soil; water in a moving soil (skeleton "
                         "elastoplastic with liquid) does not run in parallel yet (the drag exchange across the cuts is not "
                         "built, issue 17): run it without -parallel", spFile, Dictionary::fromFile(spFile).lineOf("skeleton"));
    const LiquidProperties lp = LiquidProperties::read(Dictionary::fromFile(caseDir + "/constant/liquidProperties"));

    // A scene without soil pays nothing for it: the liquid model runs as is.
    const bool liquidForm = s.pressureGradient == "default" || s.pressureGradient == "symmetric";
    if (noSolid && liquidForm) {
        rejectOutflowBuffer(caseDir, "the outflow buffer is an open boundary for flow out of soil, and this case has no solid "
                                     "particles (it runs the liquid model); remove the entry");
        std::cout << "No solid particles: running the liquid model (no soil terms)\n";
        return newLiquidModel<D>(s, lp, g, box, dp, WallBodies<D>::read(caseDir), tc.maxCo, rebalance);
    }
    if (s.viscosity == Viscosity::laminarMonaghan)
        throw InputError("viscosity laminarMonaghan is a liquid scheme; the two-phase model uses laminar (Morris) or "
                         "laminarArtificial", caseDir + "/system/sphSchemes", 0);
    if (!sk.mobile && WallBodies<D>::read(caseDir).moving())
        throw InputError("a moving wall needs a moving soil: a fixed skeleton (skeleton fixed) cannot make way for it; set "
                         "'skeleton elastoplastic;' in constant/soilProperties, or run the case without solid particles",
                         caseDir + "/constant/wallMotion", 0);
    if (s.density != DensityMethod::continuity)
        throw InputError("densityMethod summation is not available with soil: the liquid's bulk density inside the soil "
                         "comes from the continuity equation; use densityMethod continuity", caseDir + "/system/sphSchemes", 0);
    const SoilProperties sp = std::filesystem::exists(spFile) ? SoilProperties::read(Dictionary::fromFile(spFile)) : SoilProperties{};
    if (!g.norm()) throw InputError("the seepage drag n g/K needs gravity: constant/g is zero", caseDir + "/constant/g", 0);
    if (sp.unsaturated.suctionActs() && s.pressureGradient != "default" && s.pressureGradient != "volume")
        throw InputError("suction needs pressureGradient volume (the dry-soil tension is its boundary condition at a wetting front); "
                         "this case has pressureGradient " + s.pressureGradient, caseDir + "/system/sphSchemes", 0);
    // Default with soil: the volume form (see SoilLoops.hpp).
    const auto form = s.pressureGradient == "symmetric" ? soil::PressureForm::symmetric
                      : s.pressureGradient == "difference" ? soil::PressureForm::difference : soil::PressureForm::volume;
    if (sk.mobile) {
        // Water in a moving soil: the liquid model on a soil that the granular model moves.
        rejectOutflowBuffer(caseDir, "the outflow buffer is not yet available with a moving soil (skeleton elastoplastic); remove the entry");
        if (!sp.porosityCorrection)
            throw InputError("a moving soil needs the porosity-corrected density (model improved): the liquid's EOS reads the "
                             "soil's moving porosity", spFile, Dictionary::fromFile(spFile).lineOf("model"));
        model = newCoupledSoilWaterModel<D>(s, lp, sp, sk, g, box, dp, form, WallBodies<D>::read(caseDir), tc.maxCo);
    } else {
        model = newSoilWaterModel<D>(s, lp, sp, g, box, dp, form, tc.maxCo, rebalance);
    }
    // Log the permeability in both units (MODEL.md §5).
    if (Pstream::any(p.solid.extra.count("conductivity") > 0)) {
        Real lo = std::numeric_limits<Real>::max(), hi = -lo;
        if (!p.solid.empty() && p.solid.extra.count("conductivity")) {
            const auto& K = p.solid.extra.at("conductivity");
            lo = *std::min_element(K.begin(), K.end());
            hi = *std::max_element(K.begin(), K.end());
        }
        lo = Pstream::min(lo);
        hi = Pstream::max(hi);
        std::cout << "Soil: hydraulic conductivity K in [" << lo << ", " << hi << "] m/s = intrinsic permeability kappa = K mu/(rho0 g) in ["
                  << lo * lp.mu / (lp.rho0 * g.norm()) << ", " << hi * lp.mu / (lp.rho0 * g.norm()) << "] m^2\n";
    }
    return model;
}

}  // namespace

int runSoilWaterSolver(const std::string& application, const AppArguments& args) {
    const Dictionary controlDict = Dictionary::fromFile(args.caseDir + "/system/controlDict");
    loadLibraries(controlDict, args.caseDir);  // first: the case may name their types
    const TimeControl tc = TimeControl::read(controlDict);
    std::string start;
    const int dim = caseDimension(args.caseDir, tc, start);
    RunOptions opt{application, args.caseDir, args.commandLine};
    if (dim == 2) return runCase<2>(opt, ModelFactory<2>(makeSoilWaterModel<2>));
    return runCase<3>(opt, ModelFactory<3>(makeSoilWaterModel<3>));
}

}  // namespace sph
