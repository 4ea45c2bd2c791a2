// A plugin library for the loader's tests: one function object and one
// permeability law, registered on load.
#include "sph/dictionary/Dictionary.hpp"
#include "sph/functionObjects/FunctionObjectFactory.hpp"
#include "sph/soil/PermeabilityLaw.hpp"

namespace {

template <int D>
class TestCount final : public sph::FunctionObject<D> {
public:
    TestCount(const std::string& name, const sph::Dictionary& d, const std::string& caseDir, const std::string& start)
        : sph::FunctionObject<D>(name, d, caseDir, start) {}
    void execute(const sph::SampleContext<D>& ctx, double t) override {
        this->output("# time liquidParticles") << t << ' ' << ctx.particles.liquid.size() << '\n';
    }
};
const bool countRegistered = sph::addFunctionObject<TestCount>("testCount");

class TestHalf final : public sph::PermeabilityLawOf<TestHalf> {
public:
    explicit TestHalf(const sph::Dictionary& d) { d.checkKeys({"type"}); }
    sph::Real relativeOf(sph::Real) const { return 0.5; }
    std::string describe() const override { return "half"; }
};
const sph::PermeabilityLawSelection::Add<TestHalf> halfRegistered("testHalf");

}  // namespace
