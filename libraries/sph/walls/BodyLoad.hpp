#pragma once
// The load that the liquid puts on one wall body at one instant (wallForces).
#include "sph/walls/RigidMotion.hpp"

#include <string>

namespace sph {

template <int D>
struct BodyLoad {
    std::string name;                 // the constant/wallMotion entry, or body<N>
    int id = 0;                       // the wall particles' `body` field
    Vec<D> force = Vec<D>::Zero();    // [N] (2D: per metre of depth)
    Vec3 torque = Vec3::Zero();       // about the pivot [N m] (2D: z only, per metre)
    Vec<D> pivot = Vec<D>::Zero();
    Real power = 0;                   // force . v(pivot) + torque . omega [W]: what the drive delivers is -power
};

}  // namespace sph
