#pragma once
// The liquid's equation of state p(rho), rho the intrinsic density. A type is
// registered in its own file under equationsOfState/ (or a plugin library) and
// selected by `equationOfState { type <name>; ... }` in constant/liquidProperties
// (default tait). rho0 and the speed of sound c0 belong to the liquid and the
// time step, so every type gets them.
//
// The solvers call a type once per loop and thread share (core/ThreadShares.hpp),
// never per particle: a type derives from EquationOfStateOf<Eos>, whose loops
// inline Eos::pressureOf and Eos::densityOf, so a plugin EOS costs what the
// built-in one does.
#include "sph/core/RunTimeSelection.hpp"
#include "sph/core/Types.hpp"

#include <cstddef>
#include <string>

namespace sph {

class Dictionary;

class EquationOfState {
public:
    EquationOfState(Real rho0, Real c0) : rho0(rho0), c0(c0) {}
    virtual ~EquationOfState() = default;

    // p[i] = p(rho[i] / nEff[i]) for i < n; nEff null reads 1.
    virtual void pressures(const Real* rho, const Real* nEff, Real* p, std::size_t n) const = 0;
    // rho[i] = scale[i] * rho(p[i]) for i < n (the inverse; scale null reads 1).
    virtual void densities(const Real* p, const Real* scale, Real* rho, std::size_t n) const = 0;
    virtual Real pressure(Real rho) const = 0;  // one value (fill, checks, reports)
    virtual Real density(Real p) const = 0;
    virtual std::string describe() const = 0;

    const Real rho0;  // rest density [kg/m^3]: p(rho0) = 0
    const Real c0;    // speed of sound [m/s]: dp/drho at rho0 is c0^2
};

// Constructor arguments: the `equationOfState` sub-dictionary (the type checks
// its keywords), rho0 and c0.
using EquationOfStateSelection = RunTimeSelection<EquationOfState, const Dictionary&, Real, Real>;
extern template class RunTimeSelection<EquationOfState, const Dictionary&, Real, Real>;

// Eos provides `Real pressureOf(Real rho) const` and `Real densityOf(Real p) const`.
template <class Eos>
class EquationOfStateOf : public EquationOfState {
public:
    using EquationOfState::EquationOfState;
    void pressures(const Real* rho, const Real* nEff, Real* p, std::size_t n) const final {
        const Eos& e = static_cast<const Eos&>(*this);
        if (nEff)
            for (std::size_t i = 0; i < n; ++i) p[i] = e.pressureOf(rho[i] / nEff[i]);
        else
            for (std::size_t i = 0; i < n; ++i) p[i] = e.pressureOf(rho[i]);
    }
    void densities(const Real* p, const Real* scale, Real* rho, std::size_t n) const final {
        const Eos& e = static_cast<const Eos&>(*this);
        if (scale)
            for (std::size_t i = 0; i < n; ++i) rho[i] = scale[i] * e.densityOf(p[i]);
        else
            for (std::size_t i = 0; i < n; ++i) rho[i] = e.densityOf(p[i]);
    }
    Real pressure(Real rho) const final { return static_cast<const Eos&>(*this).pressureOf(rho); }
    Real density(Real p) const final { return static_cast<const Eos&>(*this).densityOf(p); }
};

}  // namespace sph
