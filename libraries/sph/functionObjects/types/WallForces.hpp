#pragma once
// wallForces: the force and torque that the liquid puts on each wall body
// (constant/wallMotion's bodies, and body<N> for the other `body` values of
// the walls; "walls" when the walls carry no body field), from the same pair
// forces as the liquid's momentum equation, with the torque about the body's
// pivot (a rotating body's origin) and the power force . v + torque . omega
// that the liquid takes from the body (negative: the body drives the liquid).
//     loads { type wallForces; writeControl timeStep; writeInterval 10; }
// One row per sample: time, then per body Fx Fy [Fz] T (2D: Tz per metre of
// depth; 3D: Tx Ty Tz) and power. Only a solver has the pair forces: sphPostProcess refuses it.
#include "sph/functionObjects/FunctionObject.hpp"

namespace sph::fo {

template <int D>
class WallForces : public FunctionObject<D> {
public:
    static constexpr const char* typeName = "wallForces";
    WallForces(const std::string& name, const Dictionary& dict, const std::string& caseDir, const std::string& startTimeName);
    void execute(const SampleContext<D>& ctx, double t) override;
    bool usesWallLoads() const override { return true; }

private:
    std::vector<std::string> bodies_;  // the columns' bodies, fixed by the first sample
    std::string where_;
};

}  // namespace sph::fo
