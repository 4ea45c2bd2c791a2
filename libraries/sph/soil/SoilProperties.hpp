#pragma once
// constant/soilProperties: which of the paper's modifications a case uses.
#include "sph/core/Types.hpp"
#include "sph/soil/ConductivityLaw.hpp"
#include "sph/soil/DragLaw.hpp"
#include "sph/soil/UnsaturatedSoil.hpp"

#include <memory>
#include <string>

namespace sph {

class Dictionary;

struct SoilProperties {
    // Modification 1 (eq. 6): the liquid's EOS sees the intrinsic density rho/n and
    // its pressure acceleration carries the factor n ("improved"); "previous" is
    // the model without it (liquid packs to rho0 inside the soil).
    bool porosityCorrection = true;
    // h_i = smoothingLength (m_i/rho_i)^(1/D): keeps ~30 neighbours where the
    // liquid is spread thin in low-porosity soil (issue target at n = 0.1).
    bool adaptiveSmoothing = true;
    Real maxSmoothingRatio = 4;  // cap of h_i / (smoothingLength dp)
    Real minPorosity = 0.02;     // floor of the porosity field (guards rho/n)
    UnsaturatedSoil unsaturated; // modifications 3 and 4 (off by default)
    // Seepage drag law, `drag { type ...; }`; never null after read(): darcy unless the case names one.
    std::shared_ptr<const DragLaw> drag;
    bool nonlinearDrag() const { return drag && !drag->linear(); }
    // K against porosity, `conductivity { type ...; }`; never null after read(): constant (as filled) by default.
    std::shared_ptr<const ConductivityLaw> conductivity;

    static SoilProperties read(const Dictionary& d);
    std::string summary() const;
};

}  // namespace sph
