#include "sph/functionObjects/types/FreeSurfaceHeight.hpp"

#include "sph/functionObjects/FunctionObjectFactory.hpp"
#include "sph/functionObjects/types/DatFormat.hpp"
#include "sph/functionObjects/types/FunctionObjectInput.hpp"
#include "sph/functionObjects/types/LiquidCells.hpp"

#include <cmath>
#include <memory>
#include <sstream>

namespace sph::fo {

namespace {
const Dictionary& checked(const Dictionary& d) {
    checkFunctionKeys(d, {"positions", "axis", "up", "band", "minNeighbours"});
    return d;
}
}  // namespace

template <int D>
FreeSurfaceHeight<D>::FreeSurfaceHeight(const std::string& name, const Dictionary& dict, const std::string& caseDir,
                                        const std::string& startTimeName)
    : FunctionObject<D>(name, checked(dict), caseDir, startTimeName),
      positions_(dict.get<std::vector<double>>("positions")),
      axis_(dict.found("axis") ? readAxis<D>(dict, "axis") : 0),
      up_(dict.found("up") ? readAxis<D>(dict, "up") : -1),
      band_(dict.found("band") ? dict.getPositive("band") : 0),
      minNeighbours_(dict.getOrDefault<int>("minNeighbours", 0)),
      file_(dict.fileName()),
      line_(dict.line()) {
    if (positions_.empty()) dict.fail("positions", "expected at least one position");
    if (up_ == axis_) dict.fail("up", "must differ from axis");
    if (minNeighbours_ < 0) dict.fail("minNeighbours", "must be >= 0 (0 counts every particle)");
}

template <int D>
int FreeSurfaceHeight<D>::upAxis(const SampleContext<D>& ctx) const {
    const int k = upAxisOf<D>(up_, ctx.g);
    if (up_ < 0 && k == axis_)
        throw InputError("freeSurfaceHeight '" + this->name_ + "': gravity acts along the sampling axis '" +
                             axisNames<D>()[k] + "'; give 'up'", file_, line_);
    return k;
}

template <int D>
std::vector<Real> FreeSurfaceHeight<D>::heights(const SampleContext<D>& ctx) const {
    const ParticleSet<D>& liq = ctx.particles.liquid;
    const int up = upAxis(ctx);
    const Real band = band_ > 0 ? band_ : ctx.dp;
    std::vector<Real> top(positions_.size(), -HUGE_VAL);
    // Neighbour counts only for particles that would raise a height, each at most once.
    std::unique_ptr<LiquidCells<D>> cells;
    std::vector<signed char> ok;
    auto qualifies = [&](std::size_t i) {
        if (minNeighbours_ == 0) return true;
        if (!cells) { cells = std::make_unique<LiquidCells<D>>(liq, ctx.radius); ok.assign(liq.size(), -1); }
        if (ok[i] < 0) ok[i] = cells->countNeighbours(i) >= minNeighbours_;
        return ok[i] == 1;
    };
    for (std::size_t i = 0; i < liq.size(); ++i)
        for (std::size_t k = 0; k < positions_.size(); ++k)
            if (std::abs(liq.x[i][axis_] - positions_[k]) < band && liq.x[i][up] > top[k] && qualifies(i))
                top[k] = liq.x[i][up];
    for (Real& h : top) h = std::isfinite(h) ? h + ctx.dp / 2 : noValue;
    return top;
}

template <int D>
void FreeSurfaceHeight<D>::execute(const SampleContext<D>& ctx, double t) {
    const std::vector<Real> h = heights(ctx);
    std::ostringstream head;
    const char* ax = "xyz";
    head << "# freeSurfaceHeight '" << this->name_ << "': max " << ax[upAxis(ctx)]
         << " of liquid particles within the band around each " << ax[axis_]
         << " position, + dp/2; nan = no liquid\n# time[s]";
    for (Real x : positions_) head << " h(" << ax[axis_] << "=" << Num{x} << ")[m]";
    std::ofstream& out = this->output(head.str());
    out << Num{t};
    for (Real v : h) out << ' ' << Num{v};
    out << '\n' << std::flush;
}

template class FreeSurfaceHeight<2>;
template class FreeSurfaceHeight<3>;

namespace {
const bool registered = addFunctionObject<FreeSurfaceHeight>(FreeSurfaceHeight<2>::typeName);
}  // namespace

}  // namespace sph::fo
