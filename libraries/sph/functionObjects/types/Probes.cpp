#include "sph/functionObjects/types/Probes.hpp"

#include "sph/functionObjects/FunctionObjectFactory.hpp"
#include "sph/functionObjects/types/DatFormat.hpp"
#include "sph/functionObjects/types/FunctionObjectInput.hpp"

#include <sstream>

namespace sph::fo {

namespace {
const Dictionary& checked(const Dictionary& d) {
    checkFunctionKeys(d, {"fields", "probeLocations"});
    return d;
}
}  // namespace

template <int D>
Probes<D>::Probes(const std::string& name, const Dictionary& dict, const std::string& caseDir,
                  const std::string& startTimeName)
    : FunctionObject<D>(name, checked(dict), caseDir, startTimeName),
      fields_(dict),
      points_(readPoints<D>(dict, "probeLocations")) {}

template <int D>
std::string Probes<D>::header() const {
    std::ostringstream h;
    h << "# probes '" << this->name_ << "': Shepard-normalised SPH interpolation of the liquid; "
         "nan = no liquid particle within the kernel radius\n";
    for (std::size_t k = 0; k < points_.size(); ++k) {
        h << "# probe " << k << " (";
        for (int d = 0; d < D; ++d) h << (d ? " " : "") << Num{points_[k][d]};
        h << ")\n";
    }
    // Field-major: the sampler gives probe-major values, reordered in execute().
    const std::size_t w = fields_.width();
    std::vector<std::vector<std::string>> cols;
    for (std::size_t k = 0; k < points_.size(); ++k) cols.push_back(fields_.columns("_" + std::to_string(k)));
    h << "# time[s]";
    for (std::size_t c = 0; c < w; ++c)
        for (std::size_t k = 0; k < points_.size(); ++k) h << ' ' << cols[k][c];
    return h.str();
}

template <int D>
void Probes<D>::execute(const SampleContext<D>& ctx, double t) {
    const typename SampledFields<D>::Sampler sampler(fields_, ctx);
    std::vector<Real> v;
    for (const auto& x : points_) sampler.sample(x, v);
    std::ofstream& out = this->output(header());
    const std::size_t w = fields_.width();
    out << Num{t};
    for (std::size_t c = 0; c < w; ++c)
        for (std::size_t k = 0; k < points_.size(); ++k) out << ' ' << Num{v[k * w + c]};
    out << '\n' << std::flush;
}

template class Probes<2>;
template class Probes<3>;

namespace {
const bool registered = addFunctionObject<Probes>(Probes<2>::typeName);
}  // namespace

}  // namespace sph::fo
