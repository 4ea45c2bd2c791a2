#pragma once
// One dispatch per loop for the soil's liquid momentum: the pressure form,
// the suction's pull and the viscosity become template arguments of the pair
// loop, so the loop itself holds no branch on them.
#include "sph/soil/SoilLoops.hpp"
#include "sph/solver/Schemes.hpp"

#include <stdexcept>
#include <type_traits>

namespace sph::soil {

// fn(form, pull, viscosity) receives the three as integral constants. The
// suction's pull exists only in the volume form (the solver requires it).
template <class Fn>
void momentumDispatch(PressureForm form, bool suctionOn, Viscosity viscosity, Fn&& fn) {
    auto withViscosity = [&](auto f, auto pull) {
        switch (viscosity) {
            case Viscosity::laminar: fn(f, pull, std::integral_constant<Viscosity, Viscosity::laminar>{}); break;
            case Viscosity::artificial: fn(f, pull, std::integral_constant<Viscosity, Viscosity::artificial>{}); break;
            case Viscosity::laminarArtificial: fn(f, pull, std::integral_constant<Viscosity, Viscosity::laminarArtificial>{}); break;
            case Viscosity::laminarMonaghan: throw std::logic_error("laminarMonaghan with soil: the solver refuses it");
        }
    };
    switch (form) {
        case PressureForm::symmetric: withViscosity(std::integral_constant<PressureForm, PressureForm::symmetric>{}, std::false_type{}); break;
        case PressureForm::difference: withViscosity(std::integral_constant<PressureForm, PressureForm::difference>{}, std::false_type{}); break;
        case PressureForm::volume:
            if (suctionOn) withViscosity(std::integral_constant<PressureForm, PressureForm::volume>{}, std::true_type{});
            else withViscosity(std::integral_constant<PressureForm, PressureForm::volume>{}, std::false_type{});
            break;
    }
}

}  // namespace sph::soil
