#include "sph/kernels/KernelList.hpp"
#include "sph/soil/CoupledSoilWaterModel.hpp"
#include "sph/soil/NewSoilModels.hpp"

namespace sph {

template <int D>
std::unique_ptr<StepModel<D>> newCoupledSoilWaterModel(const Schemes& s, const LiquidProperties& lp, const SoilProperties& sp,
                                                       const SkeletonProperties& sk, const Vec<D>& g, const Box<D>& box, Real dp,
                                                       soil::PressureForm form, WallBodies<D> bodies, Real maxCo) {
    std::unique_ptr<StepModel<D>> model;
    withKernel<D>(s.kernel, s.hCoeff * dp, [&](auto kernel) {
        using Kn = decltype(kernel);
        auto m = std::make_unique<CoupledSoilWaterModel<D, Kn>>(SoilWaterModel<D, Kn>(s, lp, sp, g, box, dp, form, true),
                                                                GranularModel<D, Kn>(s, sk, g, box, dp, std::move(bodies)));
        m->setMaxCo(maxCo);
        model = std::move(m);
    });
    return model;
}

template std::unique_ptr<StepModel<2>> newCoupledSoilWaterModel<2>(const Schemes&, const LiquidProperties&, const SoilProperties&,
                                                                   const SkeletonProperties&, const Vec<2>&, const Box<2>&, Real,
                                                                   soil::PressureForm, WallBodies<2>, Real);
template std::unique_ptr<StepModel<3>> newCoupledSoilWaterModel<3>(const Schemes&, const LiquidProperties&, const SoilProperties&,
                                                                   const SkeletonProperties&, const Vec<3>&, const Box<3>&, Real,
                                                                   soil::PressureForm, WallBodies<3>, Real);

}  // namespace sph
