#pragma once
// Storage of one phase's particles as a structure of arrays: each field is
// contiguous so the pair loops stream through memory.
#include "sph/core/Reorder.hpp"
#include "sph/core/Types.hpp"

#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace sph {

template <int D>
struct ParticleSet {
    explicit ParticleSet(Phase ph = Phase::liquid) : phase(ph) {}

    Phase phase;
    std::vector<Label> id;
    std::vector<Vec<D>> x;   // position
    std::vector<Vec<D>> v;   // velocity
    std::vector<Vec<D>> a;   // acceleration of the last force evaluation (restart state)
    std::vector<Real> rho;   // density
    std::vector<Real> m;     // mass
    std::vector<Real> p;     // pressure

    // Work arrays, never written: recomputed each step.
    std::vector<Real> drho;  // continuity rate
    std::vector<Vec<D>> vb;  // velocity a neighbour's viscosity sees (walls: no-slip ghost)

    // Phase-specific per-particle scalars (for example a soil's porosity). Saved
    // with the state, so a model adds a field without touching the I/O.
    std::map<std::string, std::vector<Real>> extra;

    // A parallel run's ghosts: the last `ghosts` particles are copies of other
    // processes' liquid, neighbours only; the pair loops compute rows() rows.
    std::size_t ghosts = 0;

    std::size_t size() const { return x.size(); }
    std::size_t rows() const { return x.size() - ghosts; }
    bool empty() const { return x.empty(); }

    std::vector<Real>& field(const std::string& name) {
        auto it = extra.find(name);
        if (it == extra.end()) throw std::logic_error("no particle field '" + name + "'");
        return it->second;
    }
    std::vector<Real>& addField(const std::string& name, Real value = 0) {
        auto& f = extra[name];
        f.resize(size(), value);
        return f;
    }
    bool hasField(const std::string& name) const { return extra.count(name) != 0; }

    // Visits every stored (restartable) field: scalar(name, vec), vector(name, vec), label(name, vec).
    template <class Scalar, class Vector, class Labels>
    void forEachStoredField(Scalar&& scalar, Vector&& vector, Labels&& labels) {
        labels("id", id);
        vector("position", x);
        vector("velocity", v);
        vector("acceleration", a);
        scalar("density", rho);
        scalar("mass", m);
        scalar("pressure", p);
        for (auto& [name, f] : extra) scalar(name, f);
    }

    void resize(std::size_t n) {
        auto rs = [n](const std::string&, auto& f) { f.resize(n); };
        forEachStoredField(rs, rs, rs);
        drho.resize(n, 0);
        vb.resize(n, Vec<D>::Zero());
    }

    // Reorders every field by `order` (new index k holds old order[k]).
    void permute(const std::vector<std::uint32_t>& order) {
        auto perm = [&order](const std::string&, auto& f) { reorder(f, order); };
        forEachStoredField(perm, perm, perm);
        drho.resize(size());
        vb.resize(size());
    }

    // Removes the particles flagged in `drop`, keeping the order of the rest.
    void erase(const std::vector<char>& drop) {
        std::vector<std::uint32_t> keep;
        for (std::size_t k = 0; k < drop.size(); ++k)
            if (!drop[k]) keep.push_back(static_cast<std::uint32_t>(k));
        permute(keep);
        resize(keep.size());
    }

    void append(const ParticleSet& o) {
        auto n0 = size();
        auto cat = [](auto& dst, const auto& src) { dst.insert(dst.end(), src.begin(), src.end()); };
        cat(id, o.id); cat(x, o.x); cat(v, o.v); cat(a, o.a);
        cat(rho, o.rho); cat(m, o.m); cat(p, o.p);
        for (auto& [name, f] : extra) {
            auto it = o.extra.find(name);
            if (it != o.extra.end()) cat(f, it->second); else f.resize(n0 + o.size(), 0);
        }
        for (auto& [name, f] : o.extra)
            if (!extra.count(name)) { auto& g = extra[name]; g.assign(n0, 0); cat(g, f); }
        drho.resize(size(), 0);
        vb.resize(size(), Vec<D>::Zero());
    }
};

// All particles of a case, one set per phase.
template <int D>
struct Particles {
    ParticleSet<D> liquid{Phase::liquid};
    ParticleSet<D> solid{Phase::solid};
    ParticleSet<D> wall{Phase::wall};

    ParticleSet<D>& operator[](Phase p) {
        return p == Phase::liquid ? liquid : (p == Phase::solid ? solid : wall);
    }
    const ParticleSet<D>& operator[](Phase p) const {
        return p == Phase::liquid ? liquid : (p == Phase::solid ? solid : wall);
    }
    std::size_t total() const { return liquid.size() + solid.size() + wall.size(); }
};

inline constexpr Phase allPhases[] = {Phase::liquid, Phase::solid, Phase::wall};

}  // namespace sph
