#include "sph/functionObjects/FunctionObjectFactory.hpp"

#include "sph/dictionary/Dictionary.hpp"

namespace sph {

template class RunTimeSelection<FunctionObject<2>, const std::string&, const Dictionary&, const std::string&, const std::string&>;
template class RunTimeSelection<FunctionObject<3>, const std::string&, const Dictionary&, const std::string&, const std::string&>;

std::vector<std::string> functionObjectTypes() { return FunctionObjectSelection<2>::names(); }

template <int D>
std::vector<std::unique_ptr<FunctionObject<D>>> makeFunctionObjects(const Dictionary* functions,
                                                                     const std::string& caseDir,
                                                                     const std::string& startTimeName) {
    std::vector<std::unique_ptr<FunctionObject<D>>> out;
    if (!functions) return out;
    for (const auto& name : functions->keys()) {
        const Dictionary& d = functions->subDict(name);
        const std::string type = d.getWord("type", FunctionObjectSelection<D>::names());
        out.push_back(FunctionObjectSelection<D>::make(type, name, d, caseDir, startTimeName));
    }
    return out;
}

template std::vector<std::unique_ptr<FunctionObject<2>>> makeFunctionObjects<2>(const Dictionary*, const std::string&, const std::string&);
template std::vector<std::unique_ptr<FunctionObject<3>>> makeFunctionObjects<3>(const Dictionary*, const std::string&, const std::string&);

}  // namespace sph
