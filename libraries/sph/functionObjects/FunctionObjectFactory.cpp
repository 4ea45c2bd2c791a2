#include "sph/functionObjects/FunctionObjectFactory.hpp"

#include "sph/dictionary/Dictionary.hpp"
#include "sph/functionObjects/types/FreeSurfaceHeight.hpp"
#include "sph/functionObjects/types/LineSample.hpp"
#include "sph/functionObjects/types/ParticleCount.hpp"
#include "sph/functionObjects/types/Probes.hpp"
#include "sph/functionObjects/types/SurgeFront.hpp"
#include "sph/functionObjects/types/WaterContent.hpp"
#include "sph/functionObjects/types/WaterExtent.hpp"
#include "sph/functionObjects/types/WaterLevel.hpp"

namespace sph {

namespace {

template <int D>
std::map<std::string, FunctionObjectConstructor<D>> table() {
    std::map<std::string, FunctionObjectConstructor<D>> t;
    // Registered types (one line each):
    t[fo::Probes<D>::typeName] = constructorOf<D, fo::Probes<D>>();
    t[fo::LineSample<D>::typeName] = constructorOf<D, fo::LineSample<D>>();
    t[fo::SurgeFront<D>::typeName] = constructorOf<D, fo::SurgeFront<D>>();
    t[fo::FreeSurfaceHeight<D>::typeName] = constructorOf<D, fo::FreeSurfaceHeight<D>>();
    t[fo::ParticleCount<D>::typeName] = constructorOf<D, fo::ParticleCount<D>>();
    t[fo::WaterContent<D>::typeName] = constructorOf<D, fo::WaterContent<D>>();
    t[fo::WaterLevel<D>::typeName] = constructorOf<D, fo::WaterLevel<D>>();
    t[fo::WaterExtent<D>::typeName] = constructorOf<D, fo::WaterExtent<D>>();
    return t;
}

}  // namespace

std::vector<std::string> functionObjectTypes() {
    std::vector<std::string> names;
    for (const auto& [n, c] : table<2>()) names.push_back(n);
    return names;
}

template <int D>
std::vector<std::unique_ptr<FunctionObject<D>>> makeFunctionObjects(const Dictionary* functions,
                                                                     const std::string& caseDir,
                                                                     const std::string& startTimeName) {
    std::vector<std::unique_ptr<FunctionObject<D>>> out;
    if (!functions) return out;
    const auto t = table<D>();
    for (const auto& name : functions->keys()) {
        const Dictionary& d = functions->subDict(name);
        const std::string type = d.getWord("type", functionObjectTypes());
        out.push_back(t.at(type)(name, d, caseDir, startTimeName));
    }
    return out;
}

template std::vector<std::unique_ptr<FunctionObject<2>>> makeFunctionObjects<2>(const Dictionary*, const std::string&, const std::string&);
template std::vector<std::unique_ptr<FunctionObject<3>>> makeFunctionObjects<3>(const Dictionary*, const std::string&, const std::string&);

}  // namespace sph
