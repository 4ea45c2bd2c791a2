#include "sph/kernels/KernelList.hpp"
#include "sph/soil/NewSoilModels.hpp"
#include "sph/soil/SoilWaterModel.hpp"

namespace sph {

template <int D>
std::unique_ptr<StepModel<D>> newSoilWaterModel(const Schemes& s, const LiquidProperties& lp, const SoilProperties& sp, const Vec<D>& g,
                                                const Box<D>& box, Real dp, soil::PressureForm form, Real maxCo,
                                                std::optional<Real> parallelRebalance) {
    std::unique_ptr<StepModel<D>> model;
    withKernel<D>(s.kernel, s.hCoeff * dp, [&](auto kernel) {
        auto m = std::make_unique<SoilWaterModel<D, decltype(kernel)>>(s, lp, sp, g, box, dp, form);
        m->setMaxCo(maxCo);
        if (parallelRebalance) m->runInParallel(*parallelRebalance);
        model = std::move(m);
    });
    return model;
}

template std::unique_ptr<StepModel<2>> newSoilWaterModel<2>(const Schemes&, const LiquidProperties&, const SoilProperties&, const Vec<2>&,
                                                            const Box<2>&, Real, soil::PressureForm, Real, std::optional<Real>);
template std::unique_ptr<StepModel<3>> newSoilWaterModel<3>(const Schemes&, const LiquidProperties&, const SoilProperties&, const Vec<3>&,
                                                            const Box<3>&, Real, soil::PressureForm, Real, std::optional<Real>);

}  // namespace sph
