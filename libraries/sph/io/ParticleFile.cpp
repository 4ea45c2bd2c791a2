#include "sph/io/ParticleFile.hpp"

#include "sph/dictionary/Dictionary.hpp"
#include "sph/dictionary/InputError.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iomanip>
#include <limits>
#include <sstream>

namespace sph {

namespace {

Phase phaseFromName(const std::string& n, const Dictionary& d) {
    if (n == "liquid") return Phase::liquid;
    if (n == "solid") return Phase::solid;
    if (n == "wall") return Phase::wall;
    d.fail("object", "unknown phase '" + n + "'; valid choices are: liquid, solid, wall");
}

// Splits the text before the "data" line from the payload that follows it.
std::string readHeaderText(std::istream& in, const std::string& path) {
    std::string header, line;
    while (std::getline(in, line)) {
        if (line == "data") return header;
        header += line + '\n';
    }
    throw InputError("particle file has no 'data' line: the file is truncated or not a particle file", path, 0);
}

struct FieldSpec {
    std::string name;
    std::string kind;  // label | scalar | vector
};

std::vector<FieldSpec> parseFields(const Dictionary& d) {
    std::vector<FieldSpec> out;
    for (const auto& s : d.get<std::vector<std::string>>("fields")) {
        const auto c = s.find(':');
        if (c == std::string::npos) d.fail("fields", "entry '" + s + "' lacks its kind (name:label|scalar|vector)");
        FieldSpec f{s.substr(0, c), s.substr(c + 1)};
        if (f.kind != "label" && f.kind != "scalar" && f.kind != "vector")
            d.fail("fields", "field '" + f.name + "' has unknown kind '" + f.kind + "'; valid choices are: label, scalar, vector");
        out.push_back(f);
    }
    return out;
}

ParticleFileHeader headerFrom(const Dictionary& d) {
    ParticleFileHeader h;
    h.dimension = d.get<int>("dimension");
    if (h.dimension != 2 && h.dimension != 3) d.fail("dimension", "must be 2 or 3");
    h.count = d.get<std::size_t>("count");
    h.spacing = d.getPositive("spacing");
    const auto& ff = d.subDict("FoamFile");
    h.format = ff.getWord("format", {"ascii", "binary"});
    h.phase = phaseFromName(ff.get<std::string>("object"), ff);
    return h;
}

}  // namespace

ParticleFileHeader readParticleHeader(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError("cannot open particle file '" + path + "'", path, 0);
    return headerFrom(Dictionary::fromString(readHeaderText(in, path), path));
}

template <int D>
void writeParticleFile(const std::string& path, ParticleSet<D>& set, Real spacing, bool binary) {
    std::ofstream out(path, std::ios::binary);
    if (!out) throw InputError("cannot write particle file '" + path + "'", path, 0);
    std::ostringstream fields;
    auto lab = [&](const std::string& n, auto&) { fields << ' ' << n << ":label"; };
    auto sca = [&](const std::string& n, auto&) { fields << ' ' << n << ":scalar"; };
    auto vec = [&](const std::string& n, auto&) { fields << ' ' << n << ":vector"; };
    set.forEachStoredField(sca, vec, lab);

    out << "FoamFile\n{\n    version     2.0;\n    format      " << (binary ? "binary" : "ascii")
        << ";\n    class       particleSet;\n    object      " << phaseName(set.phase) << ";\n}\n"
        << "dimension   " << D << ";\ncount       " << set.size() << ";\n"
        << "spacing     " << std::setprecision(17) << spacing << ";\n"
        << "fields      (" << fields.str() << " );\ndata\n";

    const std::size_t N = set.size();
    if (binary) {
        // Column-major blocks: one contiguous array per field, native byte order (x86: little-endian).
        auto lb = [&](const std::string&, std::vector<Label>& f) { out.write(reinterpret_cast<const char*>(f.data()), N * sizeof(Label)); };
        auto sb = [&](const std::string&, std::vector<Real>& f) { out.write(reinterpret_cast<const char*>(f.data()), N * sizeof(Real)); };
        auto vbk = [&](const std::string&, std::vector<Vec<D>>& f) { out.write(reinterpret_cast<const char*>(f.data()), N * sizeof(Vec<D>)); };
        set.forEachStoredField(sb, vbk, lb);
    } else {
        // Row per particle, %.17g so that a restart from ascii is bit-exact.
        std::vector<std::vector<Label>*> L;
        std::vector<std::vector<Real>*> S;
        std::vector<std::vector<Vec<D>>*> V;
        std::vector<char> kinds;
        set.forEachStoredField([&](const std::string&, std::vector<Real>& f) { S.push_back(&f); kinds.push_back('s'); },
                               [&](const std::string&, std::vector<Vec<D>>& f) { V.push_back(&f); kinds.push_back('v'); },
                               [&](const std::string&, std::vector<Label>& f) { L.push_back(&f); kinds.push_back('l'); });
        char buf[40];
        std::string row;
        for (std::size_t i = 0; i < N; ++i) {
            row.clear();
            std::size_t il = 0, is = 0, iv = 0;
            for (char k : kinds) {
                if (k == 'l') { std::snprintf(buf, sizeof buf, "%lld ", static_cast<long long>((*L[il++])[i])); row += buf; }
                else if (k == 's') { std::snprintf(buf, sizeof buf, "%.17g ", (*S[is++])[i]); row += buf; }
                else { const auto& x = (*V[iv++])[i]; for (int d = 0; d < D; ++d) { std::snprintf(buf, sizeof buf, "%.17g ", x[d]); row += buf; } }
            }
            row.back() = '\n';
            out << row;
        }
    }
    if (!out) throw InputError("failed while writing particle file '" + path + "' (disk full?)", path, 0);
}

template <int D>
ParticleFileHeader readParticleFile(const std::string& path, ParticleSet<D>& set) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError("cannot open particle file '" + path + "'", path, 0);
    const std::string headerText = readHeaderText(in, path);
    const Dictionary d = Dictionary::fromString(headerText, path);
    const ParticleFileHeader h = headerFrom(d);
    if (h.dimension != D)
        d.fail("dimension", "is " + std::to_string(h.dimension) + " but the case is " + std::to_string(D) + "D");
    const auto specs = parseFields(d);
    const int dataLine = static_cast<int>(std::count(headerText.begin(), headerText.end(), '\n')) + 1;

    set.phase = h.phase;
    for (const auto& f : specs)
        if (f.kind == "scalar" && f.name != "density" && f.name != "mass" && f.name != "pressure") set.addField(f.name);
    set.resize(h.count);
    const std::size_t N = h.count;

    // Looks a field up by name and kind, so the file's column order is free.
    auto bad = [&](const std::string& msg) { throw InputError(msg, path, dataLine); };
    std::vector<Real*> sPtr; std::vector<Vec<D>*> vPtr; std::vector<Label*> lPtr;
    std::map<std::string, std::vector<Real>*> sMap; std::map<std::string, std::vector<Vec<D>>*> vMap; std::map<std::string, std::vector<Label>*> lMap;
    set.forEachStoredField([&](const std::string& n, std::vector<Real>& f) { sMap[n] = &f; },
                           [&](const std::string& n, std::vector<Vec<D>>& f) { vMap[n] = &f; },
                           [&](const std::string& n, std::vector<Label>& f) { lMap[n] = &f; });
    for (const char* required : {"id", "position", "mass"}) {
        bool found = false;
        for (const auto& f : specs) found |= f.name == required;
        if (!found) d.fail("fields", std::string("required field '") + required + "' is missing");
    }
    if (h.format == "binary") {
        for (const auto& f : specs) {
            char* dst = nullptr; std::size_t bytes = 0;
            if (f.kind == "label") { auto it = lMap.find(f.name); if (it == lMap.end()) bad("unknown label field '" + f.name + "'"); dst = reinterpret_cast<char*>(it->second->data()); bytes = N * sizeof(Label); }
            else if (f.kind == "scalar") { dst = reinterpret_cast<char*>(sMap.at(f.name)->data()); bytes = N * sizeof(Real); }
            else { auto it = vMap.find(f.name); if (it == vMap.end()) bad("unknown vector field '" + f.name + "'"); dst = reinterpret_cast<char*>(it->second->data()); bytes = N * sizeof(Vec<D>); }
            in.read(dst, static_cast<std::streamsize>(bytes));
            if (!in) bad("binary data ends early in field '" + f.name + "' (truncated file)");
        }
    } else {
        std::vector<std::pair<char, void*>> cols;
        for (const auto& f : specs) {
            if (f.kind == "label") { auto it = lMap.find(f.name); if (it == lMap.end()) bad("unknown label field '" + f.name + "'"); cols.push_back({'l', it->second}); }
            else if (f.kind == "scalar") cols.push_back({'s', sMap.at(f.name)});
            else { auto it = vMap.find(f.name); if (it == vMap.end()) bad("unknown vector field '" + f.name + "'"); cols.push_back({'v', it->second}); }
        }
        std::string line;
        for (std::size_t i = 0; i < N; ++i) {
            if (!std::getline(in, line))
                throw InputError("expected " + std::to_string(N) + " particle rows, found " + std::to_string(i), path, dataLine + int(i));
            const char* s = line.c_str();
            char* end = nullptr;
            // A label is a whole number a 64-bit integer holds (converting 1.7e19 is undefined behaviour: the fuzzer found it).
            auto label = [&](double v, int lineNo) {
                constexpr double lo = -9223372036854775808.0, hi = 9223372036854775808.0;  // -2^63, 2^63
                if (!(v >= lo && v < hi) || v != std::floor(v))
                    throw InputError("a label (id) must be a whole number within +-9.2e18, got " + std::to_string(v), path, lineNo);
                return static_cast<Label>(v);
            };
            auto num = [&]() {
                const double v = std::strtod(s, &end);
                if (end == s) throw InputError("row has too few values or a non-number", path, dataLine + int(i) + 1);
                s = end;
                return v;
            };
            for (auto& [k, ptr] : cols) {
                if (k == 'l') (*static_cast<std::vector<Label>*>(ptr))[i] = label(num(), dataLine + int(i) + 1);
                else if (k == 's') (*static_cast<std::vector<Real>*>(ptr))[i] = num();
                else { auto& x = (*static_cast<std::vector<Vec<D>>*>(ptr))[i]; for (int dd = 0; dd < D; ++dd) x[dd] = num(); }
            }
        }
    }
    for (std::size_t i = 0; i < N; ++i)
        if (!(set.m[i] > 0)) throw InputError("particle " + std::to_string(set.id[i]) + " has non-positive mass", path, dataLine);
    return h;
}

template void writeParticleFile<2>(const std::string&, ParticleSet<2>&, Real, bool);
template void writeParticleFile<3>(const std::string&, ParticleSet<3>&, Real, bool);
template ParticleFileHeader readParticleFile<2>(const std::string&, ParticleSet<2>&);
template ParticleFileHeader readParticleFile<3>(const std::string&, ParticleSet<3>&);

}  // namespace sph
