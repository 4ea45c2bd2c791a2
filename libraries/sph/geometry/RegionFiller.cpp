#include "sph/geometry/RegionFiller.hpp"

#include "sph/geometry/Shape.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <unordered_map>

namespace sph {

namespace {

template <int D>
struct FillPoint {
    Vec<D> x;
    Real rho = 0, p = 0;
    int region = 0;
    bool alive = true;
};

InputError regionError(const RegionSpec& r, const std::string& msg) {
    return InputError("region '" + r.name + "': " + msg, r.dict.fileName(), r.dict.line());
}

// Initial density and pressure of a region's new points [first, end).
template <int D>
void setState(const RegionSpec& r, const FillEnvironment<D>& env, Real dp, std::vector<FillPoint<D>>& pts,
              std::size_t first) {
    if (r.phase == Phase::solid) {
        for (std::size_t k = first; k < pts.size(); ++k) pts[k].rho = r.density;
        return;
    }
    const TaitEOS& eos = *env.eos;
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
        pts[k].rho = eos.rho0 * std::pow(pts[k].p / eos.B + 1, 1 / eos.gamma);
    }
}

// Extra fields of one phase: every contributing region must give the same
// names, so no particle silently gets a 0 its model did not ask for.
std::vector<std::string> phaseFields(const FillSpec& spec, const std::vector<RegionReport>& rep, Phase ph) {
    const RegionSpec* first = nullptr;
    std::vector<std::string> names;
    for (std::size_t i = 0; i < spec.regions.size(); ++i) {
        const RegionSpec& r = spec.regions[i];
        if (r.phase != ph || rep[i].final == 0) continue;
        std::vector<std::string> mine;
        for (const auto& f : r.fields) mine.push_back(f.first);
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

}  // namespace

template <int D>
FillResult<D> fillRegions(const FillSpec& spec, const FillEnvironment<D>& env) {
    if (spec.dimension != D) throw std::logic_error("fillRegions: dimension mismatch");
    const Real dp = spec.dp, thickness = spec.wallLayers * dp;

    // Every input error before any work.
    std::vector<std::unique_ptr<Shape<D>>> shapes;
    for (const RegionSpec& r : spec.regions) {
        shapes.push_back(makeShape<D>(r.dict, dp, r.mode == FillMode::wallLayers, env.caseDir));
        if (r.phase != Phase::solid && !env.eos)
            throw regionError(r, std::string(phaseName(r.phase)) + " particles need rho0 from constant/liquidProperties");
        if (r.hydrostatic && !(env.g && env.g->norm() > 0))
            throw regionError(r, "hydrostatic yes needs a non-zero gravity in constant/g");
    }

    FillResult<D> out;
    std::vector<FillPoint<D>> pts;
    std::unordered_map<LatticeKey, std::size_t, LatticeKeyHash> at;
    for (std::size_t i = 0; i < spec.regions.size(); ++i) {
        const RegionSpec& r = spec.regions[i];
        const Shape<D>& s = *shapes[i];
        const bool wall = r.mode == FillMode::wallLayers;
        RegionReport rep{r.name, r.shape, r.phase, r.mode};
        const std::size_t first = pts.size();
        std::size_t candidates = 0;
        forEachLatticePoint<D>(wall ? s.wallBounds(thickness) : s.fillBounds(), dp, [&](const LatticeKey& k, const Vec<D>& x) {
            if (wall ? !s.inWall(x, thickness) : !s.inside(x)) return;
            ++candidates;
            auto it = at.find(k);
            if (it != at.end() && pts[it->second].alive) {
                if (r.keep) return;
                pts[it->second].alive = false;
                ++rep.replaced;
            }
            at[k] = pts.size();
            pts.push_back({x, 0, 0, int(i), true});
        });
        if (wall && s.solidInterior() && !r.keep) {
            const Aabb<D> b = s.fillBounds();
            for (std::size_t k = 0; k < first; ++k) {
                FillPoint<D>& q = pts[k];
                if (!q.alive || (q.x.array() < b.lo.array()).any() || (q.x.array() >= b.hi.array()).any()) continue;
                if (s.inside(q.x)) { q.alive = false; ++rep.replaced; }
            }
        }
        if (candidates == 0)
            throw regionError(r, "holds no lattice point at dp = " + std::to_string(dp) +
                                     " (is the shape smaller than dp, or misplaced?)");
        if (pts.size() == first)
            throw regionError(r, "every one of its lattice points is taken by earlier regions (keep yes)");
        rep.placed = pts.size() - first;
        setState<D>(r, env, dp, pts, first);
        out.regions.push_back(rep);
    }
    for (const auto& q : pts)
        if (q.alive) ++out.regions[q.region].final;

    Label nextId = 0;
    const Real volume = std::pow(dp, D);
    for (Phase ph : allPhases) {
        ParticleSet<D>& set = out.particles[ph];
        const auto fieldNames = phaseFields(spec, out.regions, ph);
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
            set.x[k] = q.x;
            for (int d = 0; d < D; ++d) set.v[k][d] = r.velocity[d];
            set.a[k] = Vec<D>::Zero();
            set.rho[k] = q.rho;
            set.m[k] = q.rho * volume;
            set.p[k] = q.p;
            for (const auto& [name, value] : r.fields) set.extra[name][k] = value;
            ++k;
        }
    }
    return out;
}

template FillResult<2> fillRegions<2>(const FillSpec&, const FillEnvironment<2>&);
template FillResult<3> fillRegions<3>(const FillSpec&, const FillEnvironment<3>&);

}  // namespace sph
