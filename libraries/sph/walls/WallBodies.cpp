#include "sph/walls/WallBodies.hpp"

#include "sph/dictionary/Dictionary.hpp"
#include "sph/dictionary/InputError.hpp"

#include <cmath>
#include <filesystem>
#include <map>
#include <set>
#include <sstream>

namespace sph {

namespace {

const char* referenceName(int k) { return k == 0 ? "referenceX" : k == 1 ? "referenceY" : "referenceZ"; }

template <int D>
int bodyIdOf(const ParticleSet<D>& wall, std::size_t k) {
    return wall.hasField("body") ? int(std::lround(wall.extra.at("body")[k])) : 0;
}

}  // namespace

template <int D>
WallBodies<D> WallBodies<D>::read(const std::string& caseDir) {
    WallBodies<D> b;
    b.file_ = caseDir + "/constant/wallMotion";
    if (!std::filesystem::exists(b.file_)) return b;
    const Dictionary d = Dictionary::fromFile(b.file_);
    std::map<int, std::string> taken;
    for (const auto& name : d.keys()) {
        if (!d.isDict(name)) d.fail(name, "expected a body { body 1; type rotating; ... }");
        const Dictionary& e = d.subDict(name);
        const int id = e.get<int>("body");
        if (id < 0) e.fail("body", "must be a non-negative integer (the wall particles' body field)");
        if (taken.count(id)) e.fail("body", "body " + std::to_string(id) + " is already '" + taken[id] + "'");
        taken[id] = name;
        auto motion = WallMotionSelection<D>::make(e.getWord("type", WallMotionSelection<D>::names()), e);
        b.moving_ = b.moving_ || motion->moves();
        b.bodies_.push_back({name, id, std::move(motion), e.line()});
    }
    return b;
}

template <int D>
void WallBodies<D>::attach(ParticleSet<D>& wall, Real t, bool freshStart) {
    if (bodies_.empty()) return;
    if (!wall.hasField("body"))
        throw InputError("the wall particles carry no 'body' field, so the bodies of this file cannot be found: give each "
                         "wall region of system/fillDict fields { body N; } (0 for the fixed walls) and run sphFill again",
                         file_, bodies_.front().line);
    std::map<int, int> index;
    for (std::size_t b = 0; b < bodies_.size(); ++b) index[bodies_[b].id] = int(b);
    bodyOf_.assign(wall.size(), -1);
    std::vector<std::size_t> count(bodies_.size(), 0);
    std::set<int> present;
    for (std::size_t k = 0; k < wall.size(); ++k) {
        const int id = bodyIdOf(wall, k);
        present.insert(id);
        auto it = index.find(id);
        if (it != index.end()) { bodyOf_[k] = it->second; ++count[it->second]; }
    }
    for (std::size_t b = 0; b < bodies_.size(); ++b)
        if (count[b] == 0) {
            std::ostringstream o;
            o << "body '" << bodies_[b].name << "' (body " << bodies_[b].id << ") has no wall particle; the wall particles' bodies are:";
            for (int id : present) o << ' ' << id;
            throw InputError(o.str(), file_, bodies_[b].line);
        }
    if (!moving_) return;
    if (freshStart) {
        for (int c = 0; c < D; ++c) wall.addField(referenceName(c));
        for (std::size_t k = 0; k < wall.size(); ++k) {
            const Vec<D> ref = bodyOf_[k] < 0 ? wall.x[k] : bodies_[bodyOf_[k]].motion->at(t).reference(wall.x[k]);
            for (int c = 0; c < D; ++c) wall.field(referenceName(c))[k] = ref[c];
        }
    } else {
        for (int c = 0; c < D; ++c)
            if (!wall.hasField(referenceName(c)))
                throw InputError(std::string("the restart's wall particles have no '") + referenceName(c) +
                                     "' field (written by a run without moving walls); restart from the initial time folder",
                                 file_, bodies_.front().line);
    }
    move(wall, t);
}

template <int D>
void WallBodies<D>::reindex(const ParticleSet<D>& wall) {
    if (bodies_.empty()) return;
    std::map<int, int> index;
    for (std::size_t b = 0; b < bodies_.size(); ++b) index[bodies_[b].id] = int(b);
    bodyOf_.assign(wall.size(), -1);
    for (std::size_t k = 0; k < wall.size(); ++k) {
        auto it = index.find(bodyIdOf(wall, k));
        if (it != index.end()) bodyOf_[k] = it->second;
    }
}

template <int D>
void WallBodies<D>::move(ParticleSet<D>& wall, Real t) const {
    if (!moving_) return;
    std::vector<RigidMotion<D>> now;
    for (const auto& b : bodies_) now.push_back(b.motion->at(t));
    const Real* ref[3] = {nullptr, nullptr, nullptr};
    for (int c = 0; c < D; ++c) ref[c] = wall.extra.at(referenceName(c)).data();
    const long N = static_cast<long>(wall.size());
#pragma omp parallel for schedule(static)
    for (long k = 0; k < N; ++k) {
        const int b = bodyOf_[k];
        if (b < 0 || !bodies_[b].motion->moves()) continue;
        Vec<D> xr;
        for (int c = 0; c < D; ++c) xr[c] = ref[c][k];
        const RigidMotion<D>& m = now[b];
        wall.x[k] = m.position(xr);
        wall.v[k] = m.velocity(wall.x[k]);
        wall.a[k] = m.acceleration(wall.x[k]);
    }
}

template <int D>
std::vector<BodyLoad<D>> WallBodies<D>::loads(const ParticleSet<D>& wall, const std::vector<Vec<D>>& force, Real t) const {
    std::map<int, BodyLoad<D>> byId;
    std::map<int, RigidMotion<D>> motion;
    for (const auto& b : bodies_) {
        motion[b.id] = b.motion->at(t);
        BodyLoad<D>& l = byId[b.id];
        l.name = b.name;
        l.id = b.id;
        l.pivot = motion[b.id].pivot;
    }
    for (std::size_t k = 0; k < wall.size(); ++k) {
        const int id = bodyIdOf(wall, k);
        BodyLoad<D>& l = byId[id];
        if (l.name.empty()) { l.name = wall.hasField("body") ? "body" + std::to_string(id) : "walls"; l.id = id; }
        l.force += force[k];
        const Vec<D> r = wall.x[k] - l.pivot;
        if constexpr (D == 2) l.torque.z() += r.x() * force[k].y() - r.y() * force[k].x();
        else l.torque += r.cross(force[k]);
    }
    std::vector<BodyLoad<D>> out;
    for (auto& [id, l] : byId) {
        auto it = motion.find(id);
        if (it != motion.end()) l.power = l.force.dot(it->second.velocity(l.pivot)) + l.torque.dot(it->second.omega);
        out.push_back(l);
    }
    return out;
}

template <int D>
std::string WallBodies<D>::describe() const {
    if (bodies_.empty()) return "fixed walls";
    std::ostringstream o;
    for (std::size_t b = 0; b < bodies_.size(); ++b)
        o << (b ? "; " : "") << bodies_[b].name << " (body " << bodies_[b].id << "): " << bodies_[b].motion->describe();
    return o.str();
}

template class WallBodies<2>;
template class WallBodies<3>;

}  // namespace sph
