#include "sph/functionObjects/types/MixingIndex.hpp"

#include "sph/dictionary/Dictionary.hpp"
#include "sph/dictionary/InputError.hpp"
#include "sph/functionObjects/FunctionObjectFactory.hpp"
#include "sph/functionObjects/types/DatFormat.hpp"
#include "sph/functionObjects/types/MixingStatistics.hpp"

#include <cmath>

namespace sph::fo {

namespace {
const Dictionary& checked(const Dictionary& d) {
    checkFunctionKeys(d, {"field", "min", "max", "cells", "cellsWith", "measure"});
    return d;
}
}  // namespace

template <int D>
MixingIndex<D>::MixingIndex(const std::string& name, const Dictionary& dict, const std::string& caseDir,
                            const std::string& startTimeName)
    : FunctionObject<D>(name, checked(dict), caseDir, startTimeName), field_(dict.get<std::string>("field")),
      where_(dict.fileName()), box_(readSampleBox<D>(dict)) {
    const auto c = dict.get<std::vector<int>>("cells");
    if (int(c.size()) != D) dict.fail("cells", "expected " + std::to_string(D) + " counts (nx ny" + (D == 3 ? " nz)" : ")"));
    for (int k = 0; k < D; ++k) {
        if (c[k] < 1 || c[k] > 10000) dict.fail("cells", "each count must be between 1 and 10000");
        cells_[k] = c[k];
    }
    const std::string w = dict.getWordOrDefault("cellsWith", {"soil", "liquid"}, "auto");
    with_ = w == "soil" ? CellsWith::soil : w == "liquid" ? CellsWith::liquid : CellsWith::automatic;
    bulkVolume_ = dict.getWordOrDefault("measure", {"liquidFraction", "bulkVolume"}, "liquidFraction") == "bulkVolume";
}

template <int D>
void MixingIndex<D>::execute(const SampleContext<D>& ctx, double t) {
    const Particles<D>& p = ctx.particles;
    if (!p.liquid.hasField(field_))
        throw InputError("function '" + this->name_ + "' (mixingIndex): the liquid particles have no field '" + field_ +
                             "'; give each liquid region of system/fillDict fields { " + field_ + " 1; } (the agent) or { " +
                             field_ + " 0; }",
                         where_, 0);
    std::size_t total = 1;
    for (int k = 0; k < D; ++k) total *= std::size_t(cells_[k]);
    auto cellOf = [&](const Vec<D>& x) -> long {
        if (!box_.contains(x)) return -1;
        long idx = 0;
        for (int k = D - 1; k >= 0; --k) {
            const int c = std::min(cells_[k] - 1, int((x[k] - box_.lo[k]) / (box_.hi[k] - box_.lo[k]) * cells_[k]));
            idx = idx * cells_[k] + c;
        }
        return idx;
    };
    std::vector<MixingCell> cell(total);
    const auto& a = p.liquid.extra.at(field_);
    for (std::size_t i = 0; i < p.liquid.size(); ++i) {
        const long c = cellOf(p.liquid.x[i]);
        if (c < 0) continue;
        cell[c].agent += a[i] * p.liquid.m[i];
        cell[c].liquid += p.liquid.m[i];
        cell[c].count += 1;
    }
    const bool soilCells = with_ == CellsWith::soil || (with_ == CellsWith::automatic && !p.solid.empty());
    std::vector<char> soil(total, 0);
    if (soilCells)
        for (const auto& x : p.solid.x) {
            const long c = cellOf(x);
            if (c >= 0) soil[c] = 1;
        }
    const Real cellVolume = box_.volume() / Real(total);
    std::vector<MixingCell> used;
    for (std::size_t c = 0; c < total; ++c) {
        if (soilCells && !soil[c]) continue;
        if (cell[c].liquid <= 0) {
            if (soilCells) used.push_back(cell[c]);  // dry soil: no agent, no fraction (skipped by the statistics)
            continue;
        }
        cell[c].value = bulkVolume_ ? cell[c].agent / ctx.rho0 / cellVolume : cell[c].agent / cell[c].liquid;
        used.push_back(cell[c]);
    }
    const MixingStatistics m = mixingStatistics(used);
    std::ofstream& out = this->output("# mixingIndex '" + this->name_ + "' of field '" + field_ + "' over " +
                                      (soilCells ? "the cells with soil" : "the cells with liquid") + "; measure " +
                                      (bulkVolume_ ? "bulkVolume (agent volume at rho0 per cell volume)" : "liquidFraction") +
                                      "\n# time[s] cells mean variance CV agentFraction laceyIndex");
    out << Num{t} << ' ' << m.cells << ' ' << Num{m.mean} << ' ' << Num{m.variance} << ' ' << Num{m.cv} << ' '
        << Num{m.agentFraction} << ' ' << Num{m.lacey} << '\n' << std::flush;
}

template class MixingIndex<2>;
template class MixingIndex<3>;

namespace {
const bool registered = addFunctionObject<MixingIndex>(MixingIndex<2>::typeName);
}  // namespace

}  // namespace sph::fo
