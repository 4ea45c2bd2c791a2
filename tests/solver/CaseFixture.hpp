#pragma once
// Shared helpers for tests that build and run whole cases: a fresh temporary
// case folder, lattice particle generation (liquid blocks, tank walls, the
// hydrostatic initial density), the dictionary files of a case, and running
// liquidSph on it as a separate process.
//
// Set SPH_KEEP_TEST_CASES=1 to keep the temporary folders for inspection.
#include "sph/io/ParticleFile.hpp"
#include "sph/particles/ParticleSet.hpp"
#include "sph/solver/CaseRunner.hpp"
#include "sph/time/TimeControl.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <iterator>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#ifndef SPH_BIN_DIR
#error "SPH_BIN_DIR (the folder holding liquidSph) must be defined by the build"
#endif

namespace sph::test {

namespace fs = std::filesystem;

inline std::string readBytes(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    if (!in) throw std::runtime_error("cannot read '" + p.string() + "'");
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

inline void writeText(const fs::path& p, const std::string& text) {
    fs::create_directories(p.parent_path());
    std::ofstream out(p, std::ios::binary);
    out << text;
    if (!out) throw std::runtime_error("cannot write '" + p.string() + "'");
}

// A unique, empty folder under the system temporary directory, removed on destruction.
class TempDir {
public:
    explicit TempDir(const std::string& tag) {
        static std::atomic<int> counter{0};
        std::random_device rd;
        std::ostringstream name;
        name << "sphTest-" << tag << "-" << ::getpid() << "-" << counter++ << "-" << std::hex << rd();
        path_ = fs::temp_directory_path() / name.str();
        fs::create_directories(path_);
    }
    ~TempDir() {
        if (std::getenv("SPH_KEEP_TEST_CASES")) {
            std::cerr << "kept test folder " << path_ << "\n";
            return;
        }
        std::error_code ec;
        fs::remove_all(path_, ec);
    }
    TempDir(const TempDir&) = delete;
    TempDir& operator=(const TempDir&) = delete;

    const fs::path& path() const { return path_; }
    std::string str() const { return path_.string(); }
    fs::path operator/(const std::string& rel) const { return path_ / rel; }
    void write(const std::string& rel, const std::string& text) const { writeText(path_ / rel, text); }
    std::string read(const std::string& rel) const { return readBytes(path_ / rel); }

private:
    fs::path path_;
};

// ------------------------------------------------------------ case dictionaries

inline std::string header(const std::string& object) {
    return "FoamFile { version 2.0; format ascii; class dictionary; object " + object + "; }\n";
}

struct ControlDict {
    std::string application = "liquidSph";
    std::string startFrom = "latestTime";
    double startTime = 0;
    double endTime = 0.05;
    double deltaT = 1e-4;
    bool adjustTimeStep = true;
    double maxCo = 0.25;
    double writeInterval = 0.025;
    std::string writeControl = "adjustableRunTime";
    std::string writeFormat = "ascii";
    int logInterval = 100;
    std::string extra;  // appended verbatim

    std::string text() const {
        std::ostringstream o;
        o.precision(17);
        o << header("controlDict") << "application " << application << ";\nstartFrom " << startFrom << ";\nstartTime " << startTime
          << ";\nendTime " << endTime << ";\ndeltaT " << deltaT << ";\nadjustTimeStep " << (adjustTimeStep ? "yes" : "no")
          << ";\nmaxCo " << maxCo << ";\nwriteControl " << writeControl << ";\nwriteInterval " << writeInterval
          << ";\nwriteFormat " << writeFormat << ";\nlogInterval " << logInterval << ";\n" << extra;
        return o.str();
    }
};

inline std::string liquidProperties(double rho0, double mu, double c0) {
    std::ostringstream o;
    o.precision(17);
    o << header("liquidProperties") << "rho0 " << rho0 << ";\nmu " << mu << ";\nc0 " << c0 << ";\n";
    return o.str();
}

inline std::string gravity(double gx, double gy) {
    std::ostringstream o;
    o.precision(17);
    o << header("g") << "value (" << gx << " " << gy << ");\n";
    return o.str();
}

// ------------------------------------------------------------ particles

// Appends one particle at rest.
inline void addParticle(ParticleSet<2>& s, Label id, const Vec<2>& x, Real rho, Real m, Real p) {
    const std::size_t n = s.size();
    s.resize(n + 1);
    s.id[n] = id;
    s.x[n] = x;
    s.v[n] = Vec<2>::Zero();
    s.a[n] = Vec<2>::Zero();
    s.rho[n] = rho;
    s.m[n] = m;
    s.p[n] = p;
}

// A block of nx x ny liquid particles at (x0 + (i + 1/2) dp, y0 + (j + 1/2) dp);
// state(x, rho, p) sets density and pressure (mass = rho dp^2).
inline void addLiquidBlock(ParticleSet<2>& s, Label& nextId, int nx, int ny, Real x0, Real y0, Real dp,
                           const std::function<void(const Vec<2>&, Real&, Real&)>& state) {
    for (int i = 0; i < nx; ++i)
        for (int j = 0; j < ny; ++j) {
            const Vec<2> x(x0 + (i + 0.5) * dp, y0 + (j + 0.5) * dp);
            Real rho = 0, p = 0;
            state(x, rho, p);
            addParticle(s, nextId++, x, rho, rho * dp * dp, p);
        }
}

// Walls of an open tank whose inside is [0, nx dp] x [0, ...): `layers` rows of
// particles below y = 0 and beside x = 0 and x = nx dp, up to y = nyWall dp.
inline void addTankWalls(ParticleSet<2>& s, Label& nextId, int nx, int nyWall, int layers, Real dp, Real rho0) {
    for (int i = -layers; i < nx + layers; ++i)
        for (int j = -layers; j < nyWall; ++j) {
            if (i >= 0 && i < nx && j >= 0) continue;
            addParticle(s, nextId++, Vec<2>((i + 0.5) * dp, (j + 0.5) * dp), rho0, rho0 * dp * dp, 0);
        }
}

// Tait density that carries p = rho0 g depth (gamma 7, B = rho0 c0^2 / 7).
inline Real hydrostaticDensity(Real rho0, Real c0, Real p) {
    const Real B = rho0 * c0 * c0 / 7;
    return rho0 * std::pow(p / B + 1, 1.0 / 7);
}

inline void writeParticles(const TempDir& c, const std::string& folder, ParticleSet<2>& liquid, ParticleSet<2>& wall, Real dp,
                           bool binary = false) {
    fs::create_directories(c / folder);
    writeParticleFile<2>((c / folder / "liquid").string(), liquid, dp, binary);
    if (!wall.empty()) writeParticleFile<2>((c / folder / "wall").string(), wall, dp, binary);
}

// A still water column nx x ny (hydrostatic density) at the left of a tank
// nTank wide with walls nyWall high (3 layers): a dam break when nTank > nx, a
// still tank when nTank == nx. The liquid is WendlandC2 water (mu 1e-3) under -g.
struct TankCase {
    Real dp = 0.01, rho0 = 1000, c0 = 20, g = 9.81;
    int nx = 20, ny = 20, nTank = 50, nyWall = 30;
    bool binary = false;
};

inline void writeTankCase(const TempDir& c, const ControlDict& cd, const std::string& schemes, const TankCase& t) {
    c.write("system/controlDict", cd.text());
    c.write("system/sphSchemes", schemes);
    c.write("constant/liquidProperties", liquidProperties(t.rho0, 1e-3, t.c0));
    c.write("constant/g", gravity(0, -t.g));
    ParticleSet<2> liquid(Phase::liquid), wall(Phase::wall);
    Label id = 0;
    addLiquidBlock(liquid, id, t.nx, t.ny, 0, 0, t.dp, [&](const Vec<2>& x, Real& rho, Real& p) {
        p = t.rho0 * t.g * (t.ny * t.dp - x.y());
        rho = hydrostaticDensity(t.rho0, t.c0, p);
    });
    addTankWalls(wall, id, t.nTank, t.nyWall, 3, t.dp, t.rho0);
    writeParticles(c, "0", liquid, wall, t.dp, t.binary);
}

// ------------------------------------------------------------ running

struct RunResult {
    int exitCode = -1;
    std::string output;  // stdout and stderr together
};

// Threads for the solver runs of the tests: SPH_TEST_THREADS, default 1. The
// test cases are small, and on shared CI cores every OpenMP region can wait a
// scheduler tick for a preempted thread (a 0.3 s Poiseuille run took 56 s with
// 2 threads on a busy 2-core machine); one thread keeps run times predictable.
inline std::string defaultThreads() {
    const char* t = std::getenv("SPH_TEST_THREADS");
    return std::string("OMP_NUM_THREADS=") + (t && *t ? t : "1");
}

// Runs liquidSph on `caseDir`; env (for example "OMP_NUM_THREADS=2") replaces
// the default thread setting. The log goes to caseDir/<logName> and is
// returned with the exit code.
inline RunResult runLiquidSph(const fs::path& caseDir, const std::string& logName = "log", const std::string& env = "") {
    const std::string log = (caseDir / logName).string();
    const std::string cmd = "env " + (env.empty() ? defaultThreads() : env) + " '" SPH_BIN_DIR "/liquidSph' -case '" +
                            caseDir.string() + "' > '" + log + "' 2>&1";
    const int status = std::system(cmd.c_str());
    RunResult r;
    r.exitCode = (status != -1 && WIFEXITED(status)) ? WEXITSTATUS(status) : -1;
    r.output = fs::exists(log) ? readBytes(log) : std::string();
    return r;
}

// Runs sphFill (when fill) and the solver on `caseDir`, logs log.fill and log;
// the output is the solver's log, or the fill's when the solver did not start.
inline RunResult runFilledCase(const fs::path& caseDir, const std::string& solver, bool fill = true) {
    const std::string dir = caseDir.string();
    const std::string cmd = "cd '" + dir + "' && " + (fill ? "'" SPH_BIN_DIR "/sphFill' > log.fill 2>&1 && " : std::string()) +
                            "env " + defaultThreads() + " '" SPH_BIN_DIR "/" + solver + "' > log 2>&1";
    const int status = std::system(cmd.c_str());
    RunResult r;
    r.exitCode = (status != -1 && WIFEXITED(status)) ? WEXITSTATUS(status) : -1;
    r.output = fs::exists(caseDir / "log") ? readBytes(caseDir / "log") : readBytes(caseDir / "log.fill");
    return r;
}

inline RunResult runSoilWaterSph(const fs::path& caseDir, bool fill = true) { return runFilledCase(caseDir, "soilWaterSph", fill); }

// Names of the time folders of a case, in time order.
inline std::vector<std::string> timeFolderNames(const fs::path& caseDir) {
    std::vector<std::string> out;
    for (const auto& [t, n] : listTimeFolders(caseDir.string())) out.push_back(n);
    return out;
}

// Every regular file under `dir` with its bytes, keyed by relative path.
inline std::vector<std::pair<std::string, std::string>> snapshot(const fs::path& dir) {
    std::vector<std::pair<std::string, std::string>> out;
    for (const auto& e : fs::recursive_directory_iterator(dir))
        if (e.is_regular_file()) out.emplace_back(fs::relative(e.path(), dir).string(), readBytes(e.path()));
    std::sort(out.begin(), out.end());
    return out;
}

}  // namespace sph::test
