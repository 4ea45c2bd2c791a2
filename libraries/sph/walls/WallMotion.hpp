#pragma once
// How a wall body moves: a registered type in its own file under wallMotions/
// (or a plugin library), selected by `type` in a body's entry of
// constant/wallMotion. A motion is a function of time, so the wall's state at
// any t is exact (no integration error, and a restart lands where an
// uninterrupted run is).
#include "sph/core/RunTimeSelection.hpp"
#include "sph/walls/RigidMotion.hpp"

#include <string>

namespace sph {

class Dictionary;

template <int D>
class WallMotion {
public:
    virtual ~WallMotion() = default;
    virtual RigidMotion<D> at(Real t) const = 0;  // identity at t = 0
    virtual bool moves() const { return true; }   // false: the solver moves nothing
    virtual std::string describe() const = 0;
};

template <int D>
using WallMotionSelection = RunTimeSelection<WallMotion<D>, const Dictionary&>;
extern template class RunTimeSelection<WallMotion<2>, const Dictionary&>;
extern template class RunTimeSelection<WallMotion<3>, const Dictionary&>;

// Registers T<2> and T<3> under one name (as addFunctionObject does).
template <template <int> class T>
bool addWallMotion(const std::string& name) {
    WallMotionSelection<2>::template Add<T<2>> a2(name);
    WallMotionSelection<3>::template Add<T<3>> a3(name);
    return true;
}

// The rotation axis of a 3D motion (`axis`, normalised), or z in 2D, where an
// axis other than (0 0 1) is an error.
template <int D>
Vec3 readAxis(const Dictionary& d);

// A table ((t y) ...) of increasing times, linear between them and held
// constant beyond its ends (`value`), with its exact integral from 0.
class TimeTable {
public:
    TimeTable() = default;
    TimeTable(const Dictionary& d, const std::string& key, std::size_t columns);
    std::size_t columns() const { return cols_; }
    Real value(Real t, std::size_t c) const;
    Real slope(Real t, std::size_t c) const;
    Real integral(Real t, std::size_t c) const;  // int_0^t value

private:
    Real primitive(Real t, std::size_t c) const;  // int_{t_first}^t value
    std::vector<Real> t_;
    std::vector<std::vector<Real>> y_;
    std::size_t cols_ = 0;
};

}  // namespace sph
