#pragma once
// Run-time selection, as OpenFOAM's addToRunTimeSelectionTable: each type of a
// model family registers itself by name from its own file, so adding a type,
// built in or in a plugin library loaded with `libs (...)`, edits no central
// list. A family is RunTimeSelection<Base, constructor arguments...>; its header
// declares `extern template class` and one library file instantiates it, so the
// library and every plugin share one table.
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace sph {

// Names registered twice in any family (the first registration is kept).
// Throwing during static initialisation would abort the program, so the
// library loader (app/Libraries.hpp) checks this after each library and the
// tests check it for the built-in types.
std::vector<std::string>& runTimeSelectionDuplicates();

template <class Base, class... Args>
class RunTimeSelection {
public:
    using Constructor = std::function<std::unique_ptr<Base>(Args...)>;
    using Table = std::map<std::string, Constructor>;

    static Table& table() {
        static Table t;
        return t;
    }
    static bool add(const std::string& name, Constructor c) {
        if (!table().emplace(name, std::move(c)).second) runTimeSelectionDuplicates().push_back(name);
        return true;
    }

    // `static const RunTimeSelection<...>::Add<MyType> add("myType");` in the
    // type's own file registers it.
    template <class T>
    struct Add {
        explicit Add(const std::string& name) {
            RunTimeSelection::add(name, [](Args... a) { return std::unique_ptr<Base>(new T(std::forward<Args>(a)...)); });
        }
    };

    static bool has(const std::string& name) { return table().count(name) > 0; }
    static std::vector<std::string> names() {
        std::vector<std::string> n;
        for (const auto& e : table()) n.push_back(e.first);
        return n;
    }
    // The caller has checked the name (Dictionary::getWord with names()), so an
    // unknown one here is a programming error: std::out_of_range.
    static std::unique_ptr<Base> make(const std::string& name, Args... a) {
        return table().at(name)(std::forward<Args>(a)...);
    }
};

}  // namespace sph
