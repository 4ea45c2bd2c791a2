#pragma once
// system/sphSchemes: the per-case numerical choices. Each choice is an enum
// here and becomes a template argument once per loop (see solver/Dispatch.hpp).
#include "sph/core/Types.hpp"

#include <string>
#include <vector>

namespace sph {

class Dictionary;

enum class DensityMethod { continuity, summation };
enum class DensityDiffusion { none, Molteni, Fourtakas };
// laminarMonaghan: the central (angular-momentum-conserving) laminar form of
// Monaghan (2005); liquid models only (MomentumLoop.hpp).
enum class Viscosity { laminar, artificial, laminarArtificial, laminarMonaghan };

struct Schemes {
    std::string kernel = "WendlandC2";
    // h = hCoeff dp. 1.5 with Wendland C2 makes the discrete gradient of a linear
    // field on the square lattice exact to 0.3 % (1.3 gives 2.6 %: check C1 fails).
    Real hCoeff = 1.5;
    DensityMethod density = DensityMethod::continuity;
    DensityDiffusion diffusion = DensityDiffusion::Fourtakas;
    Real delta = 0.1;                      // delta-SPH coefficient
    Viscosity viscosity = Viscosity::laminar;
    Real alpha = 0.0;                      // artificial viscosity coefficient
    std::string pressureGradient = "default";  // symmetric | difference | volume (soilWaterSph); default: the solver's own
    std::string wallModel = "Adami";
    std::string integrator = "kickDriftKick";
    Real viscousFactor = 0.125;            // dt <= viscousFactor h^2/nu
    Real forceFactor = 0.25;               // dt <= forceFactor sqrt(h/|a|max)
    int reorderInterval = 20;              // steps between cell-order sorts of the moving particles
    Real neighbourSkin = 0.1;              // Verlet skin of the liquid's neighbour list, a fraction of the support

    static Schemes read(const Dictionary& d, const std::vector<std::string>& kernelNames);
    std::string summary() const;
};

}  // namespace sph
