// Blow-up: a dam break restarted with a fixed time step several times the
// acoustic limit must stop with exit code 2 and the blow-up report, keep the
// last good time folder as it was, write no new one, and leave the state at
// blow-up in VTK/<case>_blowup.vtk.
#include "CaseFixture.hpp"

#include <catch2/catch.hpp>

#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkPolyDataReader.h>
#include <vtkSmartPointer.h>

#include <regex>

using namespace sph;
using namespace sph::test;
using Catch::Matchers::Contains;

namespace {

constexpr Real dp = 0.01, rho0 = 1000, c0 = 20, gAcc = 9.81;

void makeCase(const TempDir& c, const ControlDict& cd) {
    c.write("system/controlDict", cd.text());
    c.write("system/sphSchemes",
            header("sphSchemes") +
                "kernel WendlandC2;\ndensityMethod continuity;\ndensityDiffusion { type Fourtakas; delta 0.1; }\n"
                "viscosity { type laminarArtificial; alpha 0.02; }\n");
    c.write("constant/liquidProperties", liquidProperties(rho0, 1e-3, c0));
    c.write("constant/g", gravity(0, -gAcc));
    ParticleSet<2> liquid(Phase::liquid), wall(Phase::wall);
    Label id = 0;
    addLiquidBlock(liquid, id, 15, 15, 0, 0, dp, [](const Vec<2>& x, Real& rho, Real& p) {
        p = rho0 * gAcc * (15 * dp - x.y());
        rho = hydrostaticDensity(rho0, c0, p);
    });
    addTankWalls(wall, id, 40, 25, 3, dp, rho0);
    writeParticles(c, "0", liquid, wall, dp);
}

}  // namespace

TEST_CASE("blow-up: exit code 2, report, last good folder kept, state in VTK", "[robustness]") {
    TempDir c("blowup");
    const std::string caseName = c.path().filename().string();

    // A good first leg with folders 0.01 and 0.02.
    ControlDict cd;
    cd.endTime = 0.02;
    cd.writeInterval = 0.01;
    makeCase(c, cd);
    {
        const RunResult r = runLiquidSph(c.path(), "log.good");
        INFO(r.output);
        REQUIRE(r.exitCode == 0);
    }
    REQUIRE(timeFolderNames(c.path()) == std::vector<std::string>{"0", "0.01", "0.02"});
    const std::string lastGood = c.read("0.02/liquid") + c.read("0.02/wall") + c.read("0.02/time");
    Particles<2> good;
    readTimeFolder<2>((c / "0.02").string(), good);

    // Restart with a fixed step 6.7 times the acoustic limit h/c0 (h = 1.5 dp).
    cd.endTime = 1;
    cd.adjustTimeStep = false;
    cd.deltaT = 0.005;
    cd.writeInterval = 0.25;
    c.write("system/controlDict", cd.text());
    const RunResult r = runLiquidSph(c.path(), "log.blowup");
    INFO(r.output);
    CHECK(r.exitCode == 2);
    CHECK_THAT(r.output, Contains("Starting from time 0.02 (restart)"));
    CHECK_THAT(r.output, Contains("--> soilSPH FATAL: simulation blew up"));
    // The step was fixed, not set by a stability limit: the report must say so.
    CHECK_THAT(r.output, Contains(", deltaT = 0.005 (fixed deltaT)\n"));
    CHECK(std::regex_search(r.output, std::regex("Reason: (non-finite position or velocity of particle [0-9]+|[0-9]+ liquid particle\\(s\\) left the domain)")));
    CHECK_THAT(r.output, Contains("Last good time folder kept: 0.02\n"));
    CHECK_THAT(r.output, Contains("State at blow-up written to VTK/" + caseName + "_blowup.vtk"));
    CHECK_THAT(r.output, !Contains("\nEnd\n"));
    // The blow-up happened after the restart time and before the first write.
    std::smatch m;
    const std::string out = r.output;
    REQUIRE(std::regex_search(out, m, std::regex("blew up\\n    Time = ([0-9.e+-]+), step ([0-9]+)")));
    CHECK(std::stod(m[1]) > 0.02);
    CHECK(std::stod(m[1]) < 0.25);

    // No new time folder; the last good one untouched; no half-written folder.
    CHECK(timeFolderNames(c.path()) == std::vector<std::string>{"0", "0.01", "0.02"});
    CHECK(c.read("0.02/liquid") + c.read("0.02/wall") + c.read("0.02/time") == lastGood);
    for (const auto& e : fs::directory_iterator(c.path())) {
        INFO(e.path());
        CHECK(e.path().filename().string().find(".writing") == std::string::npos);
    }

    // The state at blow-up, readable by VTK, with every wall particle in it.
    const fs::path vtk = c / ("VTK/" + caseName + "_blowup.vtk");
    REQUIRE(fs::exists(vtk));
    auto reader = vtkSmartPointer<vtkPolyDataReader>::New();
    reader->SetFileName(vtk.string().c_str());
    reader->ReadAllScalarsOn();
    reader->Update();
    REQUIRE(reader->GetErrorCode() == 0);
    const vtkIdType n = reader->GetOutput()->GetNumberOfPoints();
    CHECK(n >= vtkIdType(good.wall.size()));
    CHECK(n <= vtkIdType(good.wall.size() + good.liquid.size()));
    CHECK(reader->GetOutput()->GetPointData()->GetArray("id") != nullptr);
}

TEST_CASE("blow-up: maxCo beyond the allowed range is an input error, not a blow-up", "[robustness]") {
    // maxCo is limited to (0, 2]: a case cannot be made to blow up through it.
    TempDir c("maxco");
    ControlDict cd;
    cd.maxCo = 3.0;
    makeCase(c, cd);
    const RunResult r = runLiquidSph(c.path());
    INFO(r.output);
    CHECK(r.exitCode == 1);
    CHECK_THAT(r.output, Contains("system/controlDict:"));
    CHECK_THAT(r.output, Contains("maxCo"));
    CHECK(timeFolderNames(c.path()) == std::vector<std::string>{"0"});
}
