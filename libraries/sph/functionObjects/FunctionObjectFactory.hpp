#pragma once
// Run-time selection of function objects: a type registers itself from its own
// file with addFunctionObject<Type>("name") (for 2D and 3D at once), built in
// or in a plugin library (controlDict's libs).
#include "sph/core/RunTimeSelection.hpp"
#include "sph/functionObjects/FunctionObject.hpp"

namespace sph {

// Constructor arguments: the entry's name, its sub-dictionary, the case folder
// and the start time folder's name.
template <int D>
using FunctionObjectSelection = RunTimeSelection<FunctionObject<D>, const std::string&, const Dictionary&,
                                                 const std::string&, const std::string&>;

extern template class RunTimeSelection<FunctionObject<2>, const std::string&, const Dictionary&, const std::string&, const std::string&>;
extern template class RunTimeSelection<FunctionObject<3>, const std::string&, const Dictionary&, const std::string&, const std::string&>;

template <template <int> class T>
bool addFunctionObject(const std::string& name) {
    typename FunctionObjectSelection<2>::template Add<T<2>> add2(name);
    typename FunctionObjectSelection<3>::template Add<T<3>> add3(name);
    return true;
}

}  // namespace sph
