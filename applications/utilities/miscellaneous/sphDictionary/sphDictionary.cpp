// sphDictionary: prints, queries and edits an OpenFOAM-style dictionary from
// the command line (like foamDictionary), e.g. for parameter sweeps in scripts.
#include "DictionaryEntry.hpp"

#include "sph/app/Arguments.hpp"

#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

namespace fs = std::filesystem;
namespace po = boost::program_options;

namespace {

bool usesInclude(const std::string& file) {
    std::ifstream in(file);
    std::stringstream s;
    s << in.rdbuf();
    return s.str().find("#include") != std::string::npos;
}

}  // namespace

int main(int argc, char** argv) {
    return sph::guardedMain([&] {
        std::string file, entry, setValue;
        bool valueOnly = false, remove = false, keywords = false;
        po::options_description extra("sphDictionary");
        extra.add_options()
            ("file", po::value<std::string>(&file), "the dictionary file (positional; relative to -case)")
            ("entry", po::value<std::string>(&entry), "select the entry a/b/c ('/' separates sub-dictionaries)")
            ("value", po::bool_switch(&valueOnly), "print only the value of -entry")
            ("set", po::value<std::string>(&setValue), "set -entry to this value (created if missing), in place")
            ("remove", po::bool_switch(&remove), "remove -entry, in place")
            ("keywords", po::bool_switch(&keywords), "list the keywords (of -entry, if given)");
        po::positional_options_description pos;
        pos.add("file", 1);
        const auto args = sph::parseArguments(argc, argv,
            "sphDictionary FILE [-entry a/b] [-value] [-set VALUE] [-remove] [-keywords]\n"
            "Prints the dictionary, one entry ('key value;'), its value, or its keywords, or edits the file in\n"
            "place. Edits rewrite the file in the standard layout: comments are dropped, #include and $macros\n"
            "are written out expanded.", extra, &pos);
        if (!args) return 0;
        const bool set = args->vm.count("set") != 0;
        if (file.empty()) throw sph::InputError("sphDictionary: no dictionary file given (see sphDictionary -help)");
        if ((set || remove) && entry.empty()) throw sph::InputError("sphDictionary: -set and -remove need -entry");
        if (set && remove) throw sph::InputError("sphDictionary: give either -set or -remove, not both");
        if ((set || remove) && (valueOnly || keywords))
            throw sph::InputError("sphDictionary: -value and -keywords only read; do not combine them with -set/-remove");
        if (valueOnly && (entry.empty() || keywords)) throw sph::InputError("sphDictionary: -value needs -entry (and no -keywords)");
        if (fs::path(file).is_relative() && args->caseDir != ".") file = (fs::path(args->caseDir) / file).string();

        sph::Dictionary d = sph::Dictionary::fromFile(file);
        std::string leaf;
        if (set || remove) {
            // -set creates missing sub-dictionaries; -remove needs the entry.
            if (set) {
                d.set(entry, setValue);
            } else {
                sph::parentOf(d, entry, file, true, leaf);
                d.remove(entry);
            }
            if (usesInclude(file)) std::cerr << "Note: " << file << " used #include; the included entries are now inline\n";
            sph::writeDictionaryFile(d, file);
            return 0;
        }
        if (keywords) {
            const sph::Dictionary* target = &d;
            if (!entry.empty()) {
                const sph::Dictionary& parent = sph::parentOf(d, entry, file, true, leaf);
                if (!parent.isDict(leaf)) throw sph::InputError("entry '" + entry + "' in '" + file + "' is a value, not a sub-dictionary");
                target = &parent.subDict(leaf);
            }
            for (const auto& k : target->keys()) std::cout << k << "\n";
            return 0;
        }
        if (entry.empty()) {
            std::cout << d.toString();
            return 0;
        }
        const sph::Dictionary& parent = sph::parentOf(d, entry, file, true, leaf);
        const std::string text = parent.valueText(leaf);
        if (valueOnly) std::cout << text << "\n";
        else if (parent.isDict(leaf)) std::cout << leaf << "\n" << text << "\n";
        else std::cout << leaf << " " << text << ";\n";
        return 0;
    });
}
