// multiMotion: the motions of the sub-dictionaries of `motions`, each applied
// after the one before (a paddle turning on a shaft that itself translates:
// rotating, then translating).
#include "sph/dictionary/Dictionary.hpp"
#include "sph/walls/WallMotion.hpp"

#include <memory>
#include <vector>

namespace sph {

namespace {

template <int D>
class MultiMotion final : public WallMotion<D> {
public:
    explicit MultiMotion(const Dictionary& d) {
        d.checkKeys({"type", "body", "motions"});
        const Dictionary& m = d.subDict("motions");
        for (const auto& k : m.keys()) {
            if (!m.isDict(k)) m.fail(k, "expected a sub-dictionary { type rotating; ... }");
            const Dictionary& s = m.subDict(k);
            parts_.push_back(WallMotionSelection<D>::make(s.getWord("type", WallMotionSelection<D>::names()), s));
        }
        if (parts_.empty()) d.fail("motions", "give at least one motion { type ...; }");
    }
    RigidMotion<D> at(Real t) const override {
        RigidMotion<D> m = parts_.front()->at(t);
        for (std::size_t k = 1; k < parts_.size(); ++k) m = RigidMotion<D>::compose(parts_[k]->at(t), m);
        return m;
    }
    std::string describe() const override {
        std::string s = "multiMotion (";
        for (std::size_t k = 0; k < parts_.size(); ++k) s += (k ? ", then " : "") + parts_[k]->describe();
        return s + ")";
    }

private:
    std::vector<std::unique_ptr<WallMotion<D>>> parts_;
};

const bool registered = addWallMotion<MultiMotion>("multiMotion");

}  // namespace

}  // namespace sph
