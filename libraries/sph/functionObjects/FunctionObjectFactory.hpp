#pragma once
// Name -> constructor table for function objects. A new type is one file in
// types/ and one line in FunctionObjectFactory.cpp.
#include "sph/functionObjects/FunctionObject.hpp"

#include <functional>
#include <map>

namespace sph {

template <int D>
using FunctionObjectConstructor = std::function<std::unique_ptr<FunctionObject<D>>(
    const std::string& name, const Dictionary& dict, const std::string& caseDir, const std::string& startTimeName)>;

template <int D, class T>
FunctionObjectConstructor<D> constructorOf() {
    return [](const std::string& n, const Dictionary& d, const std::string& c, const std::string& s) {
        return std::unique_ptr<FunctionObject<D>>(new T(n, d, c, s));
    };
}

}  // namespace sph
