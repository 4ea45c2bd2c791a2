#!/usr/bin/python3
"""Parallel scaling of liquidSph and soilWaterSph -parallel (issue 17): benchmarks/run --parallel [--repeats=N].

Strong scaling: the reference 2D dam break (20,000 liquid particles, 0.05 s),
the 3D dam break (0.04 s) and, for soilWaterSph with a fixed skeleton, a water
column over a porous bed (tutorials/soilWaterSph/porousBedParallel: 3,200
liquid and 3,200 soil particles, its first 0.1 s) and a dry moving soil
(tutorials/soilWaterSph/columnCollapseParallel at H/dp 50: 5,000 soil
particles, its first 0.1 s), each as the serial run with 1 thread, the parallel
path on 1 process (its overhead), 2 processes of 1 thread each, and the serial
run with 2 OpenMP threads (the same 2 cores shared the other way).
Weak scaling: a still block of water, 1 process with N particles against 2
processes with 2N (the block twice as wide).
Each configuration runs --repeats times (default 5), all of them interleaved
(A B C D A B C D ...); the table shows medians, each ratio its median over the
rounds and its spread. Writes docs/benchmarks/parallel.csv and docs/benchmarks/parallel.md.
"""
import csv
import datetime
import math
import os
import shutil
import statistics
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import run as bench  # noqa: E402

MPIRUN = shutil.which("mpirun")


def decompose(case, n):
    for d in os.listdir(case):
        if d.startswith("processor"):
            shutil.rmtree(os.path.join(case, d))
    with open(os.path.join(case, "system", "decomposeParDict"), "w") as f:
        f.write("FoamFile { version 2.0; format ascii; class dictionary; object decomposeParDict; }\n"
                f"numberOfSubdomains {n};\nmethod rcb;\n")
    bench.run([os.path.join(bench.BIN, "decomposeCase"), "-case", case, "-time", "0"])


def solve_parallel(case, n, solver="liquidSph"):
    """<solver> -parallel on n processes of 1 thread each; the same figures as bench.solve."""
    for d in os.listdir(case):
        if d[0].isdigit() and d != "0":
            shutil.rmtree(os.path.join(case, d))
    decompose(case, n)
    shutil.rmtree(os.path.join(case, "VTK"), ignore_errors=True)
    shutil.rmtree(os.path.join(case, "postProcessing"), ignore_errors=True)
    env = dict(os.environ, OMP_NUM_THREADS="1", OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
    cmd = [MPIRUN, "--oversubscribe", "--bind-to", "none", "-np", str(n), os.path.join(bench.BIN, solver), "-parallel",
           "-case", case]
    r = subprocess.run(cmd, env=env, capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit(f"parallel benchmark failed: {' '.join(cmd)}\n{r.stdout[-2000:]}\n{r.stderr[-2000:]}")
    log = r.stdout
    open(os.path.join(case, f"log.{solver}.np{n}"), "w").write(log)
    return bench.parse_log(log)


# The model of docs/parallel.md: the 3D twin-shaft mixer of issue 17 (a trough
# 0.5 x 0.3 x 0.3 m at dp = 5 mm: 100 x 60 x 60 dp, 360,000 particles, 1e5 steps).
MIXER = (100.0, 60.0, 60.0)
HALO = 2 * 1.5 * 1.1       # support 2h at h = 1.5 dp, plus the skin (0.1 of it) [dp]
ALPHA, BETA = 2e-6, 5e9    # message latency [s] and bandwidth [B/s]: InfiniBand-class, assumed
GHOST_BYTES = 80           # per ghost per step: x, v, rho, m after the drift; rho, p after the EOS
REDUCTIONS = 4             # per step: the step and its limit, the build decision, the step report


def bisect(box, parts):
    """Recursive bisection of a box of uniformly spread particles: (lo, hi) per part."""
    lo, hi = box
    if parts == 1:
        return [box]
    axis = max(range(3), key=lambda d: hi[d] - lo[d])
    lower = parts // 2
    cut = lo[axis] + (hi[axis] - lo[axis]) * lower / parts
    a_hi, b_lo = list(hi), list(lo)
    a_hi[axis] = b_lo[axis] = cut
    return bisect((lo, tuple(a_hi)), lower) + bisect((tuple(b_lo), hi), parts - lower)


def model_row(parts, c, eps):
    boxes = bisect(((0.0, 0.0, 0.0), MIXER), parts)
    worst = None
    for lo, hi in boxes:
        own = 1.0
        grown = 1.0
        for d in range(3):
            inner = (lo[d] > 0) + (hi[d] < MIXER[d])  # faces with a neighbour across them
            own *= hi[d] - lo[d]
            grown *= hi[d] - lo[d] + HALO * inner
        ghosts = grown - own
        peers = sum(1 for lo2, hi2 in boxes if (lo2, hi2) != (lo, hi) and
                    all(max(lo2[d] - hi[d], lo[d] - hi2[d], 0) < HALO for d in range(3)))
        t = (c * (own + eps * ghosts) + 3 * 2 * peers * ALPHA + GHOST_BYTES * ghosts / BETA
             + REDUCTIONS * 2 * ALPHA * max(1.0, math.log2(parts)))
        if worst is None or t > worst[0]:
            worst = (t, own, ghosts, peers)
    t, own, ghosts, peers = worst
    serial = c * MIXER[0] * MIXER[1] * MIXER[2]
    return dict(P=parts, own=own, ghosts=ghosts, peers=peers, step_ms=1e3 * t, efficiency=serial / (parts * t),
                hours=1e5 * t / 3600)


def main(reps):
    os.makedirs(bench.WORK, exist_ok=True)
    os.makedirs(bench.OUT, exist_ok=True)
    if not MPIRUN:
        sys.exit("benchmarks/run --parallel: no mpirun on PATH (install openmpi-bin)")
    ref = bench.prepare("parallelDamBreak", os.path.join(bench.ROOT, "benchmarks/cases/damBreakReference"),
                        [("system/controlDict", "endTime", "0.05"), ("system/controlDict", "writeInterval", "0.05"),
                         ("system/controlDict", "functions", "{}")])
    d3 = bench.prepare("parallelDamBreak3D", os.path.join(bench.ROOT, "tutorials/liquidSph/damBreak3D"),
                       [("system/controlDict", "endTime", "0.04"), ("system/controlDict", "writeInterval", "0.04"),
                        ("system/controlDict", "functions", "{}")])
    bed = bench.prepare("parallelPorousBed", os.path.join(bench.ROOT, "tutorials/soilWaterSph/porousBedParallel"),
                        [("system/controlDict", "endTime", "0.1"), ("system/controlDict", "writeInterval", "0.1"),
                         ("system/controlDict", "functions", "{}")])
    dry = bench.prepare("parallelCollapse", os.path.join(bench.ROOT, "tutorials/soilWaterSph/columnCollapseParallel"),
                        [("system/fillDict", "dp", "0.002"), ("system/controlDict", "endTime", "0.1"),
                         ("system/controlDict", "writeInterval", "0.1"), ("system/controlDict", "functions", "{}")])
    blocks = {}
    for n, width in ((1, 0.5), (2, 1.0)):
        blocks[n] = bench.prepare(f"parallelBlock{n}", os.path.join(bench.ROOT, "tutorials/liquidSph/hydrostaticTank"),
                                  [("system/fillDict", "dp", "0.004"), ("system/fillDict", "regions/water/max", f"({width} 0.5)"),
                                   ("system/fillDict", "regions/tank/max", f"({width} 0.6)"),
                                   ("system/controlDict", "adjustTimeStep", "no"), ("system/controlDict", "deltaT", "1e-5"),
                                   ("system/controlDict", "endTime", "0.006"), ("system/controlDict", "writeInterval", "0.006"),
                                   ("system/controlDict", "writeFormat", "binary"), ("system/controlDict", "functions", "{}")])
    runs = {}
    for name, case, solver in (("2D", ref, "liquidSph"), ("3D", d3, "liquidSph"), ("soil 2D", bed, "soilWaterSph"),
                               ("dry soil 2D", dry, "soilWaterSph")):
        runs[f"{name} serial 1 thread"] = lambda case=case, solver=solver: bench.solve(case, 1, solver)
        runs[f"{name} 1 process"] = lambda case=case, solver=solver: solve_parallel(case, 1, solver)
        runs[f"{name} 2 processes"] = lambda case=case, solver=solver: solve_parallel(case, 2, solver)
        runs[f"{name} serial 2 threads"] = lambda case=case, solver=solver: bench.solve(case, 2, solver)
    runs["block N, 1 process"] = lambda: solve_parallel(blocks[1], 1)
    runs["block 2N, 2 processes"] = lambda: solve_parallel(blocks[2], 2)
    g = bench.interleaved(runs, reps)

    def speed(r):  # the liquid's particle-steps, or a dry soil's
        return r["particle_steps_per_s"] if r["particles"] else r["integrated_steps_per_s"]

    def ratio(a, b):
        return bench.paired(g[a], g[b], lambda x, y: speed(x) / speed(y))

    ratios = []
    for name in ("2D", "3D", "soil 2D", "dry soil 2D"):
        ratios += [(f"{name}: the parallel path on 1 process against the serial run (1 thread)", ratio(f"{name} 1 process", f"{name} serial 1 thread")),
                   (f"{name}: strong scaling, 2 processes against 1 (speed-up; efficiency = half of it)", ratio(f"{name} 2 processes", f"{name} 1 process")),
                   (f"{name}: 2 processes against 2 OpenMP threads", ratio(f"{name} 2 processes", f"{name} serial 2 threads"))]
    ratios.append(("weak scaling: 2N particles on 2 processes against N on 1 (2 = perfect)", ratio("block 2N, 2 processes", "block N, 1 process")))
    fields = ["configuration", "runs", "particles", "steps", "compute_s", "particle_steps_per_s"]
    with open(os.path.join(bench.OUT, "parallel.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=fields)
        w.writeheader()
        for k, v in g.items():
            m = bench.median_run(v)
            w.writerow({"configuration": k, "runs": len(v), "particles": m["particles"] or m["integrated"], "steps": m["steps"],
                        "compute_s": m["compute_s"], "particle_steps_per_s": speed(m)})
    commit = subprocess.run(["git", "rev-parse", "--short", "HEAD"], cwd=bench.ROOT, capture_output=True, text=True).stdout.strip()
    lines = ["# Parallel scaling (liquidSph and soilWaterSph -parallel)", "",
             f"Generated by `benchmarks/run --parallel` on {datetime.date.today()}, commit `{commit}`, {os.cpu_count()} cores; "
             f"load average {bench.LOAD_AT_START} at the start. OpenMPI over shared memory, 1 OpenMP thread per process;",
             f"each configuration ran {reps} times, all interleaved; throughput is the master's compute phases (the halo's",
             "exchanges run inside them: neighbour search, density, walls).", "",
             "| configuration | particles (liquid, or the dry soil's) | steps | particle-steps/s |", "|---|---|---|---|"]
    for k, v in g.items():
        m = bench.median_run(v)
        lines.append(f"| {k} | {m['particles'] or m['integrated']:,} | {m['steps']} | {speed(m) / 1e6:.2f} M |")
    lines += ["", "Ratios (median over the rounds, spread in brackets):", ""]
    for text, st in ratios:
        lines.append(f"- {text}: {st['median']:.2f} ({st['lo']:.2f} to {st['hi']:.2f})")
    # The model's constants from this run: c, the 3D compute per owned particle-step
    # on one process; eps, what a ghost costs the 2-process master beyond its own
    # particles' share (exchanges and imbalance included: an upper bound).
    one, two = bench.median_run(g["3D 1 process"]), bench.median_run(g["3D 2 processes"])
    c = one["compute_s"] / (one["particles"] * one["steps"])
    eps = max(0.0, (two["compute_s"] / two["steps"] - c * two["own"]) / (c * two["ghosts"])) if two.get("ghosts") else float("nan")
    lines += ["", f"Model constants (docs/parallel.md): c = {1e6 * c:.2f} us per owned particle-step (3D, 1 process, 1 thread); "
              f"eps = {eps:.2f} (the 2-process master: {two.get('own')} own particles, {two.get('ghosts')} ghosts).", "",
              "The 3D mixer of issue 17 (100 x 60 x 60 dp, 360,000 particles, 1e5 steps), modelled with them "
              f"(latency {ALPHA * 1e6:g} us, bandwidth {BETA / 1e9:g} GB/s assumed; the slowest subdomain sets the step):", "",
              "| processes | particles per process | ghosts | neighbours | step [ms] | efficiency | 10 s of mixing [h] |",
              "|---|---|---|---|---|---|---|"]
    for parts in (1, 2, 8, 64, 360, 1024):
        m = model_row(parts, c, eps)
        lines.append(f"| {parts} | {m['own']:,.0f} | {m['ghosts']:,.0f} | {m['peers']} | {m['step_ms']:.2f} | "
                     f"{m['efficiency']:.2f} | {m['hours']:.2f} |")
    open(os.path.join(bench.OUT, "parallel.md"), "w").write("\n".join(lines) + "\n")
    print("\n".join(lines))


if __name__ == "__main__":
    reps = next((int(a.split("=")[1]) for a in sys.argv[1:] if a.startswith("--repeats=")), 5)
    main(reps)
