// none: no suction; the water in the soil feels only its EOS pressure.
#include "sph/dictionary/Dictionary.hpp"
#include "sph/soil/SuctionLaw.hpp"

namespace sph {

namespace {

class NoSuction final : public SuctionLawOf<NoSuction> {
public:
    // A law's coefficients may stay in the file when the type is switched to none.
    explicit NoSuction(const Dictionary& d) { d.checkKeys({"type", "C", "D10"}); }
    Real suctionOf(Real, Real, Real) const { return 0; }
    bool acts() const override { return false; }
    std::string describe() const override { return "none"; }
};

const SuctionLawSelection::Add<NoSuction> registered("none");

}  // namespace

}  // namespace sph
