#include "sph/solver/CaseRunner.hpp"

#include "sph/dictionary/Dictionary.hpp"
#include "sph/dictionary/InputError.hpp"
#include "sph/functionObjects/FunctionObject.hpp"
#include "sph/io/ParticleFile.hpp"
#include "sph/io/VtkWriter.hpp"
#include "sph/parallel/ParallelParticles.hpp"
#include "sph/parallel/Pstream.hpp"
#include "sph/time/TimeState.hpp"

#include <omp.h>
#include <sys/resource.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>

namespace fs = std::filesystem;

namespace sph {

namespace {

std::atomic<int> stopSignal{0};
extern "C" void onSignal(int sig) { stopSignal = sig; }

std::string findStartFolder(const std::string& caseDir, const TimeControl& tc, double& t0) {
    const auto times = listTimeFolders(caseDir);
    if (times.empty())
        throw InputError("no time folder with particles in case '" + caseDir + "' (run the pre-processor to fill 0/)",
                         caseDir + "/system/controlDict", 0);
    if (tc.startFrom == TimeControl::StartFrom::firstTime) { t0 = times.front().first; return times.front().second; }
    if (tc.startFrom == TimeControl::StartFrom::latestTime) { t0 = times.back().first; return times.back().second; }
    std::string avail;
    for (const auto& [t, n] : times) {
        if (std::abs(t - tc.startTime) <= 1e-12 * std::max(1.0, std::abs(t))) { t0 = t; return n; }
        avail += " " + n;
    }
    throw InputError("startTime " + tc.timeName(tc.startTime) + " has no time folder; available:" + avail,
                     caseDir + "/system/controlDict", 0);
}

std::string isoNow() {
    std::time_t t = std::time(nullptr);
    char buf[64];
    std::strftime(buf, sizeof buf, "%b %d %Y  %H:%M:%S", std::localtime(&t));
    return buf;
}

// Peak resident memory of the process (Linux reports ru_maxrss in KiB).
double peakMemoryMiB() {
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    return double(u.ru_maxrss) / 1024.0;
}

std::string fmtSeconds(double s) {
    std::ostringstream o;
    if (s < 120) o << std::fixed << std::setprecision(1) << s << " s";
    else if (s < 7200) o << std::fixed << std::setprecision(1) << s / 60 << " min";
    else o << std::fixed << std::setprecision(2) << s / 3600 << " h";
    return o.str();
}

// The smallest stable step over the processes, with the limit that set it.
StepLimit globalLimit(const StepLimit& mine) {
    static const char* const names[] = {"acoustic", "viscous", "force", "soil P-wave"};
    double code = -1;
    for (int k = 0; k < 4; ++k) if (std::string(mine.limiter) == names[k]) code = k;
    // Two reductions of one value each (log P), not a gather of every process's (P).
    const double dt = Pstream::min(mine.dt);
    const double who = Pstream::min(mine.dt == dt ? code : 99);
    return {dt, who >= 0 && who < 4 ? names[int(who)] : mine.dt == dt ? mine.limiter : "another process's limit"};
}

}  // namespace

template <int D>
Real readTimeFolder(const std::string& folder, Particles<D>& p) {
    Real dp = 0;
    for (Phase ph : allPhases) {
        const std::string f = folder + "/" + phaseName(ph);
        if (!fs::exists(f)) continue;
        const auto h = readParticleFile<D>(f, p[ph]);
        if (h.phase != ph) throw InputError(std::string("file holds phase '") + phaseName(h.phase) + "'", f, 0);
        if (dp == 0) dp = h.spacing;
        else if (std::abs(h.spacing - dp) > 1e-12 * dp)
            throw InputError("spacing differs between phase files of one time folder", f, 0);
    }
    if (dp == 0) throw InputError("time folder holds no particle file (liquid, solid, wall)", folder, 0);
    return dp;
}

template <int D>
Box<D> readDomain(const std::string& caseDir, const Particles<D>& p, Real h) {
    Box<D> box;
    const std::string f = caseDir + "/constant/domain";
    Vec<D> lo = Vec<D>::Constant(1e300), hi = Vec<D>::Constant(-1e300);
    for (Phase ph : allPhases)
        for (const auto& x : p[ph].x) { lo = lo.cwiseMin(x); hi = hi.cwiseMax(x); }
    for (int k = 0; k < D; ++k) { lo[k] = Pstream::min(lo[k]); hi[k] = Pstream::max(hi[k]); }  // a parallel run's whole
    if (fs::exists(f)) {
        const Dictionary d = Dictionary::fromFile(f);
        d.checkKeys({"min", "max", "periodic", "outflow", "outflowBuffer"});
        const auto mn = d.get<std::vector<double>>("min"), mx = d.get<std::vector<double>>("max");
        if (int(mn.size()) != D) d.fail("min", "expected " + std::to_string(D) + " components");
        if (int(mx.size()) != D) d.fail("max", "expected " + std::to_string(D) + " components");
        for (int k = 0; k < D; ++k) {
            box.lo[k] = mn[k]; box.hi[k] = mx[k];
            if (!(mx[k] > mn[k])) d.fail("max", "must exceed min in every component");
        }
        for (const auto& face : d.getOrDefault<std::vector<std::string>>("outflow", {})) {
            static const char* names[] = {"xmin", "xmax", "ymin", "ymax", "zmin", "zmax"};
            int k = -1;
            for (int f = 0; f < 2 * D; ++f) if (face == names[f]) k = f;
            if (k < 0) d.fail("outflow", "unknown face '" + face + "'; valid choices are: xmin, xmax, ymin, ymax" + std::string(D == 3 ? ", zmin, zmax" : ""));
            box.outflow[k] = true;
        }
        if (d.found("outflowBuffer")) {
            box.outflowBuffer = d.get<double>("outflowBuffer");
            if (std::none_of(box.outflow.begin(), box.outflow.end(), [](bool o) { return o; }))
                d.fail("outflowBuffer", "a buffer needs an outflow face: give 'outflow (ymin);' or another face");
            if (!(box.outflowBuffer > 0)) d.fail("outflowBuffer", "must be a positive length [m] (leave it out for no buffer)");
            for (int k = 0; k < D; ++k)
                if ((box.outflow[2 * k] || box.outflow[2 * k + 1]) && !(2 * box.outflowBuffer < box.hi[k] - box.lo[k]))
                    d.fail("outflowBuffer", "must be less than half the domain's extent across the outflow face");
        }
        for (const auto& ax : d.getOrDefault<std::vector<std::string>>("periodic", {})) {
            const int k = ax == "x" ? 0 : ax == "y" ? 1 : ax == "z" ? 2 : -1;
            if (k < 0 || k >= D) d.fail("periodic", "unknown axis '" + ax + "'; valid choices are: x, y" + std::string(D == 3 ? ", z" : ""));
            box.periodic[k] = true;
        }
        for (Phase ph : allPhases)
            for (const auto& x : p[ph].x)
                if (!box.contains(x)) {
                    std::ostringstream o;
                    o << "a " << phaseName(ph) << " particle at (" << x.transpose() << ") lies outside the domain (" << box.lo.transpose()
                      << ") - (" << box.hi.transpose() << "): widen min and max to hold every particle of the start folder";
                    d.fail("min", o.str());
                }
    } else {
        // Room for splashes: a quarter of the largest extent on every side.
        const Real ext = (hi - lo).maxCoeff();
        box.lo = lo - Vec<D>::Constant(0.25 * ext + 2 * h);
        box.hi = hi + Vec<D>::Constant(0.25 * ext + 2 * h);
    }
    return box;
}

void rejectOutflowBuffer(const std::string& caseDir, const std::string& why) {
    const std::string f = caseDir + "/constant/domain";
    if (!fs::exists(f)) return;
    const Dictionary d = Dictionary::fromFile(f);
    if (d.found("outflowBuffer")) d.fail("outflowBuffer", why);
}

std::optional<Real> parallelRebalance(const std::string& caseDir) {
    if (!Pstream::parallel()) return std::nullopt;
    const DecomposeParDict dpd = DecomposeParDict::read(caseDir);
    if (dpd.subdomains != Pstream::nProcs())
        throw InputError("numberOfSubdomains " + std::to_string(dpd.subdomains) + " but mpirun started " +
                         std::to_string(Pstream::nProcs()) + " processes (mpirun -np " + std::to_string(dpd.subdomains) + ")",
                         caseDir + "/system/decomposeParDict", 0);
    return dpd.rebalance;
}

int caseDimension(const std::string& caseDir, const TimeControl& tc, std::string& startFolder) {
    double t0 = 0;
    const std::string root = Pstream::timeRoot(caseDir);
    if (Pstream::parallel()) {
        int folders = 0;
        while (fs::is_directory(caseDir + "/processor" + std::to_string(folders))) ++folders;
        if (folders > 0 && folders != Pstream::nProcs())
            throw InputError("the case is decomposed into " + std::to_string(folders) + " processor folders, mpirun started " +
                             std::to_string(Pstream::nProcs()) + " processes (mpirun -np " + std::to_string(folders) +
                             ", or decomposeCase -force for another count)", caseDir, 0);
    }
    if (!fs::is_directory(root))
        throw InputError("a parallel run reads " + root + ": decompose the case first (decomposeCase -case " + caseDir + ")", root, 0);
    startFolder = findStartFolder(root, tc, t0);
    for (Phase ph : allPhases) {
        const std::string f = root + "/" + startFolder + "/" + phaseName(ph);
        if (fs::exists(f)) return readParticleHeader(f).dimension;
    }
    throw InputError("time folder holds no particle file", caseDir + "/" + startFolder, 0);
}

template <int D>
int runCase(const RunOptions& opt, const ModelFactory<D>& factory) {
    using clock = std::chrono::steady_clock;
    const auto wallStart = clock::now();
    const std::clock_t cpuStart = std::clock();
    // Installed first: a signal during setup still ends in a clean write after the first step.
    std::signal(SIGINT, onSignal);
    std::signal(SIGTERM, onSignal);
    const std::string caseDir = opt.caseDir;
    const std::string caseName = fs::absolute(caseDir).lexically_normal().filename().string().empty()
                                     ? fs::absolute(caseDir).lexically_normal().parent_path().filename().string()
                                     : fs::absolute(caseDir).lexically_normal().filename().string();

    const Dictionary controlDict = Dictionary::fromFile(caseDir + "/system/controlDict");
    const TimeControl tc = TimeControl::read(controlDict);
    if (tc.application != opt.application)
        std::cout << "Warning: controlDict names application '" << tc.application << "', running " << opt.application << "\n";

    // Time folders: the case's, or in a parallel run this process's processor<rank>.
    const bool parallel = Pstream::parallel();
    const std::string root = Pstream::timeRoot(caseDir);
    double folderTime = 0;
    const std::string startName = findStartFolder(root, tc, folderTime);
    // Refuse to overwrite results of an earlier run (remove them with sphListTimes -rm).
    for (const auto& [t, n] : listTimeFolders(root))
        if (t > folderTime)
            throw InputError("time folder '" + n + "' is later than the start time " + startName +
                             " and would be overwritten; remove it (sphListTimes -case " + caseDir +
                             " -rm) or use startFrom latestTime", caseDir + "/system/controlDict", controlDict.lineOf("startFrom"));

    Particles<D> p;
    TimeState ts = readTimeState(root + "/" + startName, folderTime);
    const Real dp = readTimeFolder<D>(root + "/" + startName, p);
    checkPhases(root + "/" + startName, ts);
    // Every process keeps every wall; the soil stays as each process read it
    // (its model gathers what it needs: SoilWaterHalo.hpp, GranularModel.hpp).
    if (parallel) replicate(p.wall);
    if (ts.value >= tc.endTime)
        throw InputError("start time " + startName + " is not before endTime " + tc.timeName(tc.endTime), caseDir + "/system/controlDict", controlDict.lineOf("endTime"));
    auto model = factory(caseDir, dp, p, tc);
    const std::string savedCuts = root + "/" + startName + "/decomposition";
    if (parallel && fs::exists(savedCuts)) {
        const auto d = Decomposition<D>::read(savedCuts, model->domain());
        if (d.parts() != Pstream::nProcs())
            throw InputError("the run was decomposed into " + std::to_string(d.parts()) + " subdomains, mpirun started " +
                             std::to_string(Pstream::nProcs()) + " processes", savedCuts, 0);
        model->resumeDecomposition(d);
    }
    auto global = [&](double v) { return parallel ? Pstream::sum(v) : v; };

    std::vector<std::unique_ptr<FunctionObject<D>>> fos =
        makeFunctionObjects<D>(controlDict.subDictPtr("functions"), caseDir, startName);

    const std::size_t N0 = p.liquid.size();
    const double maxLostFraction = 0;  // any lost particle stops the run: walls must not leak

    std::cout << "/*---------------------------------------------------------------------------*\\\n"
              << "  soilSPH " << "0.1.0" << "  |  " << opt.application << "\n"
              << "\\*---------------------------------------------------------------------------*/\n"
              << "Exec   : " << opt.commandLine << "\n"
              << "Date   : " << isoNow() << "\n"
              << "Case   : " << fs::absolute(caseDir).lexically_normal().string() << "\n"
              << "Threads: " << omp_get_max_threads() << " (OpenMP)"
              << (parallel ? " per process, " + std::to_string(Pstream::nProcs()) + " processes (" + Pstream::comm().name() + ")" : "") << "\n\n"
              << "Starting from time " << startName << (ts.fromSolver ? " (restart)" : " (initial state)") << "\n"
              << "Dimension " << D << "D; particles: liquid " << long(global(double(p.liquid.size()))) << ", solid "
              << long(global(double(p.solid.size()))) << ", wall " << p.wall.size() << "\n"
              << "dp = " << dp << " m, h = " << model->h() << " m\n"
              << "Schemes: " << model->describe() << "\n";
    const Box<D>& box = model->domain();
    std::cout << "Domain: min (" << box.lo.transpose() << ") max (" << box.hi.transpose() << ")";
    for (int k = 0; k < D; ++k) if (box.periodic[k]) std::cout << ", periodic " << "xyz"[k];
    std::cout << "\n\n";

    model->initialise(p, ts.value, !ts.fromSolver);

    fs::create_directories(caseDir + "/VTK");
    VtkSeries series(caseDir + "/VTK/" + caseName + ".vtk.series", ts.value);

    double t = ts.value;
    long index = ts.index;
    double lostTotal = ts.lost;
    double outflowTotal = ts.outflow;
    double dtLast = 0;
    int written = 0;
    Timers& timers = model->timers();

    auto ctx = [&](const Particles<D>& q, std::function<std::vector<BodyLoad<D>>()> loads) {
        return SampleContext<D>{q, model->h(), model->kernelRadius(), dp, model->rho0(), model->gravity(), model->kernelValue(), loads};
    };
    // The function objects due now. In parallel they run on the master, on
    // the gathered particles, with the wall loads summed over the processes.
    auto runFunctionObjects = [&](bool atWrite) {
        std::vector<FunctionObject<D>*> due;
        bool loads = false;
        for (auto& fo : fos)
            if (fo->due(t, index, atWrite)) { due.push_back(fo.get()); loads |= fo->usesWallLoads(); }
        if (due.empty()) return;
        Timers::Scope sc(timers, "function objects");
        if (!parallel) {
            for (auto* fo : due) fo->execute(ctx(p, [&]() { return model->wallLoads(p, t); }), t);
            return;
        }
        std::vector<BodyLoad<D>> summed;
        if (loads) summed = model->wallLoads(p, t);
        const Particles<D> all = gatherOnMaster(p, *model->decomposition(), model->decomposedPhase());
        if (Pstream::master())
            for (auto* fo : due) fo->execute(ctx(all, [&]() { return summed; }), t);
    };
    // One legacy VTK file per written time, of the whole run (gathered on the master in parallel).
    auto writeVtkOf = [&](const std::string& path, const std::string& title) {
        if (!parallel) { writeVtk<D>(path, p, tc.binary, title); return; }
        Particles<D> all = gatherOnMaster(p, *model->decomposition(), model->decomposedPhase());
        if (Pstream::master()) writeVtk<D>(path, all, tc.binary, title);
    };
    auto writeVtkNow = [&]() {
        const std::string file = caseName + "_" + std::to_string(series.nextIndex()) + ".vtk";
        writeVtkOf(caseDir + "/VTK/" + file, caseName + " time " + tc.timeName(t));
        if (Pstream::master()) series.add(file, t);
    };
    auto writeTime = [&]() {
        Timers::Scope sc(timers, "output");
        const std::string name = tc.timeName(t);
        const std::string tmp = root + "/." + name + ".writing";
        fs::remove_all(tmp);
        fs::create_directories(tmp);
        std::string phases;
        // A process writes its own liquid, the walls and soil in its box, and the cuts that a restart resumes.
        const Decomposition<D>* dec = parallel ? model->decomposition() : nullptr;
        for (Phase ph : allPhases) {
            const bool whole = dec && replicated(ph, model->decomposedPhase());
            ParticleSet<D> part = whole ? ownedPart(p[ph], *dec) : ParticleSet<D>(ph);
            ParticleSet<D>& set = whole ? part : p[ph];
            // A phase the run has is written by every process, also where its share is empty.
            const double inRun = global(double(p[ph].size()));  // collective: every process asks
            if (set.empty() && !(parallel && inRun > 0)) continue;
            writeParticleFile<D>(tmp + "/" + phaseName(ph), set, dp, tc.binary);
            phases += std::string(phases.empty() ? "" : " ") + phaseName(ph);
        }
        if (dec) std::ofstream(tmp + "/decomposition") << dec->write();
        {
            std::ofstream tf(tmp + "/time");
            tf << "FoamFile\n{\n    version     2.0;\n    format      ascii;\n    class       dictionary;\n    object      time;\n}\n"
               << std::setprecision(17) << "value       " << t << ";\nname        \"" << name << "\";\nindex       " << index
               << ";\ndeltaT      " << dtLast << ";\nlost        " << lostTotal << ";\noutflow     " << outflowTotal
               << ";\nphases      (" << phases << ");\n";
        }
        // Rename last so a crash mid-write never leaves a half time folder.
        fs::remove_all(root + "/" + name);
        fs::rename(tmp, root + "/" + name);
        writeVtkNow();
        ++written;
        if (tc.purgeWrite > 0) {
            auto times = listTimeFolders(root);
            // Keep the initial folder and the newest purgeWrite solver folders.
            std::vector<std::pair<double, std::string>> solverTimes;
            for (auto& e : times) if (fs::exists(root + "/" + e.second + "/time")) solverTimes.push_back(e);
            for (std::size_t k = 0; k + tc.purgeWrite < solverTimes.size(); ++k) fs::remove_all(root + "/" + solverTimes[k].second);
        }
    };
    auto densityRange = [&]() {
        Real lo = 1e300, hi = -1e300, vmax = 0;
        // The liquid's range, or a dry moving soil's (against the model's reference density).
        const ParticleSet<D>& m = p.liquid.empty() ? p.solid : p.liquid;
        for (std::size_t i = 0; i < m.size(); ++i) {
            lo = std::min(lo, m.rho[i]); hi = std::max(hi, m.rho[i]);
            vmax = std::max(vmax, m.v[i].norm());
        }
        if (parallel) { lo = Pstream::min(lo); hi = Pstream::max(hi); vmax = Pstream::max(vmax); }
        return std::array<Real, 3>{lo / model->rho0(), hi / model->rho0(), vmax};
    };

    // Initial VTK frame so the series starts at the start time.
    if (!ts.fromSolver || series.nextIndex() == 0) writeVtkNow();
    runFunctionObjects(true);

    std::cout << "Starting time loop\n\n";
    double nextWrite = tc.writeControl == TimeControl::WriteControl::timeStep ? 0 : tc.nextWriteTime(t);
    const double tEps = 1e-12 * std::max(1.0, tc.endTime);
    StepLimit lim;
    double firstDt = 0;
    bool collapsed = false;
    while (t < tc.endTime - tEps) {
        lim = model->stableStep(p);
        if (parallel) lim = globalLimit(lim);
        double dt = tc.adjustTimeStep ? std::min<double>(lim.dt, tc.maxDeltaT) : tc.deltaT;
        if (firstDt == 0) firstDt = dt;
        // A step collapsed far below the first one means a blow-up in progress
        // (accelerations running away): stop with the report instead of crawling on.
        if (tc.adjustTimeStep && dt < 1e-3 * firstDt) collapsed = true;
        double tTarget = -1;  // exact time to land on, so writes fall on round times
        if (tc.writeControl == TimeControl::WriteControl::adjustableRunTime) {
            if (t + dt >= nextWrite - tEps) { dt = nextWrite - t; tTarget = nextWrite; }
            else if (t + 2 * dt > nextWrite) dt = 0.5 * (nextWrite - t);  // no sliver step before a write
        }
        if (t + dt >= tc.endTime - tEps) { dt = tc.endTime - t; tTarget = tc.endTime; }

        StepReport<D> rep;
        const double tNext = tTarget >= 0 ? tTarget : t + dt;
        model->step(p, tNext, dt, index, rep);
        ++index;
        t = tNext;
        dtLast = dt;
        // What every process must agree on after a step: outflow, losses, blow-up, a stop signal.
        double outflowNow = double(rep.outflow), lostNow = double(rep.lost.size()), badNow = rep.nonFinite ? 1 : 0;
        bool stopNow = stopSignal != 0;
        if (parallel) {
            double v[4] = {outflowNow, lostNow, badNow, stopNow ? 1.0 : 0.0};
            Pstream::comm().allReduce(v, 4, Communicator::Op::sum);
            outflowNow = v[0]; lostNow = v[1]; badNow = v[2]; stopNow = v[3] > 0;
        }
        outflowTotal += outflowNow;

        if (badNow > 0 || lostNow > 0 || collapsed) {
            const std::string lostFile = caseName + "_lost_" + std::to_string(index) +
                                         (parallel ? "_processor" + std::to_string(Pstream::rank()) : "") + ".vtk";
            if (!rep.lost.empty()) writeVtk<D>(caseDir + "/VTK/" + lostFile, rep.lost, false, "lost particles");
            lostTotal += lostNow;
            if (badNow > 0 || collapsed || lostTotal > maxLostFraction * double(N0)) {
                std::ostringstream why;
                if (collapsed)
                    why << "the time step collapsed to " << dt << " s (limited by " << lim.limiter << "), below 1/1000 of the first step "
                        << firstDt << " s";
                else if (rep.nonFinite)
                    why << "non-finite position or velocity of particle " << rep.badId << " near (" << rep.badPosition.transpose() << ")";
                else if (!rep.lost.empty())
                    why << rep.lost.size() << " " << phaseName(rep.lost.phase) << " particle(s) left the domain (first id " << rep.lost.id.front()
                        << " at (" << rep.lost.x.front().transpose() << ")); see VTK/" << lostFile;
                std::string reason = why.str();
                if (parallel)  // the master reports the first process's reason
                    for (const auto& b : Pstream::comm().allGatherBytes(Bytes(reason.begin(), reason.end())))
                        if (!b.empty()) { reason.assign(b.begin(), b.end()); break; }
                const auto times = listTimeFolders(root);
                std::cout << "\n--> soilSPH FATAL: simulation blew up\n"
                          << "    Time = " << tc.timeName(t) << ", step " << index << ", deltaT = " << dt << " (" << (tc.adjustTimeStep ? lim.limiter : "fixed deltaT") << ")\n"
                          << "    Reason: " << reason << "\n"
                          << "    Last good time folder kept: " << (times.empty() ? "none" : times.back().second) << "\n"
                          << "    Try a smaller maxCo, a higher c0, or check walls and the domain.\n";
                writeVtkOf(caseDir + "/VTK/" + caseName + "_blowup.vtk", "state at blow-up");
                std::cout << "    State at blow-up written to VTK/" << caseName << "_blowup.vtk\n" << std::flush;
                return 2;
            }
        }

        runFunctionObjects(false);

        const bool stop = stopNow;
        bool writeNow = stop || t >= tc.endTime - tEps;
        if (tc.writeControl == TimeControl::WriteControl::timeStep) writeNow |= index % long(tc.writeInterval) == 0;
        else writeNow |= t >= nextWrite - tEps;

        if (index % tc.logInterval == 0 || writeNow) {
            const double wall = std::chrono::duration<double>(clock::now() - wallStart).count();
            std::cout << "Time = " << tc.timeName(t) << "\n"
                      << "deltaT = " << dt << "  (limited by " << (tc.adjustTimeStep ? lim.limiter : "fixed deltaT") << ")  step " << index << "\n"
                      << (model->stepLog().empty() ? "" : model->stepLog() + "\n")
                      << "ExecutionTime = " << std::fixed << std::setprecision(2) << double(std::clock() - cpuStart) / CLOCKS_PER_SEC
                      << " s  ClockTime = " << wall << " s\n" << std::defaultfloat << "\n";
        }
        if (writeNow) {
            writeTime();
            runFunctionObjects(true);
            const double wall = std::chrono::duration<double>(clock::now() - wallStart).count();
            const double frac = (t - ts.value) / (tc.endTime - ts.value);
            const auto r = densityRange();
            std::cout << "Writing time " << tc.timeName(t) << ": " << std::fixed << std::setprecision(1) << 100 * t / tc.endTime
                      << " %, estimated finish in " << fmtSeconds(frac > 0 ? wall * (1 - frac) / frac : 0.0) << std::defaultfloat
                      << std::setprecision(4) << ", max|u| = " << r[2] << " m/s, rho/rho0 in [" << std::fixed << r[0] << ", " << r[1]
                      << std::defaultfloat << "], particles lost "
                      << lostTotal;
            if (outflowTotal > 0) std::cout << ", outflow " << outflowTotal;
            std::cout << "\n\n" << std::flush;
            if (tc.writeControl != TimeControl::WriteControl::timeStep) nextWrite = tc.nextWriteTime(t);
        }
        if (stop) {
            std::cout << "Signal " << int(stopSignal) << " received: state written at time " << tc.timeName(t) << "; stopping.\n";
            break;
        }
    }

    const double wall = std::chrono::duration<double>(clock::now() - wallStart).count();
    std::cout << "Timing breakdown (wall clock):\n";
    double accounted = 0;
    for (const auto& [name, s] : timers.entries()) {
        std::cout << "    " << std::left << std::setw(20) << name << std::right << std::fixed << std::setprecision(2)
                  << std::setw(10) << s << " s  " << std::setw(5) << std::setprecision(1) << 100 * s / wall << " %\n" << std::defaultfloat;
        accounted += s;
    }
    const double steps = double(index - ts.index);
    std::cout << "    " << std::left << std::setw(20) << "other" << std::right << std::fixed << std::setprecision(2) << std::setw(10)
              << wall - accounted << " s\n" << std::defaultfloat
              << "Steps " << long(steps) << ", particle-steps/s " << (wall > 0 ? steps * global(double(model->integrated(p))) / wall : 0) << "\n"
              << model->statistics()
              << "Peak memory " << std::fixed << std::setprecision(1) << peakMemoryMiB() << " MiB (" << std::setprecision(0)
              << peakMemoryMiB() * 1048576.0 / double(std::max<std::size_t>(1, p.total())) << " bytes per particle)\n\n" << std::defaultfloat
              << "ExecutionTime = " << std::fixed << std::setprecision(2) << double(std::clock() - cpuStart) / CLOCKS_PER_SEC
              << " s  ClockTime = " << wall << " s\n\nEnd\n" << std::defaultfloat;
    return 0;
}

template int runCase<2>(const RunOptions&, const ModelFactory<2>&);
template int runCase<3>(const RunOptions&, const ModelFactory<3>&);
template Real readTimeFolder<2>(const std::string&, Particles<2>&);
template Real readTimeFolder<3>(const std::string&, Particles<3>&);
template Box<2> readDomain<2>(const std::string&, const Particles<2>&, Real);
template Box<3> readDomain<3>(const std::string&, const Particles<3>&, Real);

}  // namespace sph
