#pragma once
// The law that a sub-dictionary `key { type <name>; ... }` of
// constant/soilProperties names: shared by that file's law families, so that
// they read, default and fail alike.
#include "sph/core/RunTimeSelection.hpp"
#include "sph/dictionary/Dictionary.hpp"

#include <memory>
#include <string>

namespace sph {

// `fallback` when the entry is absent; an unknown name lists every registered
// law (plugins' included); a plain value instead of a sub-dictionary is an error.
template <class Base>
std::shared_ptr<const Base> readLaw(const Dictionary& d, const std::string& key, const std::string& fallback) {
    using Selection = RunTimeSelection<Base, const Dictionary&>;
    if (const Dictionary* p = d.subDictPtr(key)) return Selection::make(p->getWord("type", Selection::names()), *p);
    if (d.found(key)) {
        std::string names;
        for (const auto& n : Selection::names()) names += (names.empty() ? "" : ", ") + n;
        d.fail(key, "expected a sub-dictionary { type " + fallback + "; ... }; registered types: " + names);
    }
    return Selection::make(fallback, Dictionary::fromString("type " + fallback + ";", d.fileName()));
}

}  // namespace sph
