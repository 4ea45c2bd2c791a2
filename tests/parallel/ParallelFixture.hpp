#pragma once
// What the parallel runs' tests share (tests/parallel): mpirun as CI runs it,
// decomposeParDict, and the reconstructed liquid in id order.
#include "../solver/CaseFixture.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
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

// The reconstructed liquid at a time, in id order.
inline ParticleSet<2> liquidAt(const TempDir& c, const std::string& time) {
    Particles<2> p;
    readTimeFolder<2>((c / time).string(), p);
    std::vector<std::uint32_t> order(p.liquid.size());
    for (std::size_t k = 0; k < order.size(); ++k) order[k] = std::uint32_t(k);
    std::sort(order.begin(), order.end(), [&](auto a, auto b) { return p.liquid.id[a] < p.liquid.id[b]; });
    p.liquid.permute(order);
    return p.liquid;
}

}  // namespace sph::test
