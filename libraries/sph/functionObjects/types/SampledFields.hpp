#pragma once
// The `fields (pressure density velocity ...)` of probes and lineSample, and
// their Shepard-normalised SPH interpolation over the liquid particles:
//     f(x) = sum_j f_j W(|x - x_j|) V_j / sum_j W(|x - x_j|) V_j,  V_j = m_j / rho_j.
// A point with no liquid particle within the kernel radius gets NaN.
// Field names are those of the particle files: pressure, density, velocity
// (D components) or any extra scalar field of the liquid (checked when sampled).
#include "sph/functionObjects/FunctionObject.hpp"
#include "sph/functionObjects/types/LiquidCells.hpp"

#include <string>
#include <vector>

namespace sph::fo {

template <int D>
class SampledFields {
public:
    explicit SampledFields(const Dictionary& d, const std::string& key = "fields");

    // Values per point: one per scalar field, D per vector field.
    std::size_t width() const;
    // Column names with units in sample order, "<field>[_<comp>]<tag>[unit]", e.g. velocity_x_0[m/s].
    std::vector<std::string> columns(const std::string& tag = "") const;

    // One sample's view: the cell list and the field arrays, bound once.
    class Sampler {
    public:
        Sampler(const SampledFields& fields, const SampleContext<D>& ctx);
        // Appends width() values at x.
        void sample(const Vec<D>& x, std::vector<Real>& out) const;

    private:
        struct Component {
            const std::vector<Real>* scalar = nullptr;
            const std::vector<Vec<D>>* vector = nullptr;
            int k = 0;
            Real at(std::size_t j) const { return scalar ? (*scalar)[j] : (*vector)[j][k]; }
        };
        std::function<Real(Real)> W_;
        LiquidCells<D> cells_;
        std::vector<Component> comps_;
    };

private:
    struct Field {
        std::string name;
        bool vector = false;
        std::string unit;  // "" for extra fields: their unit is unknown here
    };
    std::vector<Field> fields_;
    std::string file_;  // where `fields` was written, for a missing extra field
    int line_ = 0;
};

}  // namespace sph::fo
