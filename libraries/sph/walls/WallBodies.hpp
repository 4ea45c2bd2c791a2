#pragma once
// The case's wall bodies (constant/wallMotion): which wall particles form
// each body (the `body` field that sphFill writes from a region's
// `fields { body N; }`), how each moves, and the loads on them.
//
//   rotor { body 1; type rotating; origin (0 0); omega 2; }
//
// Without the file every wall is fixed and nothing here runs. A moving body's
// particles keep their reference positions (fields referenceX/Y/Z, the
// positions at t = 0), so the state at any t comes from the motion itself.
#include "sph/particles/ParticleSet.hpp"
#include "sph/walls/BodyLoad.hpp"
#include "sph/walls/WallMotion.hpp"

#include <memory>
#include <string>
#include <vector>

namespace sph {

template <int D>
class WallBodies {
public:
    // constant/wallMotion of the case, if present.
    static WallBodies read(const std::string& caseDir);

    bool moving() const { return moving_; }
    bool empty() const { return bodies_.empty(); }

    // Finds each wall particle's body and, on a fresh start, stores the
    // reference positions; then places the walls at time t.
    void attach(ParticleSet<D>& wall, Real t, bool freshStart);
    // Finds each particle's body again, for another set of the same walls (a
    // parallel run's share of them; attach checked the bodies on the whole set).
    void reindex(const ParticleSet<D>& wall);
    // Positions, velocities and accelerations of the moving walls at time t.
    void move(ParticleSet<D>& wall, Real t) const;
    // Sums the per-particle forces on the walls into each body's load at time t.
    std::vector<BodyLoad<D>> loads(const ParticleSet<D>& wall, const std::vector<Vec<D>>& force, Real t) const;
    std::string describe() const;

private:
    struct Body {
        std::string name;
        int id = 0;
        std::shared_ptr<const WallMotion<D>> motion;
        int line = 0;
    };
    std::string file_;
    std::vector<Body> bodies_;
    std::vector<int> bodyOf_;  // per wall particle: index into bodies_, or -1
    bool moving_ = false;
};

}  // namespace sph
