// constant: each soil particle keeps the hydraulicConductivity it was filled
// with, whatever its porosity does (the default).
#include "sph/dictionary/Dictionary.hpp"
#include "sph/soil/ConductivityLaw.hpp"

namespace sph {

namespace {

class Constant final : public ConductivityLaw {
public:
    explicit Constant(const Dictionary& d) { d.checkKeys({"type", "n0", "K0"}); }  // a law's pair may stay in the file
    void conductivities(const Real*, const Real* Kfill, Real* K, std::size_t count) const override {
        for (std::size_t i = 0; i < count; ++i) K[i] = Kfill[i];
    }
    std::string describe() const override { return "constant (as filled)"; }
};

const ConductivityLawSelection::Add<Constant> registered("constant");

}  // namespace

}  // namespace sph
