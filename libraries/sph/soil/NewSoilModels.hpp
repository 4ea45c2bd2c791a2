#pragma once
// soilWaterSph's models for the kernel a case names, each built in its own
// translation unit (NewGranularModel.cpp, NewSoilWaterModel.cpp,
// NewCoupledSoilWaterModel.cpp): in one file they were the longest compile
// of the build, and the last to finish.
#include "sph/liquid/LiquidProperties.hpp"
#include "sph/soil/SkeletonProperties.hpp"
#include "sph/soil/SoilLoops.hpp"
#include "sph/soil/SoilProperties.hpp"
#include "sph/solver/Schemes.hpp"
#include "sph/solver/StepModel.hpp"
#include "sph/walls/WallBodies.hpp"

#include <memory>
#include <optional>

namespace sph {

// A dry moving soil: the skeleton alone, no liquid.
// parallelRebalance: run on the processes of an MPI run, with this rebalance threshold.
template <int D>
std::unique_ptr<StepModel<D>> newGranularModel(const Schemes& s, const SkeletonProperties& sk, const Vec<D>& g, const Box<D>& box,
                                               Real dp, WallBodies<D> bodies, Real maxCo,
                                               std::optional<Real> parallelRebalance = std::nullopt);

// Water in a fixed soil skeleton (the paper's model).
// parallelRebalance: run on the processes of an MPI run, with this rebalance threshold.
template <int D>
std::unique_ptr<StepModel<D>> newSoilWaterModel(const Schemes& s, const LiquidProperties& lp, const SoilProperties& sp, const Vec<D>& g,
                                                const Box<D>& box, Real dp, soil::PressureForm form, Real maxCo,
                                                std::optional<Real> parallelRebalance = std::nullopt);

// Water in a moving soil: the liquid model on a soil that the granular model moves.
template <int D>
std::unique_ptr<StepModel<D>> newCoupledSoilWaterModel(const Schemes& s, const LiquidProperties& lp, const SoilProperties& sp,
                                                       const SkeletonProperties& sk, const Vec<D>& g, const Box<D>& box, Real dp,
                                                       soil::PressureForm form, WallBodies<D> bodies, Real maxCo);

}  // namespace sph
