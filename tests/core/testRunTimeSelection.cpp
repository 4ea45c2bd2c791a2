// Run-time selection (core/RunTimeSelection.hpp): every family lists its
// built-in types, a type registered from its own file (here, this test file)
// is selectable by name with no list edited, and an unknown name lists them all.
#include "../support/ErrorOf.hpp"

#include "sph/dictionary/Dictionary.hpp"
#include "sph/functionObjects/FunctionObjectFactory.hpp"
#include "sph/geometry/Shape.hpp"
#include "sph/liquid/EquationOfState.hpp"
#include "sph/soil/ConstitutiveLaw.hpp"
#include "sph/soil/DragLaw.hpp"
#include "sph/soil/PermeabilityLaw.hpp"
#include "sph/soil/SuctionLaw.hpp"
#include "sph/soil/UnsaturatedSoil.hpp"
#include "sph/walls/WallMotion.hpp"

#include <catch2/catch.hpp>

#include <algorithm>

using namespace sph;
using Catch::Matchers::Contains;

namespace {

bool listed(const std::vector<std::string>& names, const std::string& n) {
    return std::find(names.begin(), names.end(), n) != names.end();
}

// A law that only this file knows: k_r = Theta^2 (floored).
class SquareLaw final : public PermeabilityLawOf<SquareLaw> {
public:
    explicit SquareLaw(const Dictionary& d) { d.checkKeys({"type"}); }
    Real relativeOf(Real Theta) const { return std::max(Real(1e-6), Theta * Theta); }
    std::string describe() const override { return "square"; }
};
const PermeabilityLawSelection::Add<SquareLaw> registered("testSquare");

}  // namespace

TEST_CASE("each family lists its built-in types, each once", "[core][selection]") {
    const auto fos = FunctionObjectSelection<2>::names();
    for (const char* n : {"probes", "lineSample", "surgeFront", "freeSurfaceHeight", "particleCount", "waterContent", "waterLevel", "waterExtent"})
        CHECK(listed(fos, n));
    CHECK(FunctionObjectSelection<3>::names() == fos);
    CHECK(shapeNames() == std::vector<std::string>{"box", "cylinder", "polygon", "rotatedBox", "stl"});
    CHECK(ShapeSelection<3>::names() == shapeNames());
    CHECK(listed(PermeabilityLawSelection::names(), "absolute"));
    CHECK(listed(PermeabilityLawSelection::names(), "vanGenuchtenMualem"));
    CHECK(SuctionLawSelection::names() == std::vector<std::string>{"Hazen", "none"});
    CHECK(DragLawSelection::names() == std::vector<std::string>{"darcy", "forchheimer"});
    CHECK(EquationOfStateSelection::names() == std::vector<std::string>{"linear", "tait"});
    CHECK(WallMotionSelection<2>::names() == std::vector<std::string>{"fixed", "multiMotion", "rotating", "translating"});
    CHECK(WallMotionSelection<3>::names() == WallMotionSelection<2>::names());
    CHECK(ConstitutiveLawSelection::names() == std::vector<std::string>{"DruckerPrager", "linearElastic", "muI"});
    CHECK(runTimeSelectionDuplicates().empty());
}

TEST_CASE("a type registered from its own file is selected by name", "[core][selection]") {
    const UnsaturatedSoil u = UnsaturatedSoil::read(Dictionary::fromString(
        "waterContent { thetaR 0; thetaS 0.4; }\npermeability { type testSquare; }\n", "constant/soilProperties"));
    REQUIRE(u.permeability);
    CHECK(u.reducesFlow());
    CHECK(u.permeability->relative(0.5) == Approx(0.25));
    std::vector<Real> rate{1, 1};
    const std::vector<Real> Theta{0.5, 1};
    u.permeability->divideRates(Theta.data(), rate.data(), 2);
    CHECK(rate[0] == Approx(4));
    CHECK(rate[1] == Approx(1));
    // Its own keyword check still applies.
    const InputError e = testsupport::errorOf([] {
        UnsaturatedSoil::read(Dictionary::fromString("waterContent { thetaR 0; thetaS 0.4; }\npermeability { type testSquare; psi 2; }\n", "constant/soilProperties"));
    });
    CHECK(e.line() == 2);
    CHECK_THAT(e.what(), Contains("psi"));
}

TEST_CASE("an unknown type name lists every registered one, the file and the line", "[core][selection]") {
    const InputError e = testsupport::errorOf([] {
        UnsaturatedSoil::read(Dictionary::fromString("waterContent { thetaR 0; thetaS 0.4; }\n\npermeability { type brooksCorey; }\n", "constant/soilProperties"));
    });
    CHECK(e.line() == 3);
    CHECK_THAT(e.what(), Contains("constant/soilProperties") && Contains("brooksCorey") && Contains("absolute") &&
                             Contains("vanGenuchtenMualem") && Contains("testSquare"));
}

TEST_CASE("a name registered twice is recorded and the first type kept", "[core][selection]") {
    const std::size_t before = runTimeSelectionDuplicates().size();
    PermeabilityLawSelection::add("testSquare", [](const Dictionary&) -> std::unique_ptr<PermeabilityLaw> { return nullptr; });
    REQUIRE(runTimeSelectionDuplicates().size() == before + 1);
    CHECK(runTimeSelectionDuplicates().back() == "testSquare");
    CHECK(PermeabilityLawSelection::make("testSquare", Dictionary::fromString("type testSquare;")) != nullptr);
    runTimeSelectionDuplicates().pop_back();
}
