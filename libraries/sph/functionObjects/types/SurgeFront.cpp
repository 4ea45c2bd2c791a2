#include "sph/functionObjects/types/SurgeFront.hpp"

#include "sph/functionObjects/FunctionObjectFactory.hpp"
#include "sph/functionObjects/types/DatFormat.hpp"
#include "sph/functionObjects/types/FunctionObjectInput.hpp"
#include "sph/functionObjects/types/LiquidCells.hpp"

#include <algorithm>
#include <numeric>

namespace sph::fo {

namespace {
const Dictionary& checked(const Dictionary& d) {
    checkFunctionKeys(d, {"direction", "origin", "minNeighbours", "phase"});
    return d;
}
}  // namespace

template <int D>
SurgeFront<D>::SurgeFront(const std::string& name, const Dictionary& dict, const std::string& caseDir,
                          const std::string& startTimeName)
    : FunctionObject<D>(name, checked(dict), caseDir, startTimeName),
      direction_(readPoint<D>(dict, "direction")),
      origin_(readPointOrDefault<D>(dict, "origin", Vec<D>::Zero())),
      minNeighbours_(dict.getOrDefault<int>("minNeighbours", 3)) {
    if (!(direction_.norm() > 0)) dict.fail("direction", "must not be the zero vector");
    direction_.normalize();
    if (minNeighbours_ < 0) dict.fail("minNeighbours", "must be >= 0 (0 counts every particle)");
    const std::string phase = dict.getOrDefault<std::string>("phase", "liquid");
    if (phase == "solid") phase_ = Phase::solid;
    else if (phase != "liquid") dict.fail("phase", "unknown phase '" + phase + "'; valid: liquid, solid");
}

template <int D>
Real SurgeFront<D>::front(const SampleContext<D>& ctx) const {
    const ParticleSet<D>& set = phase_ == Phase::solid ? ctx.particles.solid : ctx.particles.liquid;
    if (set.empty()) return noValue;
    std::vector<Real> s(set.size());
    for (std::size_t i = 0; i < set.size(); ++i) s[i] = (set.x[i] - origin_).dot(direction_);
    if (minNeighbours_ == 0) return *std::max_element(s.begin(), s.end());
    // Candidates from the front backwards: usually the first few qualify, so
    // only a handful of neighbour counts are needed after one sort.
    std::vector<std::uint32_t> order(set.size());
    std::iota(order.begin(), order.end(), 0u);
    std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) { return s[a] > s[b]; });
    const LiquidCells<D> cells(set, ctx.radius);
    for (std::uint32_t i : order)
        if (cells.countNeighbours(i) >= minNeighbours_) return s[i];
    return noValue;
}

template <int D>
void SurgeFront<D>::execute(const SampleContext<D>& ctx, double t) {
    const Real f = front(ctx);
    std::ofstream& out = this->output("# surgeFront '" + this->name_ +
                                      "': max (x - origin).direction over " + phaseName(phase_) + " particles with >= " +
                                      std::to_string(minNeighbours_) + " " + phaseName(phase_) + " neighbours\n# time[s] front[m]");
    out << Num{t} << ' ' << Num{f} << '\n' << std::flush;
}

template class SurgeFront<2>;
template class SurgeFront<3>;

namespace {
const bool registered = addFunctionObject<SurgeFront>(SurgeFront<2>::typeName);
}  // namespace

}  // namespace sph::fo
