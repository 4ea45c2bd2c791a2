// darcy: beta = n g/K, the linear seepage drag of Darcy's law (the default).
#include "sph/dictionary/Dictionary.hpp"
#include "sph/soil/DragLaw.hpp"

namespace sph {

namespace {

class Darcy final : public DragLawOf<Darcy> {
public:
    // Forchheimer's coefficients may stay in the file when the type is switched to darcy.
    explicit Darcy(const Dictionary& d) { d.checkKeys({"type", "b", "grainDiameter"}); }
    Real factorOf(Real, Real, Real, Real) const { return 1; }
    bool linear() const override { return true; }
    std::string describe() const override { return "Darcy"; }
};

const DragLawSelection::Add<Darcy> registered("darcy");

}  // namespace

}  // namespace sph
