#include "sph/functionObjects/types/SampledFields.hpp"

#include "sph/dictionary/Dictionary.hpp"
#include "sph/dictionary/InputError.hpp"
#include "sph/functionObjects/types/DatFormat.hpp"

#include <cmath>
#include <stdexcept>

namespace sph::fo {

template <int D>
SampledFields<D>::SampledFields(const Dictionary& d, const std::string& key)
    : file_(d.fileOf(key)), line_(d.lineOf(key)) {
    const auto names = d.get<std::vector<std::string>>(key);
    if (names.empty()) d.fail(key, "expected at least one field (pressure, density, velocity or an extra field)");
    for (const auto& n : names) {
        for (const auto& f : fields_)
            if (f.name == n) d.fail(key, "field '" + n + "' is listed twice");
        if (n == "pressure") fields_.push_back({n, false, "Pa"});
        else if (n == "density") fields_.push_back({n, false, "kg/m^3"});
        else if (n == "velocity") fields_.push_back({n, true, "m/s"});
        else fields_.push_back({n, false, ""});
    }
}

template <int D>
std::size_t SampledFields<D>::width() const {
    std::size_t n = 0;
    for (const auto& f : fields_) n += f.vector ? D : 1;
    return n;
}

template <int D>
std::vector<std::string> SampledFields<D>::columns(const std::string& tag) const {
    std::vector<std::string> out;
    for (const auto& f : fields_) {
        const std::string unit = f.unit.empty() ? "" : "[" + f.unit + "]";
        if (!f.vector) { out.push_back(f.name + tag + unit); continue; }
        for (int k = 0; k < D; ++k) out.push_back(f.name + "_" + "xyz"[k] + tag + unit);
    }
    return out;
}

template <int D>
SampledFields<D>::Sampler::Sampler(const SampledFields& fields, const SampleContext<D>& ctx)
    : W_(ctx.W), cells_(ctx.particles.liquid, ctx.radius) {
    if (!ctx.W || !(ctx.radius > 0)) throw std::logic_error("sampling needs a kernel W and a support radius");
    const ParticleSet<D>& liq = ctx.particles.liquid;
    for (const auto& f : fields.fields_) {
        if (f.name == "pressure") comps_.push_back({&liq.p, nullptr, 0});
        else if (f.name == "density") comps_.push_back({&liq.rho, nullptr, 0});
        else if (f.name == "velocity") for (int k = 0; k < D; ++k) comps_.push_back({nullptr, &liq.v, k});
        else if (liq.hasField(f.name)) comps_.push_back({&liq.extra.at(f.name), nullptr, 0});
        else {
            std::string avail = "pressure, density, velocity";
            for (const auto& [n, v] : liq.extra) avail += ", " + n;
            throw InputError("keyword 'fields': the liquid particles have no field '" + f.name + "'; available: " + avail,
                             fields.file_, fields.line_);
        }
    }
}

template <int D>
void SampledFields<D>::Sampler::sample(const Vec<D>& x, std::vector<Real>& out) const {
    const ParticleSet<D>& liq = cells_.liquid();
    const std::size_t n0 = out.size();
    out.resize(n0 + comps_.size(), 0);
    Real norm = 0;
    cells_.forNeighbours(x, [&](std::uint32_t j, Real r2) {
        const Real w = W_(std::sqrt(r2)) * liq.m[j] / liq.rho[j];
        norm += w;
        for (std::size_t c = 0; c < comps_.size(); ++c) out[n0 + c] += w * comps_[c].at(j);
    });
    for (std::size_t c = 0; c < comps_.size(); ++c) out[n0 + c] = norm > 0 ? out[n0 + c] / norm : noValue;
}

template class SampledFields<2>;
template class SampledFields<3>;

}  // namespace sph::fo
