#pragma once
// A saturated soil case for soilWaterSph with a moving skeleton (issue 13):
// a layer on a floor (body 0) under still water, an optional paddle (body 1),
// written by writeCoupledCase; shared by the coupled-soil tests.
#include "../solver/CaseFixture.hpp"

#include "sph/io/ParticleFile.hpp"

#include <map>
#include <sstream>
#include <string>

namespace sph::test::coupled {


inline constexpr Real g0 = 9.81, rhoW = 1000, rhoS = 2650;

struct CoupledCase {
    Real dp = 0.002, width = 0.02;
    Real soilHeight = 0.04, waterHeight = 0.06;  // the water's top; soilHeight 0 for none
    Real soilWidth = 0;                           // the soil's width from x = 0 (and y = 0 in 3D; 0: the whole width)
    Real n = 0.4, K = 1e-3;
    bool periodicY = false;                       // a uniform mixture, no walls
    std::string waterVelocity = "(0 0)";
    Real endTime = 0.1, writeInterval = 0;
    std::string mobileSoil = "initialStress zero; damping 1000;";
    std::string law = "type linearElastic; E 1e6; nu 0.3;";
    std::string model = "improved";
    std::string wallMotion;    // constant/wallMotion (none when empty); the floor is body 0
    std::string paddle;        // a wall region inside the soil, body 1 (none when empty): "min (..); max (..);"
    std::string functions;     // controlDict's functions { } (none when empty)
    std::string schemes;       // more sphSchemes entries
    bool threeD = false;       // a 3D column, width x width across (periodic in x and y), up along z
};

inline void writeCoupledCase(const TempDir& c, const CoupledCase& k) {
    std::ostringstream fill;
    fill.precision(17);
    // Corners of a layer from height a to b over the whole width (2D: x; 3D: x and y).
    auto at = [&](Real x, Real z) {
        std::ostringstream o;
        o.precision(17);
        o << "(" << x << " ";
        if (k.threeD) o << x << " ";
        o << z << ")";
        return o.str();
    };
    fill << header("fillDict") << "dimension " << (k.threeD ? 3 : 2) << ";\ndp " << k.dp << ";\nregions\n{\n";
    if (!k.periodicY)
        fill << "    floor { shape box; min " << at(0, -4 * k.dp) << "; max " << at(k.width, 0) << "; phase wall; mode fill; fields { body 0; } }\n";
    fill << "    soil { shape box; min " << at(0, 0) << "; max " << at(k.soilWidth > 0 ? k.soilWidth : k.width, k.soilHeight)
         << "; phase solid; mode fill; porosity " << k.n
         << "; soilDensity " << rhoS << "; hydraulicConductivity " << k.K << "; }\n"
         << "    water { shape box; min " << at(0, 0) << "; max " << at(k.width, k.waterHeight) << "; phase liquid; mode fill; velocity "
         << k.waterVelocity << (k.periodicY ? "" : "; hydrostatic yes") << "; }\n";
    if (!k.paddle.empty()) fill << "    paddle { shape box; " << k.paddle << " phase wall; mode fill; fields { body 1; } }\n";
    fill << "}\n";
    c.write("system/fillDict", fill.str());
    ControlDict cd;
    cd.endTime = k.endTime;
    cd.writeInterval = k.writeInterval > 0 ? k.writeInterval : k.endTime;
    cd.logInterval = 100000;
    if (!k.functions.empty()) cd.extra = "functions { " + k.functions + " }\n";
    cd.application = "soilWaterSph";
    c.write("system/controlDict", cd.text());
    c.write("system/sphSchemes", header("sphSchemes") + "kernel WendlandC2;\nsmoothingLength 1.5;\ndensityMethod continuity;\n"
                                     "densityDiffusion { type Fourtakas; delta 0.1; }\nviscosity { type laminarArtificial; alpha 0.02; }\n" + k.schemes);
    c.write("constant/g", k.threeD ? header("g") + "dimensions [0 1 -2 0 0 0 0];\nvalue (0 0 " + std::to_string(-g0) + ");\n" : gravity(0, -g0));
    c.write("constant/liquidProperties", liquidProperties(rhoW, 1e-3, 20));
    std::ostringstream dom;
    dom << header("domain");
    if (k.periodicY) dom << "min " << at(0, 0) << ";\nmax " << at(k.width, k.waterHeight) << ";\nperiodic (x y" << (k.threeD ? " z" : "") << ");\n";
    else dom << "min " << at(0, -6 * k.dp) << ";\nmax " << at(k.width, 2 * k.waterHeight) << ";\nperiodic (x" << (k.threeD ? " y" : "") << ");\n";
    c.write("constant/domain", dom.str());
    c.write("constant/soilProperties", header("soilProperties") + "model " + k.model + ";\nadaptiveSmoothing yes;\nskeleton elastoplastic;\n"
                                           "constitutiveLaw { " + k.law + " }\nmobileSoil { " + k.mobileSoil + " }\n");
    if (!k.wallMotion.empty()) c.write("constant/wallMotion", header("wallMotion") + k.wallMotion);
}

// The last row of a wallForces file, by column name.
inline std::map<std::string, Real> lastLoads(const TempDir& c, const std::string& name) {
    std::istringstream in(c.read("postProcessing/" + name + "/0/" + name + ".dat"));
    std::string line, last, head;
    while (std::getline(in, line)) {
        if (line.rfind("# time", 0) == 0) head = line;
        else if (!line.empty() && line[0] != '#') last = line;
    }
    std::istringstream h(head.substr(2)), v(last);
    std::map<std::string, Real> row;
    std::string column;
    Real value = 0;
    while (h >> column && v >> value) row[column] = value;
    return row;
}

inline RunResult run(const TempDir& c, bool fill = true) { return runSoilWaterSph(c.str(), fill); }

template <Phase P, int D = 2>
ParticleSet<D> phaseAt(const TempDir& c, const std::string& time, const char* name) {
    ParticleSet<D> s(P);
    readParticleFile<D>((c / time / name).string(), s);
    return s;
}
template <int D = 2>
ParticleSet<D> soilAt(const TempDir& c, const std::string& t) { return phaseAt<Phase::solid, D>(c, t, "solid"); }
template <int D = 2>
ParticleSet<D> liquidAt(const TempDir& c, const std::string& t) { return phaseAt<Phase::liquid, D>(c, t, "liquid"); }

}  // namespace sph::test::coupled
