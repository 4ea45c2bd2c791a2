// liquidCentroid: the liquid's mass and centre of mass over time, a custom
// function object:
//     centroid { type liquidCentroid; writeControl runTime; writeInterval 0.05; }
// Columns: time[s] liquidMass[kg(/m in 2D)] x[m] y[m] (z[m]).
#include "sph/functionObjects/FunctionObjectFactory.hpp"
#include "sph/functionObjects/types/DatFormat.hpp"
#include "sph/functionObjects/types/FunctionObjectInput.hpp"

namespace example {

template <int D>
class LiquidCentroid final : public sph::FunctionObject<D> {
public:
    LiquidCentroid(const std::string& name, const sph::Dictionary& d, const std::string& caseDir, const std::string& start)
        : sph::FunctionObject<D>(name, checked(d), caseDir, start) {}

    void execute(const sph::SampleContext<D>& ctx, double t) override {
        const auto& L = ctx.particles.liquid;
        double mass = 0;
        sph::Vec<D> moment = sph::Vec<D>::Zero();
        for (std::size_t i = 0; i < L.size(); ++i) {
            mass += L.m[i];
            moment += L.m[i] * L.x[i];
        }
        std::ofstream& out = this->output(std::string("# liquidCentroid '") + this->name_ + "'\n# time[s] liquidMass[kg" +
                                          (D == 2 ? "/m" : "") + "] x[m] y[m]" + (D == 3 ? " z[m]" : ""));
        out << sph::fo::Num{t} << ' ' << sph::fo::Num{mass};
        for (int k = 0; k < D; ++k) out << ' ' << sph::fo::Num{mass > 0 ? moment[k] / mass : sph::fo::noValue};
        out << '\n' << std::flush;
    }

private:
    static const sph::Dictionary& checked(const sph::Dictionary& d) {
        sph::fo::checkFunctionKeys(d, {});  // only the keywords every function object has
        return d;
    }
};

namespace {
const bool registered = sph::addFunctionObject<LiquidCentroid>("liquidCentroid");
}  // namespace

}  // namespace example
