// Dictionary parser with #include and $macro handling, typed access to every
// entry, and the round trip toString() -> parse -> equal.
#include "FuzzTargets.hpp"

#include "sph/dictionary/Dictionary.hpp"
#include "sph/dictionary/InputError.hpp"

#include <functional>

namespace sph::fuzz {

namespace {

template <class T>
void tryGet(const Dictionary& d, const std::string& k) {
    try {
        (void)d.get<T>(k);
    } catch (const InputError&) {
    }
}

void walk(const Dictionary& d, int depth) {
    if (depth > 32) return;
    for (const auto& k : d.keys()) {
        (void)d.lineOf(k);
        if (d.isDict(k)) {
            walk(d.subDict(k), depth + 1);
            continue;
        }
        tryGet<double>(d, k);
        tryGet<int>(d, k);
        tryGet<long>(d, k);
        tryGet<bool>(d, k);
        tryGet<std::string>(d, k);
        tryGet<std::vector<double>>(d, k);
        tryGet<std::vector<std::string>>(d, k);
        tryGet<std::vector<std::vector<double>>>(d, k);
        tryGet<Eigen::Vector3d>(d, k);
        try {
            (void)d.getInRange(k, -1, 1);
        } catch (const InputError&) {
        }
        (void)d.valueText(k);
    }
}

}  // namespace

int dictionary(const std::uint8_t* data, std::size_t size) {
    const std::string path = writeInput("dict", data, size);
    Dictionary d;
    try {
        d = Dictionary::fromFile(path);
    } catch (const InputError&) {
        return 0;
    }
    walk(d, 0);
    // What the toolkit writes (sphDictionary -set) must read back as the same dictionary.
    const std::string text = d.toString();
    Dictionary back;
    try {
        back = Dictionary::fromString(text, "roundTrip");
    } catch (const InputError&) {
        __builtin_trap();  // written text that does not parse
    }
    if (back != d) __builtin_trap();
    return 0;
}

}  // namespace sph::fuzz

SPH_FUZZ_ENTRY(dictionary)
