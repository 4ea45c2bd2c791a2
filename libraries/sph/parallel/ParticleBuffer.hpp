#pragma once
// Particles as bytes for the processes' exchanges: every stored field of a
// set (or a chosen few) for a list of indices, named, so that the receiver
// rebuilds the same set whatever extra fields the sender carries.
#include "sph/parallel/Pstream.hpp"
#include "sph/particles/ParticleSet.hpp"

#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

namespace sph {

namespace buffer {

template <class T>
void put(Bytes& b, const T& v) {
    const char* c = reinterpret_cast<const char*>(&v);
    b.insert(b.end(), c, c + sizeof(T));
}
inline void putString(Bytes& b, const std::string& s) {
    put(b, std::uint32_t(s.size()));
    b.insert(b.end(), s.begin(), s.end());
}
class Reader {
public:
    explicit Reader(const Bytes& b) : b_(b) {}
    template <class T>
    T get() {
        if (at_ + sizeof(T) > b_.size()) throw std::runtime_error("truncated particle buffer");
        T v;
        std::memcpy(static_cast<void*>(&v), b_.data() + at_, sizeof(T));
        at_ += sizeof(T);
        return v;
    }
    std::string getString() {
        const auto n = get<std::uint32_t>();
        if (at_ + n > b_.size()) throw std::runtime_error("truncated particle buffer");
        std::string s(b_.data() + at_, n);
        at_ += n;
        return s;
    }
    bool done() const { return at_ == b_.size(); }

private:
    const Bytes& b_;
    std::size_t at_ = 0;
};

}  // namespace buffer

// The stored fields of the particles idx of s: every one, or only those named in `only`.
template <int D>
Bytes packParticles(const ParticleSet<D>& s, const std::vector<std::uint32_t>& idx,
                    const std::vector<std::string>& only = {}) {
    Bytes b;
    buffer::put(b, std::uint64_t(idx.size()));
    auto& set = const_cast<ParticleSet<D>&>(s);  // forEachStoredField only reads here
    auto wanted = [&](const std::string& name) {
        if (only.empty()) return true;
        for (const auto& o : only) if (o == name) return true;
        return false;
    };
    std::uint32_t fields = 0;
    auto count = [&](const std::string& name, const auto&) { fields += wanted(name); };
    set.forEachStoredField(count, count, count);
    buffer::put(b, fields);
    auto each = [&](const std::string& name, const auto& f) {
        if (!wanted(name)) return;
        buffer::putString(b, name);
        for (auto k : idx) buffer::put(b, f[k]);
    };
    set.forEachStoredField(each, each, each);
    return b;
}

template <int D>
Bytes packAll(const ParticleSet<D>& s) {
    std::vector<std::uint32_t> idx(s.size());
    for (std::size_t k = 0; k < idx.size(); ++k) idx[k] = std::uint32_t(k);
    return packParticles(s, idx);
}

// The set packParticles wrote.
template <int D>
ParticleSet<D> unpackParticles(const Bytes& b, Phase phase) {
    ParticleSet<D> s(phase);
    if (b.empty()) return s;
    buffer::Reader r(b);
    const auto n = std::size_t(r.get<std::uint64_t>());
    const auto fields = r.get<std::uint32_t>();
    for (std::uint32_t f = 0; f < fields; ++f) {
        const std::string name = r.getString();
        if (name == "id") {
            s.id.resize(n);
            for (auto& v : s.id) v = r.get<Label>();
        } else if (name == "position" || name == "velocity" || name == "acceleration") {
            auto& vec = name == "position" ? s.x : name == "velocity" ? s.v : s.a;
            vec.resize(n);
            for (auto& v : vec) v = r.get<Vec<D>>();
        } else {
            auto& vec = name == "density" ? s.rho : name == "mass" ? s.m : name == "pressure" ? s.p : s.extra[name];
            vec.resize(n);
            for (auto& v : vec) v = r.get<Real>();
        }
    }
    // Fields the sender left out: zero (Eigen leaves a resized vector uninitialised).
    for (auto* vec : {&s.x, &s.v, &s.a})
        if (vec->size() != n) vec->assign(n, Vec<D>::Zero());
    s.resize(n);
    return s;
}

// Density and pressure only (the state a neighbour's ghost needs refreshed).
template <int D>
Bytes packDensityPressure(const ParticleSet<D>& s, const std::vector<std::uint32_t>& idx) {
    Bytes b;
    b.reserve(idx.size() * 2 * sizeof(Real));
    for (auto k : idx) { buffer::put(b, s.rho[k]); buffer::put(b, s.p[k]); }
    return b;
}
template <int D>
void unpackDensityPressure(const Bytes& b, ParticleSet<D>& s, std::size_t first, std::size_t n) {
    if (b.size() != n * 2 * sizeof(Real)) throw std::runtime_error("ghost refresh: size mismatch");
    buffer::Reader r(b);
    for (std::size_t k = first; k < first + n; ++k) { s.rho[k] = r.get<Real>(); s.p[k] = r.get<Real>(); }
}

}  // namespace sph
