#include "sph/functionObjects/types/WallForces.hpp"

#include "sph/dictionary/Dictionary.hpp"
#include "sph/dictionary/InputError.hpp"
#include "sph/functionObjects/FunctionObjectFactory.hpp"
#include "sph/functionObjects/types/DatFormat.hpp"
#include "sph/functionObjects/types/FunctionObjectInput.hpp"

#include <sstream>

namespace sph::fo {

namespace {
const Dictionary& checked(const Dictionary& d) {
    checkFunctionKeys(d, {});
    return d;
}
}  // namespace

template <int D>
WallForces<D>::WallForces(const std::string& name, const Dictionary& dict, const std::string& caseDir,
                          const std::string& startTimeName)
    : FunctionObject<D>(name, checked(dict), caseDir, startTimeName), where_(dict.fileName()) {}

template <int D>
void WallForces<D>::execute(const SampleContext<D>& ctx, double t) {
    if (!ctx.wallLoads)
        throw InputError("function '" + this->name_ + "' (wallForces) needs the solver's pair forces: it runs during a "
                         "solve, not in post-processing", where_, 0);
    const auto loads = ctx.wallLoads();
    if (loads.empty() && !ctx.particles.wall.empty())
        throw InputError("function '" + this->name_ + "' (wallForces): this solver gives no wall loads (the two-phase "
                         "model with soil has none yet, issue 13)", where_, 0);
    if (bodies_.empty()) {
        std::ostringstream h;
        h << "# wallForces '" << this->name_ << "'" << (D == 2 ? " (2D: per metre of depth)" : "")
          << "; torque about each body's pivot, power = F.v + T.omega taken by the liquid\n# time[s]";
        for (const auto& l : loads) {
            bodies_.push_back(l.name);
            const std::string& b = l.name;
            h << ' ' << b << "_Fx[N] " << b << "_Fy[N]" << (D == 3 ? " " + b + "_Fz[N]" : "");
            if (D == 2) h << ' ' << b << "_Tz[N.m]";
            else h << ' ' << b << "_Tx[N.m] " << b << "_Ty[N.m] " << b << "_Tz[N.m]";
            h << ' ' << b << "_power[W]";
        }
        this->output(h.str());
    }
    std::ofstream& out = this->output("");
    out << Num{t};
    for (const auto& name : bodies_) {
        const BodyLoad<D>* l = nullptr;
        for (const auto& x : loads) if (x.name == name) l = &x;
        for (int k = 0; k < D; ++k) out << ' ' << Num{l ? double(l->force[k]) : 0.0};
        for (int k = (D == 2 ? 2 : 0); k < 3; ++k) out << ' ' << Num{l ? double(l->torque[k]) : 0.0};
        out << ' ' << Num{l ? double(l->power) : 0.0};
    }
    out << '\n' << std::flush;
}

template class WallForces<2>;
template class WallForces<3>;

namespace {
const bool registered = addFunctionObject<WallForces>(WallForces<2>::typeName);
}  // namespace

}  // namespace sph::fo
