#include "sph/geometry/RegionFiller.hpp"

#include "sph/geometry/Shape.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <iterator>
#include <map>
#include <random>
#include <sstream>
#include <stdexcept>
#include <unordered_map>

namespace sph {

namespace {

template <int D>
struct FillPoint {
    Vec<D> x;
    LatticeKey key;
    Real rho = 0, p = 0;
    int region = 0;
    bool alive = true;
    Real volume = 0;  // lattice volume dp^D unless set (spread pore water)
};

// Per lattice point, the index of its newest particle of each phase.
constexpr std::size_t none = std::size_t(-1);
using PointSlots = std::array<std::size_t, 3>;
std::size_t& slot(PointSlots& s, Phase ph) { return s[static_cast<int>(ph)]; }

// The state a spread pore-water particle takes at its own point: its old
// cell's pressure, moved along the hydrostatic profile when the region has one,
// and the bulk density n rho(p).
template <int D>
struct PoreState {
    const EquationOfState* eos = nullptr;
    Vec<D> up = Vec<D>::Zero();  // -g/|g|, zero when the region is not hydrostatic
    Real gradient = 0;            // rho0 |g|: the hydrostatic pressure per unit height
    Real n = 1;
    Real maxSpacing = 2;  // in dp

    void moveTo(FillPoint<D>& q, const Vec<D>& x) const {
        q.p += gradient * up.dot(q.x - x);
        q.rho = n * eos->density(q.p);
        q.x = x;
    }
};

// poreWater spread: the liquid points of a liquid region inside a soil region
// are replaced by a lattice stretched by n^(-1/D) per axis, at most maxSpacing
// dp (rounded to whole counts), over the two regions' common bounds, and the points that lie in both
// shapes on a dp-cell of that liquid region are kept. Each particle's volume is
// its cell of the stretched lattice, so the pore water is n rho V of the region
// it fills, whatever the rounding and whether or not the region's faces lie on
// the dp-lattice (issue 12): the dp-cells of a face that is not on the lattice
// end up to dp/2 short of it or past it. The free water keeps its particles.
template <int D, class CellOf>
void spreadPoreWater(std::vector<FillPoint<D>>& pts, const std::vector<std::size_t>& pore, Real dp,
                     const Shape<D>& liquid, const Shape<D>& soil, const PoreState<D>& state, CellOf&& liquidCell) {
    if (pore.empty()) return;
    const Aabb<D> lb = liquid.fillBounds(), sb = soil.fillBounds();
    Aabb<D> b;
    std::array<long long, 3> count{1, 1, 1};
    Vec<D> step;
    Real cellVolume = 1;
    for (int d = 0; d < D; ++d) {
        b.lo[d] = std::max(lb.lo[d], sb.lo[d]);
        b.hi[d] = std::min(lb.hi[d], sb.hi[d]);
        const Real perDp = std::max(std::pow(state.n, Real(1) / D), 1 / state.maxSpacing);  // lattice points per dp
        count[d] = std::max(1LL, std::llround((b.hi[d] - b.lo[d]) / dp * perDp));
        step[d] = (b.hi[d] - b.lo[d]) / Real(count[d]);
        cellVolume *= step[d];
    }
    std::vector<FillPoint<D>> added;
    std::array<long long, 3> k{0, 0, 0};
    for (k[2] = 0; k[2] < count[2]; ++k[2])
        for (k[1] = 0; k[1] < count[1]; ++k[1])
            for (k[0] = 0; k[0] < count[0]; ++k[0]) {
                Vec<D> x;
                LatticeKey key{0, 0, 0};
                for (int d = 0; d < D; ++d) {
                    x[d] = b.lo[d] + (Real(k[d]) + Real(0.5)) * step[d];
                    key[d] = static_cast<long long>(std::floor(x[d] / dp));
                }
                if (!liquid.inside(x) || !soil.inside(x)) continue;
                const std::size_t from = liquidCell(key);
                if (from == none) continue;
                FillPoint<D> q = pts[from];
                state.moveTo(q, x);
                q.volume = cellVolume;
                added.push_back(q);
            }
    if (added.empty()) return;  // a pore region thinner than one stretched spacing: keep the lattice
    for (std::size_t q : pore) pts[q].alive = false;
    pts.insert(pts.end(), added.begin(), added.end());
}

// Whether a new particle of phase `incoming` displaces one of phase `present`
// at its point: its own phase, and wall against liquid or solid. Liquid and
// solid share space (mixture theory), so neither displaces the other.
bool displaces(Phase incoming, Phase present) {
    return incoming == present || incoming == Phase::wall || present == Phase::wall;
}

using FieldList = std::vector<std::pair<std::string, Real>>;

constexpr Real dryWallDensity = 1000;

InputError regionError(const RegionSpec& r, const std::string& msg) {
    return InputError("region '" + r.name + "': " + msg, r.dict.fileName(), r.dict.line());
}

// Initial density and pressure of a region's new points [first, end).
template <int D>
void setState(const RegionSpec& r, const FillEnvironment<D>& env, Real dp, std::vector<FillPoint<D>>& pts,
              std::size_t first) {
    if (r.phase == Phase::solid) {
        for (std::size_t k = first; k < pts.size(); ++k) pts[k].rho = r.soil.dryDensity();
        return;
    }
    // A wall in a case without liquid (a dry soil): its density is only a
    // label, its lattice volume m/rho is what the soil reads.
    if (r.phase == Phase::wall && !env.eos) {
        for (std::size_t k = first; k < pts.size(); ++k) pts[k].rho = dryWallDensity;
        return;
    }
    const EquationOfState& eos = *env.eos;
    if (!r.hydrostatic) {
        for (std::size_t k = first; k < pts.size(); ++k) pts[k].rho = eos.rho0;
        return;
    }
    // p = rho0 |g| (surface - height), height measured against g; the surface
    // lies dp/2 above the top particles, where the particle volumes end.
    const Real gmag = env.g->norm();
    const Vec<D> up = -*env.g / gmag;
    Real surface = -1e300;
    for (std::size_t k = first; k < pts.size(); ++k) surface = std::max(surface, up.dot(pts[k].x));
    surface += dp / 2;
    for (std::size_t k = first; k < pts.size(); ++k) {
        pts[k].p = eos.rho0 * gmag * (surface - up.dot(pts[k].x));
        pts[k].rho = eos.density(pts[k].p);
    }
}

// Extra fields of one phase: every contributing region must give the same
// names, so no particle silently gets a 0 its model did not ask for.
std::vector<std::string> phaseFields(const FillSpec& spec, const std::vector<FieldList>& fields,
                                     const std::vector<RegionReport>& rep, Phase ph) {
    const RegionSpec* first = nullptr;
    std::vector<std::string> names;
    for (std::size_t i = 0; i < spec.regions.size(); ++i) {
        const RegionSpec& r = spec.regions[i];
        if (r.phase != ph || rep[i].final == 0) continue;
        std::vector<std::string> mine;
        for (const auto& f : fields[i]) mine.push_back(f.first);
        std::sort(mine.begin(), mine.end());
        if (!first) { first = &r; names = mine; continue; }
        if (mine != names) {
            std::ostringstream m;
            m << "gives fields (";
            for (const auto& n : mine) m << ' ' << n;
            m << " ) but region '" << first->name << "' of the same phase gives (";
            for (const auto& n : names) m << ' ' << n;
            m << " ); every " << phaseName(ph) << " region needs the same fields";
            throw regionError(r, m.str());
        }
    }
    return names;
}

// K of a soil region: as given, or converted from kappa with the case's liquid and gravity.
template <int D>
Real soilConductivity(const RegionSpec& r, const FillEnvironment<D>& env, std::optional<PermeabilityConversion>& conv) {
    if (!r.soil.fromPermeability()) return r.soil.conductivity;
    if (!env.eos || !env.mu || !env.g)
        throw regionError(r, "intrinsicPermeability needs rho0 and mu (constant/liquidProperties) and gravity "
                             "(constant/g) for K = kappa rho0 |g| / mu; or give hydraulicConductivity");
    if (!(*env.mu > 0)) throw regionError(r, "intrinsicPermeability needs mu > 0 in constant/liquidProperties");
    if (!(env.g->norm() > 0)) throw regionError(r, "intrinsicPermeability needs a non-zero gravity in constant/g");
    conv = PermeabilityConversion{r.soil.permeability, env.eos->rho0, env.g->norm(), *env.mu};
    return conv->conductivity();
}

// A region's extra fields: a solid's soil fields (the names the solver reads),
// then its own `fields { }`.
template <int D>
FieldList regionFields(const RegionSpec& r, const FillEnvironment<D>& env, std::optional<PermeabilityConversion>& conv) {
    FieldList f;
    if (r.phase == Phase::solid) {
        f.emplace_back(soilField::porosity, r.soil.porosity);
        f.emplace_back(soilField::soilDensity, r.soil.soilDensity);
        // A dry soil (no liquid in the case) may give no permeability: the two-phase model then stops, naming the field.
        if (r.soil.conductivity > 0 || r.soil.fromPermeability()) f.emplace_back(soilField::conductivity, soilConductivity<D>(r, env, conv));
    }
    f.insert(f.end(), r.fields.begin(), r.fields.end());
    return f;
}

}  // namespace

template <int D>
FillResult<D> fillRegions(const FillSpec& spec, const FillEnvironment<D>& env) {
    if (spec.dimension != D) throw std::logic_error("fillRegions: dimension mismatch");
    const Real dp = spec.dp, thickness = spec.wallLayers * dp;

    // Every input error before any work.
    std::vector<std::unique_ptr<Shape<D>>> shapes;
    std::vector<FieldList> fields;
    std::vector<std::optional<PermeabilityConversion>> conversions(spec.regions.size());
    for (const RegionSpec& r : spec.regions) {
        shapes.push_back(makeShape<D>(r.dict, dp, r.mode == FillMode::wallLayers, env.caseDir));
        if (r.phase == Phase::liquid && !env.eos)
            throw regionError(r, "liquid particles need rho0 from constant/liquidProperties");
        if (r.hydrostatic && !(env.g && env.g->norm() > 0))
            throw regionError(r, "hydrostatic yes needs a non-zero gravity in constant/g");
        fields.push_back(regionFields<D>(r, env, conversions[fields.size()]));
    }

    FillResult<D> out;
    std::vector<FillPoint<D>> pts;
    std::unordered_map<LatticeKey, PointSlots, LatticeKeyHash> at;
    for (std::size_t i = 0; i < spec.regions.size(); ++i) {
        const RegionSpec& r = spec.regions[i];
        const Shape<D>& s = *shapes[i];
        const bool wall = r.mode == FillMode::wallLayers;
        RegionReport rep{r.name, r.shape, r.phase, r.mode};
        rep.conversion = conversions[i];
        rep.jitter = r.jitter;
        const std::size_t first = pts.size();
        std::size_t candidates = 0;
        forEachLatticePoint<D>(wall ? s.wallBounds(thickness) : s.fillBounds(), dp, [&](const LatticeKey& k, const Vec<D>& x) {
            if (wall ? !s.inWall(x, thickness) : !s.inside(x)) return;
            ++candidates;
            PointSlots& here = at.try_emplace(k, PointSlots{none, none, none}).first->second;
            auto inTheWay = [&](Phase ph) {
                const std::size_t q = slot(here, ph);
                return displaces(r.phase, ph) && q != none && pts[q].alive;
            };
            if (r.keep && std::any_of(std::begin(allPhases), std::end(allPhases), inTheWay)) return;
            for (Phase ph : allPhases)
                if (inTheWay(ph)) { pts[slot(here, ph)].alive = false; ++rep.replaced; }
            slot(here, r.phase) = pts.size();
            pts.push_back({x, k, 0, 0, int(i), true});
        });
        if (wall && s.solidInterior() && !r.keep) {
            const Aabb<D> b = s.fillBounds();
            for (std::size_t k = 0; k < first; ++k) {
                FillPoint<D>& q = pts[k];
                if (!q.alive || (q.x.array() < b.lo.array()).any() || (q.x.array() >= b.hi.array()).any()) continue;
                if (s.inside(q.x)) { q.alive = false; ++rep.replaced; }
            }
        }
        if (candidates == 0) {
            std::ostringstream o;
            o << "holds no lattice point at dp = " << dp << " m (is the shape smaller than dp, or misplaced?)";
            throw regionError(r, o.str());
        }
        if (pts.size() == first)
            throw regionError(r, "every one of its lattice points is taken by earlier regions (keep yes)");
        rep.placed = pts.size() - first;
        setState<D>(r, env, dp, pts, first);
        out.regions.push_back(rep);
    }
    for (const auto& q : pts)
        if (q.alive) ++out.regions[q.region].final;

    // Liquid in soil: bulk density n rho_free, so that the EOS, fed the intrinsic
    // density rho/n (MODEL.md §4), gives the free water's pressure, kept as is;
    // n S rho_free in a moist region (saturation S < 1), which starts at p = 0.
    std::map<std::pair<int, int>, std::vector<std::size_t>> poreSets;  // (liquid region, soil region) -> points
    for (std::size_t i = 0; i < pts.size(); ++i) {
        auto& q = pts[i];
        if (!q.alive || spec.regions[q.region].phase != Phase::liquid) continue;
        const std::size_t s = slot(at.at(q.key), Phase::solid);
        if (s == none || !pts[s].alive) continue;
        q.rho *= spec.regions[pts[s].region].soil.porosity * spec.regions[q.region].saturation;
        ++out.regions[q.region].inSoil;
        if (spec.regions[q.region].spreadPoreWater) poreSets[{q.region, pts[s].region}].push_back(i);
    }
    for (const auto& [regions, set] : poreSets) {
        const std::size_t before = pts.size();
        const RegionSpec& liquid = spec.regions[regions.first];
        // A moist region spreads its water over the pores it fills: n S of the volume.
        PoreState<D> state{env.eos.get(), Vec<D>::Zero(), 0, spec.regions[regions.second].soil.porosity * liquid.saturation,
                           spec.regions[regions.first].maxPoreSpacing};
        if (liquid.hydrostatic) {
            state.up = -*env.g / env.g->norm();
            state.gradient = env.eos->rho0 * env.g->norm();
        }
        // The dp-cell a spread point stands on: a live point of this liquid region,
        // in this soil region or in none (a face off the lattice leaves a strip of
        // the region on the free water's cells).
        auto liquidCell = [&](const LatticeKey& key) {
            const auto it = at.find(key);
            if (it == at.end()) return none;
            PointSlots& here = it->second;
            const std::size_t q = slot(here, Phase::liquid), s = slot(here, Phase::solid);
            if (q == none || !pts[q].alive || pts[q].region != regions.first) return none;
            return s == none || !pts[s].alive || pts[s].region == regions.second ? q : none;
        };
        spreadPoreWater<D>(pts, set, dp, *shapes[regions.first], *shapes[regions.second], state, liquidCell);
        if (pts.size() == before) continue;  // kept on the lattice
        RegionReport& rep = out.regions[regions.first];
        rep.spreadFrom += set.size();
        rep.spreadTo += pts.size() - before;
        rep.inSoil = rep.inSoil - set.size() + (pts.size() - before);
        rep.final = rep.final - set.size() + (pts.size() - before);
    }

    // One generator per region, so that a region's jitter does not depend on
    // the others. The hydrostatic pressure stays that of the lattice point: the
    // difference, at most jitter rho0 |g| dp, is far below the EOS's noise.
    std::vector<std::mt19937> jitterRng;
    for (std::size_t i = 0; i < spec.regions.size(); ++i)
        jitterRng.emplace_back(static_cast<std::mt19937::result_type>(spec.regions[i].jitterSeed * 7919u + i));
    auto jittered = [&](const FillPoint<D>& q) {
        const RegionSpec& r = spec.regions[q.region];
        Vec<D> x = q.x;
        if (r.jitter > 0)
            for (int d = 0; d < D; ++d) {
                const Real u = (Real(jitterRng[q.region]()) + Real(0.5)) / Real(4294967296.0);  // (0, 1)
                x[d] += r.jitter * dp * (2 * u - 1);
            }
        return x;
    };

    Label nextId = 0;
    const Real volume = std::pow(dp, D);
    for (Phase ph : allPhases) {
        ParticleSet<D>& set = out.particles[ph];
        const auto fieldNames = phaseFields(spec, fields, out.regions, ph);
        for (const auto& n : fieldNames) set.extra[n];
        std::size_t n = 0;
        for (const auto& q : pts)
            if (q.alive && spec.regions[q.region].phase == ph) ++n;
        set.resize(n);
        std::size_t k = 0;
        for (const auto& q : pts) {
            const RegionSpec& r = spec.regions[q.region];
            if (!q.alive || r.phase != ph) continue;
            set.id[k] = nextId++;
            set.x[k] = jittered(q);
            for (int d = 0; d < D; ++d) set.v[k][d] = r.velocity[d];
            set.a[k] = Vec<D>::Zero();
            set.rho[k] = q.rho;
            set.m[k] = q.rho * (q.volume > 0 ? q.volume : volume);
            set.p[k] = q.p;
            for (const auto& [name, value] : fields[q.region]) set.extra[name][k] = value;
            ++k;
        }
    }
    return out;
}

template FillResult<2> fillRegions<2>(const FillSpec&, const FillEnvironment<2>&);
template FillResult<3> fillRegions<3>(const FillSpec&, const FillEnvironment<3>&);

}  // namespace sph
