#pragma once
// Water in a moving soil (issue 13): the liquid of SoilWaterModel and the
// skeleton of GranularModel, advanced together by one kick-drift-kick with
// the same step and coupled two ways (CouplingLoops.hpp, docs/theory.md
// "Water in a moving soil"):
//   half kick: the liquid relaxes towards the soil's velocity, the soil takes
//              the reaction of every drag impulse, pair by pair;
//   drift:     both phases;
//   soil:      stress and density (so its porosity) from the half-step velocity;
//   liquid:    porosity, drag rate, density, pressure, walls and forces,
//              with the soil's new positions and porosity;
//   soil:      stress divergence, gravity and -grad p/rho_s (the pore pressure);
//   half kick: as the first.
#include "sph/soil/GranularModel.hpp"
#include "sph/soil/SoilWaterModel.hpp"

#include <iomanip>
#include <sstream>

namespace sph {

template <int D, class K>
class CoupledSoilWaterModel : public StepModel<D> {
public:
    CoupledSoilWaterModel(SoilWaterModel<D, K> liquid, GranularModel<D, K> soil)
        : liquid_(std::move(liquid)), soil_(std::move(soil)) {
        liquid_.setMovingWalls(soil_.movingWalls());  // the soil's drift moves them, before the liquid's lists are checked
        liquid_.setConservativePoreForce(soil_.conservativePoreForce());
        liquid_.setPoreWaterContact(soil_.wallContactRange());
    }

    std::string describe() const override {
        return liquid_.describe() + "\n         moving soil coupled with the water (drag both ways, pore pressure)\n         " + soil_.describeAs("soil skeleton");
    }
    Real h() const override { return liquid_.h(); }
    Real kernelRadius() const override { return liquid_.kernelRadius(); }
    std::function<Real(Real)> kernelValue() const override { return liquid_.kernelValue(); }
    Real rho0() const override { return liquid_.rho0(); }
    Vec<D> gravity() const override { return liquid_.gravity(); }
    const Box<D>& domain() const override { return liquid_.domain(); }
    std::size_t integrated(const Particles<D>& p) const override { return p.liquid.size() + p.solid.size(); }
    // The two phases' own breakdowns, which the coupled one above only totals.
    std::string statistics() const override {
        std::ostringstream o;
        auto phases = [&o](const char* name, const Timers& t) {
            o << "Inside " << name << ":";
            for (const auto& [phase, s] : t.entries()) o << "  " << phase << " " << std::fixed << std::setprecision(2) << s << " s";
            o << "\n";
        };
        phases("liquid, coupled kick", liquid_.timers());
        phases("soil", soil_.timers());
        return liquid_.statistics() + soil_.statistics() + o.str();
    }

    void initialise(Particles<D>& p, Real t, bool freshStart) override {
        // A geostatic start carries the buoyant weight; an undrained one shares
        // it with the pore water by the water's bulk modulus rho0 c0^2.
        const Real c0 = liquid_.soundSpeed();
        soil_.setPoreWater(p.liquid.x, liquid_.rho0(), liquid_.rho0() * c0 * c0);
        soil_.initialise(p, t, freshStart);
        if (freshStart) {  // the pore water's share, on the fill's (hydrostatic) pressure, which the liquid starts from
            const auto u = soil_.undrainedExcess(p.solid, p.liquid.x);
            for (std::size_t j = 0; j < u.size(); ++j) p.liquid.p[j] += u[j];
        }
        liquid_.initialise(p, t, freshStart);
        if (!freshStart) return;  // the time folder holds the accelerations and the soil's pore force
        liquid_.poreAcceleration(p, soil_.soilShares(p.solid), soil_.poreAcceleration());
        soil_.forces(p);
    }

    StepLimit stableStep(const Particles<D>& p) const override {
        const StepLimit a = liquid_.stableStep(p), b = soil_.stableStep(p);
        return a.dt <= b.dt ? a : b;
    }
    void setMaxCo(Real c) {
        liquid_.setMaxCo(c);
        soil_.setMaxCo(c);
    }

    void step(Particles<D>& p, Real time, Real dt, long index, StepReport<D>& rep) override {
        const Real half = Real(0.5) * dt;
        kick(p, half);
        {
            typename Timers::Scope t(this->timers_, "integration");
            liquid_.drift(p, dt, rep);
            if (rep.nonFinite) return;
        }
        {
            typename Timers::Scope t(this->timers_, "soil");
            soil_.drift(p, time, dt, index, rep, false);
            if (rep.nonFinite) return;
            liquid_.followSoil(soil_.renumbering());
            soil_.advanceStress(p, dt);
        }
        {
            typename Timers::Scope t(this->timers_, "liquid");
            liquid_.update(p, dt, index);
        }
        {
            typename Timers::Scope t(this->timers_, "soil");
            liquid_.poreAcceleration(p, soil_.stepShares(), soil_.poreAcceleration());
            soil_.forces(p);
        }
        kick(p, half);
        liquid_.finishStep(p);
        soil_.finishStep(p.solid);
    }

    // What the soil and the water exert on each body, together.
    std::vector<BodyLoad<D>> wallLoads(const Particles<D>& p, Real t) const override {
        return soil_.wallLoads(p, t, liquid_.wallForces(p));
    }

private:
    // Both phases' half kick: the liquid's first (its drag impulses), then the soil's with their reaction.
    void kick(Particles<D>& p, Real tau) {
        typename Timers::Scope t(this->timers_, "coupled kick");
        liquid_.kickLiquid(p, tau);
        liquid_.kickSoil(p, tau);  // the soil's, with the reaction of the liquid's drag impulses
    }

    SoilWaterModel<D, K> liquid_;
    GranularModel<D, K> soil_;
};

}  // namespace sph
