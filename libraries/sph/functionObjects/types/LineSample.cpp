#include "sph/functionObjects/types/LineSample.hpp"

#include "sph/functionObjects/FunctionObjectFactory.hpp"
#include "sph/functionObjects/types/DatFormat.hpp"
#include "sph/functionObjects/types/FunctionObjectInput.hpp"

#include <sstream>

namespace sph::fo {

namespace {
const Dictionary& checked(const Dictionary& d) {
    checkFunctionKeys(d, {"start", "end", "nPoints", "fields"});
    return d;
}
}  // namespace

template <int D>
LineSample<D>::LineSample(const std::string& name, const Dictionary& dict, const std::string& caseDir,
                          const std::string& startTimeName)
    : FunctionObject<D>(name, checked(dict), caseDir, startTimeName),
      fields_(dict),
      start_(readPoint<D>(dict, "start")),
      end_(readPoint<D>(dict, "end")),
      nPoints_(dict.get<int>("nPoints")) {
    if (nPoints_ < 2) dict.fail("nPoints", "must be at least 2");
    if ((end_ - start_).norm() == 0) dict.fail("end", "must differ from start");
}

template <int D>
std::string LineSample<D>::header() const {
    std::ostringstream h;
    h << "# lineSample '" << this->name_ << "': " << nPoints_ << " points from (";
    for (int d = 0; d < D; ++d) h << (d ? " " : "") << Num{start_[d]};
    h << ") to (";
    for (int d = 0; d < D; ++d) h << (d ? " " : "") << Num{end_[d]};
    h << "); " << nPoints_ << " rows per time; nan = no liquid particle within the kernel radius\n# time[s] s[m]";
    for (int d = 0; d < D; ++d) h << ' ' << "xyz"[d] << "[m]";
    for (const auto& c : fields_.columns()) h << ' ' << c;
    return h.str();
}

template <int D>
void LineSample<D>::execute(const SampleContext<D>& ctx, double t) {
    const typename SampledFields<D>::Sampler sampler(fields_, ctx);
    std::ofstream& out = this->output(header());
    const Real length = (end_ - start_).norm();
    std::vector<Real> v;
    for (int k = 0; k < nPoints_; ++k) {
        const Real f = Real(k) / (nPoints_ - 1);
        const Vec<D> x = k == nPoints_ - 1 ? end_ : Vec<D>(start_ + f * (end_ - start_));
        v.clear();
        sampler.sample(x, v);
        out << Num{t} << ' ' << Num{f * length};
        for (int d = 0; d < D; ++d) out << ' ' << Num{x[d]};
        for (Real y : v) out << ' ' << Num{y};
        out << '\n';
    }
    out << std::flush;
}

template class LineSample<2>;
template class LineSample<3>;

namespace {
const bool registered = addFunctionObject<LineSample>(LineSample<2>::typeName);
}  // namespace

}  // namespace sph::fo
