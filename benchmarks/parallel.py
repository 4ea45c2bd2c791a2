#!/usr/bin/python3
"""Parallel scaling of liquidSph -parallel (issue 17): benchmarks/run --parallel [--repeats=N].

Strong scaling: the reference 2D dam break (20,000 liquid particles, 0.05 s) and
the 3D dam break (0.04 s), each as the serial run with 1 thread, the parallel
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


def solve_parallel(case, n):
    """liquidSph -parallel on n processes of 1 thread each; the same figures as bench.solve."""
    for d in os.listdir(case):
        if d[0].isdigit() and d != "0":
            shutil.rmtree(os.path.join(case, d))
    decompose(case, n)
    shutil.rmtree(os.path.join(case, "VTK"), ignore_errors=True)
    shutil.rmtree(os.path.join(case, "postProcessing"), ignore_errors=True)
    env = dict(os.environ, OMP_NUM_THREADS="1", OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
    cmd = [MPIRUN, "--oversubscribe", "--bind-to", "none", "-np", str(n), os.path.join(bench.BIN, "liquidSph"), "-parallel",
           "-case", case]
    r = subprocess.run(cmd, env=env, capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit(f"parallel benchmark failed: {' '.join(cmd)}\n{r.stdout[-2000:]}\n{r.stderr[-2000:]}")
    log = r.stdout
    open(os.path.join(case, f"log.liquidSph.np{n}"), "w").write(log)
    return bench.parse_log(log)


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
    blocks = {}
    for n, width in ((1, 0.5), (2, 1.0)):
        blocks[n] = bench.prepare(f"parallelBlock{n}", os.path.join(bench.ROOT, "tutorials/liquidSph/hydrostaticTank"),
                                  [("system/fillDict", "dp", "0.004"), ("system/fillDict", "regions/water/max", f"({width} 0.5)"),
                                   ("system/fillDict", "regions/tank/max", f"({width} 0.6)"),
                                   ("system/controlDict", "adjustTimeStep", "no"), ("system/controlDict", "deltaT", "1e-5"),
                                   ("system/controlDict", "endTime", "0.006"), ("system/controlDict", "writeInterval", "0.006"),
                                   ("system/controlDict", "writeFormat", "binary"), ("system/controlDict", "functions", "{}")])
    runs = {}
    for name, case in (("2D", ref), ("3D", d3)):
        runs[f"{name} serial 1 thread"] = lambda case=case: bench.solve(case, 1)
        runs[f"{name} 1 process"] = lambda case=case: solve_parallel(case, 1)
        runs[f"{name} 2 processes"] = lambda case=case: solve_parallel(case, 2)
        runs[f"{name} serial 2 threads"] = lambda case=case: bench.solve(case, 2)
    runs["block N, 1 process"] = lambda: solve_parallel(blocks[1], 1)
    runs["block 2N, 2 processes"] = lambda: solve_parallel(blocks[2], 2)
    g = bench.interleaved(runs, reps)

    def ratio(a, b):
        return bench.paired(g[a], g[b], lambda x, y: x["particle_steps_per_s"] / y["particle_steps_per_s"])

    ratios = []
    for name in ("2D", "3D"):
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
            w.writerow({"configuration": k, "runs": len(v), **{f: m[f] for f in fields[2:]}})
    commit = subprocess.run(["git", "rev-parse", "--short", "HEAD"], cwd=bench.ROOT, capture_output=True, text=True).stdout.strip()
    lines = ["# Parallel scaling (liquidSph -parallel)", "",
             f"Generated by `benchmarks/run --parallel` on {datetime.date.today()}, commit `{commit}`, {os.cpu_count()} cores; "
             f"load average {bench.LOAD_AT_START} at the start. OpenMPI over shared memory, 1 OpenMP thread per process;",
             f"each configuration ran {reps} times, all interleaved; throughput is the master's compute phases (the halo's",
             "exchanges run inside them: neighbour search, density, walls).", "",
             "| configuration | liquid particles | steps | particle-steps/s |", "|---|---|---|---|"]
    for k, v in g.items():
        m = bench.median_run(v)
        lines.append(f"| {k} | {m['particles']:,} | {m['steps']} | {m['particle_steps_per_s'] / 1e6:.2f} M |")
    lines += ["", "Ratios (median over the rounds, spread in brackets):", ""]
    for text, st in ratios:
        lines.append(f"- {text}: {st['median']:.2f} ({st['lo']:.2f} to {st['hi']:.2f})")
    open(os.path.join(bench.OUT, "parallel.md"), "w").write("\n".join(lines) + "\n")
    print("\n".join(lines))


if __name__ == "__main__":
    reps = next((int(a.split("=")[1]) for a in sys.argv[1:] if a.startswith("--repeats=")), 5)
    main(reps)
