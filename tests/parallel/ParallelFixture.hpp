#pragma once
// What the parallel runs' tests share (tests/parallel): mpirun as CI runs it,
// decomposeParDict, and the reconstructed liquid in id order.
#include "../solver/CaseFixture.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <sstream>
#include <string>

namespace sph::test {

inline void decomposeInto(const TempDir& c, int n, const std::string& extra = "") {
    c.write("system/decomposeParDict", header("decomposeParDict") + "numberOfSubdomains " + std::to_string(n) + ";\nmethod rcb;\n" + extra);
}

inline RunResult shell(const fs::path& dir, const std::string& cmd, const std::string& log) {
    const std::string full = "cd '" + dir.string() + "' && " + cmd + " > '" + log + "' 2>&1";
    const int status = std::system(full.c_str());
    RunResult r;
    r.exitCode = (status != -1 && WIFEXITED(status)) ? WEXITSTATUS(status) : -1;
    r.output = fs::exists(dir / log) ? readBytes(dir / log) : std::string();
    return r;
}

// mpirun as CI runs it (root in a container, 4 processes on 2 cores), one thread each.
// In a sanitized build LeakSanitizer would report OpenMPI's own allocations
// (its plugins are unloaded before the report, so no suppression can name
// them): leak detection is off for these runs, the address checks are not.
inline RunResult mpirun(const fs::path& dir, int n, const std::string& log, const std::string& app = "liquidSph") {
    return shell(dir,
                 "env OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_btl=self,vader OMP_NUM_THREADS=1 "
                 "ASAN_OPTIONS=detect_leaks=0 '" SPH_MPIEXEC
                 "' --oversubscribe -np " + std::to_string(n) + " '" SPH_BIN_DIR "/" + app + "' -parallel",
                 log);
}

inline void requireOk(const RunResult& r, const std::string& what) {
    INFO(what << ":\n" << r.output);
    REQUIRE(r.exitCode == 0);
}

// A phase of the (reconstructed or serial) case at a time, in id order.
inline ParticleSet<2> phaseAt(const TempDir& c, const std::string& time, Phase ph) {
    Particles<2> p;
    readTimeFolder<2>((c / time).string(), p);
    ParticleSet<2>& s = p[ph];
    std::vector<std::uint32_t> order(s.size());
    for (std::size_t k = 0; k < order.size(); ++k) order[k] = std::uint32_t(k);
    std::sort(order.begin(), order.end(), [&](auto a, auto b) { return s.id[a] < s.id[b]; });
    s.permute(order);
    return s;
}
inline ParticleSet<2> liquidAt(const TempDir& c, const std::string& time) { return phaseAt(c, time, Phase::liquid); }

// The serial case's set-up and start folder, for a parallel run of the same.
inline void copyCase(const TempDir& from, const TempDir& to) {
    for (const char* d : {"system", "constant", "0"}) fs::copy(from / d, to / d, fs::copy_options::recursive);
}

// Decomposes (decomposeParDict's `extra` entries), runs app on n processes and reconstructs every time.
inline void runDecomposed(const TempDir& c, int n, const std::string& app, const std::string& extra = "") {
    decomposeInto(c, n, extra);
    requireOk(shell(c.path(), "'" SPH_BIN_DIR "/decomposeCase'", "log.decomposeCase"), "decomposeCase");
    const RunResult run = mpirun(c.path(), n, "log." + app, app);
    requireOk(run, "parallel run");
    CHECK_THAT(run.output, Catch::Matchers::Contains(std::to_string(n) + " processes (MPI)"));
    requireOk(shell(c.path(), "'" SPH_BIN_DIR "/reconstructCase'", "log.reconstructCase"), "reconstructCase");
}

// The rows (time and values) of a function object's file.
inline std::vector<std::vector<double>> rows(const std::string& text) {
    std::vector<std::vector<double>> out;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) {
        if (line.empty() || line[0] == '#') continue;
        std::istringstream row(line);
        out.emplace_back();
        for (double v; row >> v;) out.back().push_back(v);
    }
    return out;
}

}  // namespace sph::test
