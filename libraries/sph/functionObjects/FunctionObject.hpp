#pragma once
// Function objects: measurements selected in controlDict's `functions { }`,
// run during a solve and, by sphPostProcess, on saved time folders. Each writes
// postProcessing/<name>/<startTime>/<name>.dat (OpenFOAM layout).
#include "sph/neighbours/CellList.hpp"
#include "sph/particles/ParticleSet.hpp"
#include "sph/walls/BodyLoad.hpp"

#include <fstream>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace sph {

class Dictionary;

// What a measurement may use. Not a hot path: the kernel is a std::function.
template <int D>
struct SampleContext {
    const Particles<D>& particles;
    Real h = 0;              // smoothing length
    Real radius = 0;         // kernel support radius
    Real dp = 0;             // lattice spacing
    Real rho0 = 1000;
    Vec<D> g = Vec<D>::Zero();
    std::function<Real(Real)> W;
    // The liquid's load on each wall body (a solver's; empty in post-processing).
    std::function<std::vector<BodyLoad<D>>()> wallLoads = {};
};

template <int D>
class FunctionObject {
public:
    // dict is the function's own sub-dictionary; keys common to all:
    //   type <name>; writeControl timeStep|runTime|writeTime (default runTime if writeInterval given, else writeTime);
    //   writeInterval <seconds or steps>;
    FunctionObject(std::string name, const Dictionary& dict, const std::string& caseDir, const std::string& startTimeName);
    virtual ~FunctionObject() = default;

    const std::string& name() const { return name_; }
    // Whether to sample now (after a step ending at t with index, or at a solver write).
    bool due(double t, long index, bool writeTime);
    virtual void execute(const SampleContext<D>& ctx, double t) = 0;
    // Whether execute reads ctx.wallLoads (a parallel run sums them over the processes first).
    virtual bool usesWallLoads() const { return false; }

protected:
    // Opens postProcessing/<name>/<startTime>/<file> and writes the header line(s) once.
    std::ofstream& output(const std::string& header, const std::string& file = "");

    std::string name_;
    std::string dir_;

private:
    enum class Control { timeStep, runTime, writeTime } control_ = Control::writeTime;
    double interval_ = 0;
    double nextTime_ = -1;
    std::ofstream out_;
};

// Builds every entry of controlDict's `functions` (nullptr: none). Unknown
// types fail with the list of valid ones.
template <int D>
std::vector<std::unique_ptr<FunctionObject<D>>> makeFunctionObjects(const Dictionary* functions,
                                                                     const std::string& caseDir,
                                                                     const std::string& startTimeName);

std::vector<std::string> functionObjectTypes();

}  // namespace sph
