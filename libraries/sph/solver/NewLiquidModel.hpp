#pragma once
// The liquid model for the kernel a case names, built in its own translation
// unit (NewLiquidModel.cpp) so that liquidSph and soilWaterSph share one
// instantiation of its loops instead of compiling them twice.
#include "sph/liquid/LiquidProperties.hpp"
#include "sph/solver/Schemes.hpp"
#include "sph/solver/StepModel.hpp"
#include "sph/walls/WallBodies.hpp"

#include <memory>
#include <optional>

namespace sph {

// parallelRebalance: run on the processes of an MPI run, with this rebalance threshold.
template <int D>
std::unique_ptr<StepModel<D>> newLiquidModel(const Schemes& s, const LiquidProperties& lp, const Vec<D>& g, const Box<D>& box,
                                             Real dp, WallBodies<D> bodies, Real maxCo,
                                             std::optional<Real> parallelRebalance = std::nullopt);

}  // namespace sph
