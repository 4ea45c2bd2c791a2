#include "sph/seepage/SeepageControls.hpp"

#include "sph/dictionary/Dictionary.hpp"

#include <filesystem>
#include <sstream>

namespace sph {

SeepageControls SeepageControls::read(const Dictionary& d) {
    SeepageControls c;
    d.checkKeys({"head", "freeWater"});
    if (const Dictionary* h = d.subDictPtr("head")) {
        h->checkKeys({"solver", "preconditioner", "tolerance", "maxIter"});
        h->getWordOrDefault("solver", {"PCG"}, "PCG");  // the head's matrix is symmetric positive definite
        c.preconditioner = h->getWordOrDefault("preconditioner", {"incompleteCholesky", "diagonal"}, c.preconditioner);
        if (h->found("tolerance")) c.tolerance = h->getInRange("tolerance", 1e-15, 1e-2);
        if (h->found("maxIter")) c.maxIter = int(h->getInRange("maxIter", 1, 1e7));
    }
    if (const Dictionary* f = d.subDictPtr("freeWater")) {
        f->checkKeys({"conductivityRatio", "surfaceThreshold", "constantLevel"});
        c.constantLevel = f->getOrDefault<bool>("constantLevel", false);
        if (f->found("conductivityRatio")) c.conductivityRatio = f->getInRange("conductivityRatio", 10, 1e8);
        if (f->found("surfaceThreshold")) c.surfaceThreshold = f->getInRange("surfaceThreshold", 0.3, 0.95);
    }
    return c;
}

SeepageControls SeepageControls::readCase(const std::string& caseDir) {
    const std::string f = caseDir + "/system/sphSolution";
    return std::filesystem::exists(f) ? read(Dictionary::fromFile(f)) : SeepageControls{};
}

std::string SeepageControls::summary() const {
    std::ostringstream o;
    o << "head: PCG (" << preconditioner << "), tolerance " << tolerance << ", maxIter " << maxIter
      << "; free water: conductivity x" << conductivityRatio << " the soil's largest, surface below kernel sum " << surfaceThreshold
      << (constantLevel ? ", level held (constantLevel)" : "");
    return o.str();
}

}  // namespace sph
