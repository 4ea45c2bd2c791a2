// KozenyCarman: K(n) = K0 [n^3/(1 - n)^2] / [n0^3/(1 - n0)^2], from a
// reference pair (n0, K0) of the same sand (Carman 1937; grain size and shape
// held fixed): compaction closes the pores and slows the flow, dilation opens
// them. It replaces the filled hydraulicConductivity.
#include "sph/dictionary/Dictionary.hpp"
#include "sph/soil/ConductivityLaw.hpp"

#include <sstream>

namespace sph {

namespace {

class KozenyCarman final : public ConductivityLaw {
public:
    explicit KozenyCarman(const Dictionary& d) {
        d.checkKeys({"type", "n0", "K0"});
        n0_ = d.getInRange("n0", 0.01, 0.99);
        K0_ = d.getInRange("K0", 1e-12, 1);
        ref_ = shape(n0_);
    }
    void conductivities(const Real* n, const Real*, Real* K, std::size_t count) const override {
        for (std::size_t i = 0; i < count; ++i) K[i] = K0_ * shape(n[i]) / ref_;
    }
    std::string describe() const override {
        std::ostringstream o;
        o << "Kozeny-Carman (n0 " << n0_ << ", K0 " << K0_ << " m/s)";
        return o.str();
    }

private:
    static Real shape(Real n) { return n * n * n / ((1 - n) * (1 - n)); }
    Real n0_ = 0.4, K0_ = 1e-3, ref_ = 1;
};

const ConductivityLawSelection::Add<KozenyCarman> registered("KozenyCarman");

}  // namespace

}  // namespace sph
