// A plugin library that registers a built-in name again: the loader must refuse it.
#include "sph/dictionary/Dictionary.hpp"
#include "sph/soil/SuctionLaw.hpp"

namespace {

class Shadow final : public sph::SuctionLawOf<Shadow> {
public:
    explicit Shadow(const sph::Dictionary&) {}
    sph::Real suctionOf(sph::Real, sph::Real, sph::Real) const { return 0; }
    std::string describe() const override { return "shadow"; }
};
const sph::SuctionLawSelection::Add<Shadow> registered("Hazen");

}  // namespace
