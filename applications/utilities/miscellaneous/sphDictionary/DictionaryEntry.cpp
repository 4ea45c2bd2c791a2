#include "DictionaryEntry.hpp"

#include <filesystem>
#include <fstream>

namespace sph {

namespace {

std::string available(const Dictionary& d) {
    std::string s;
    for (const auto& k : d.keys()) s += (s.empty() ? "" : ", ") + k;
    return s.empty() ? "none" : s;
}

}  // namespace

const Dictionary& parentOf(const Dictionary& root, const std::string& path, const std::string& file,
                           bool leafMustExist, std::string& leaf) {
    if (path.empty()) throw InputError("empty entry path");
    const Dictionary* d = &root;
    std::string done;
    std::size_t start = 0;
    while (true) {
        const std::size_t slash = path.find('/', start);
        const std::string part = path.substr(start, slash == std::string::npos ? std::string::npos : slash - start);
        if (part.empty()) throw InputError("invalid entry path '" + path + "': empty component");
        const std::string where = done.empty() ? "the top level" : "'" + done + "'";
        if (slash == std::string::npos) {
            if (leafMustExist && !d->found(part))
                throw InputError("entry '" + path + "' not found in '" + file + "'; keys at " + where + ": " + available(*d));
            leaf = part;
            return *d;
        }
        if (!d->found(part))
            throw InputError("entry '" + path + "' not found in '" + file + "'; keys at " + where + ": " + available(*d));
        if (!d->isDict(part))
            throw InputError("entry '" + path + "' in '" + file + "': '" + (done.empty() ? part : done + "/" + part) +
                             "' is a value, not a sub-dictionary");
        d = &d->subDict(part);
        done += (done.empty() ? "" : "/") + part;
        start = slash + 1;
    }
}

void writeDictionaryFile(const Dictionary& d, const std::string& file) {
    const std::string tmp = file + ".sphDictionary.tmp";
    {
        std::ofstream out(tmp, std::ios::binary);
        out << d.toString();
        out.flush();
        if (!out) throw InputError("cannot write '" + tmp + "' (disk full or no permission?)");
    }
    std::error_code ec;
    std::filesystem::rename(tmp, file, ec);
    if (ec) {
        std::filesystem::remove(tmp);
        throw InputError("cannot replace '" + file + "': " + ec.message());
    }
}

}  // namespace sph
