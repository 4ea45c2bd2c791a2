#include "sph/kernels/KernelList.hpp"
#include "sph/soil/GranularModel.hpp"
#include "sph/soil/NewSoilModels.hpp"

namespace sph {

template <int D>
std::unique_ptr<StepModel<D>> newGranularModel(const Schemes& s, const SkeletonProperties& sk, const Vec<D>& g, const Box<D>& box,
                                               Real dp, WallBodies<D> bodies, Real maxCo, std::optional<Real> parallelRebalance) {
    std::unique_ptr<StepModel<D>> model;
    withKernel<D>(s.kernel, s.hCoeff * dp, [&](auto kernel) {
        auto m = std::make_unique<GranularModel<D, decltype(kernel)>>(s, sk, g, box, dp, std::move(bodies));
        m->setMaxCo(maxCo);
        if (parallelRebalance) m->runInParallel(*parallelRebalance);
        model = std::move(m);
    });
    return model;
}

template std::unique_ptr<StepModel<2>> newGranularModel<2>(const Schemes&, const SkeletonProperties&, const Vec<2>&, const Box<2>&, Real,
                                                           WallBodies<2>, Real, std::optional<Real>);
template std::unique_ptr<StepModel<3>> newGranularModel<3>(const Schemes&, const SkeletonProperties&, const Vec<3>&, const Box<3>&, Real,
                                                           WallBodies<3>, Real, std::optional<Real>);

}  // namespace sph
