#pragma once
// The kernels a case can select by name. A new kernel is one header and one
// entry here; solvers instantiate their loops for each entry.
#include "sph/kernels/CubicSpline.hpp"
#include "sph/kernels/WendlandC2.hpp"

#include <string>
#include <vector>

namespace sph {

template <template <int> class... Ks>
struct KernelList {
    static std::vector<std::string> names() { return {Ks<2>::typeName...}; }
};

using Kernels = KernelList<CubicSpline, WendlandC2>;

// Calls f(K<D>{h}) for the kernel named `name` (already validated against names()).
template <int D, class F, template <int> class... Ks>
bool withKernelImpl(KernelList<Ks...>, const std::string& name, Real h, F&& f) {
    return ((name == Ks<D>::typeName ? (f(Ks<D>(h)), true) : false) || ...);
}

template <int D, class F>
bool withKernel(const std::string& name, Real h, F&& f) {
    return withKernelImpl<D>(Kernels{}, name, h, std::forward<F>(f));
}

}  // namespace sph
