#!/usr/bin/python3
"""soilSPH benchmark suite (issue 5), one command: benchmarks/run [--full].

Runs, on the built tree, with 1 and 2 OpenMP threads:
  - throughput of liquidSph on the reference 2D dam break (4 m x 3 m tank,
    1 m x 2 m column, dp = 0.01 m, c0 = 88 m/s) and on the 3D dam break;
  - the idealised force pass (sphIdealPass), for the ratio in the same run;
  - cost growth: time per step per particle for N = 1e4 ... 1e6 (2D);
  - peak resident memory per particle.
The short runs are each the fastest of three (a shared machine only slows a run).
--full also runs the reference dam break to t = 0.8 s (the reference code: 321 s).
--accuracy instead runs the run-time-against-error study (accuracy.py); with
case names ("dam break", "Poiseuille", "falling head") only those are rerun.
Writes docs/benchmarks/benchmarks.csv, docs/benchmarks/scaling.png and docs/benchmarks.md.
"""
import csv
import datetime
import math
import os
import platform
import re
import shutil
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
BIN = os.path.join(ROOT, "build", "bin")
WORK = os.path.join(ROOT, "build", "benchmarkRuns")
OUT = os.path.join(ROOT, "docs", "benchmarks")
COMPUTE = ("integration", "neighbour search", "density", "walls", "forces", "porosity and drag",
           "coupled kick", "liquid", "soil", "stress")  # the last four: a moving soil's phases


def run(cmd, cwd=None, threads=2):
    env = dict(os.environ, OMP_NUM_THREADS=str(threads))
    r = subprocess.run(cmd, cwd=cwd, env=env, capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit(f"benchmark step failed: {' '.join(cmd)}\n{r.stdout[-2000:]}\n{r.stderr[-2000:]}")
    return r.stdout


def prepare(name, source, edits):
    case = os.path.join(WORK, name)
    shutil.rmtree(case, ignore_errors=True)
    shutil.copytree(source, case, ignore=shutil.ignore_patterns("[0-9]*", "VTK", "postProcessing", "log.*", "aOverDp*",
                                                              "improved_*", "previous_*", "absolute_*", "vanGenuchten*"))
    for (file, entry, value) in edits:
        run([os.path.join(BIN, "sphDictionary"), os.path.join(case, file), "-entry", entry, "-set", value])
    run([os.path.join(BIN, "sphFill"), "-case", case])
    return case


def solve(case, threads, solver="liquidSph"):
    for d in os.listdir(case):
        if d[0].isdigit() and d != "0":
            shutil.rmtree(os.path.join(case, d))
    shutil.rmtree(os.path.join(case, "VTK"), ignore_errors=True)
    shutil.rmtree(os.path.join(case, "postProcessing"), ignore_errors=True)
    log = run([os.path.join(BIN, solver), "-case", case], threads=threads)
    open(os.path.join(case, f"log.{solver}.{threads}"), "w").write(log)
    n = sum(int(v) for v in re.search(r"particles: liquid (\d+), solid (\d+), wall (\d+)", log).groups()[:1])
    total = sum(int(v) for v in re.search(r"particles: liquid (\d+), solid (\d+), wall (\d+)", log).groups())
    steps = int(re.search(r"^Steps (\d+)", log, re.M).group(1))
    wall = float(re.findall(r"ClockTime = ([0-9.]+) s", log)[-1])
    compute = sum(float(s) for name, s in re.findall(r"^    ([a-z ]+?)\s+([0-9.]+) s", log, re.M) if name.strip() in COMPUTE)
    mem = float(re.search(r"Peak memory ([0-9.]+) MiB", log).group(1))
    r = dict(particles=n, total=total, steps=steps, wall_s=wall, compute_s=compute,
             particle_steps_per_s=n * steps / compute if compute > 0 else float("nan"),  # nan: below the timers' 0.01 s
             peak_MiB=mem, bytes_per_particle=mem * 1048576 / total)
    # liquidSph reports its mean liquid neighbour count: wall time per liquid pair
    # interaction (wall pairs not counted), as the idealised pass counts it.
    m = re.search(r"mean ([0-9.e+]+) liquid neighbours per particle", log)
    if m and float(m.group(1)) > 0 and compute > 0:
        r["ns_per_interaction"] = 1e9 * compute / (n * steps * float(m.group(1)))
    return r


def best_of(case, threads, solver="liquidSph", reps=3):
    """The fastest of a few runs: interference from the rest of a shared machine
    only ever slows a run down (seen: the same 1e5-particle block at 4.8 and 5.5 M
    particle-steps/s in two suites)."""
    return min((solve(case, threads, solver) for _ in range(reps)), key=lambda r: r["compute_s"])


def main(full):
    os.makedirs(WORK, exist_ok=True)
    os.makedirs(OUT, exist_ok=True)
    rows = []
    # Runs of a few seconds each: the comparisons below are ratios of them, and
    # one-second runs scattered by +-5 % on this machine.
    ref = prepare("damBreakReference", os.path.join(ROOT, "benchmarks/cases/damBreakReference"),
                  [("system/controlDict", "endTime", "0.05"), ("system/controlDict", "writeInterval", "0.05")])
    d3 = prepare("damBreak3D", os.path.join(ROOT, "tutorials/liquidSph/damBreak3D"),
                 [("system/controlDict", "endTime", "0.04"), ("system/controlDict", "writeInterval", "0.04")])
    for threads in (1, 2):
        for name, case, dim in (("damBreakReference 2D", ref, 2), ("damBreak 3D", d3, 3)):
            r = best_of(case, threads)
            rows.append(dict(benchmark=name, dim=dim, threads=threads, **r))
            print(rows[-1], flush=True)
        pattern = r"particles (\d+) neighbours/particle ([0-9.]+) particle-steps/s ([0-9.e+]+) ns/interaction ([0-9.]+)"
        m = max((re.search(pattern, run([os.path.join(BIN, "sphIdealPass"), "-passes", "400"], threads=threads))  # ~1-2 s each
                 for _ in range(3)), key=lambda m: float(m.group(3)))
        rows.append(dict(benchmark="ideal force pass 2D", dim=2, threads=threads, particles=int(m.group(1)),
                         particle_steps_per_s=float(m.group(3)), ns_per_interaction=float(m.group(4))))
        print(rows[-1], flush=True)
    # Cost growth: a still block of N particles, fixed steps, about 2e7 particle-steps each
    # so that the small cases are not lost in timer resolution.
    for target in (1e4, 1e5, 1e6):
        dp = math.sqrt(0.5 / target)
        steps = int(max(20, 2e7 / target))
        case = prepare(f"block{int(target)}", os.path.join(ROOT, "tutorials/liquidSph/hydrostaticTank"),
                       [("system/fillDict", "dp", repr(dp)), ("system/fillDict", "regions/water/max", "(1 0.5)"),
                        ("system/fillDict", "regions/tank/max", "(1 0.6)"), ("system/controlDict", "adjustTimeStep", "no"),
                        ("system/controlDict", "deltaT", repr(1e-6)), ("system/controlDict", "endTime", repr(steps * 1e-6)),
                        ("system/controlDict", "writeInterval", repr(steps * 1e-6)), ("system/controlDict", "writeFormat", "binary"),
                        ("system/controlDict", "functions", "{}")])
        r = best_of(case, 2)
        rows.append(dict(benchmark="cost growth 2D", dim=2, threads=2, **r))
        print(rows[-1], flush=True)
    # What a scene does not use: the liquid-only dam break in the two-phase solver,
    # and a fixed soil skeleton against the same liquid without soil.
    r = best_of(ref, 2, "soilWaterSph")
    rows.append(dict(benchmark="damBreakReference 2D in soilWaterSph", dim=2, threads=2, **r))
    print(rows[-1], flush=True)
    soilEdits = [("system/fillDict", "dp", "0.0025"), ("system/fillDict", "regions/floor/max", "(0.2 0)"),
                 ("system/fillDict", "regions/soil/max", "(0.2 0.08)"), ("system/fillDict", "regions/water/max", "(0.2 0.16)"),
                 ("constant/domain", "max", "(0.2 0.3)"), ("system/controlDict", "endTime", "0.06"),
                 ("system/controlDict", "writeInterval", "0.06"), ("system/controlDict", "functions", "{}")]
    withSoil = prepare("soilLayer", os.path.join(ROOT, "tutorials/soilWaterSph/saturatedSoil"), soilEdits)
    r = best_of(withSoil, 2, "soilWaterSph")
    rows.append(dict(benchmark="saturated soil layer (fixed skeleton)", dim=2, threads=2, **r))
    print(rows[-1], flush=True)
    noSoil = prepare("soilLayerWithoutSoil", os.path.join(ROOT, "tutorials/soilWaterSph/saturatedSoil"),
                     soilEdits + [("system/fillDict", "regions/soil/porosity", "0.999")])
    os.remove(os.path.join(noSoil, "0", "solid"))  # the same liquid particles, no skeleton
    r = best_of(noSoil, 2, "soilWaterSph")
    rows.append(dict(benchmark="same liquid without soil", dim=2, threads=2, **r))
    print(rows[-1], flush=True)
    # The same layer with a moving skeleton coupled with the water (issue 13): its
    # step is set by the soil's P-wave (E 1e7: about a third of the liquid's), so
    # it runs a shorter time; the comparison is the cost per step.
    mobile = prepare("soilLayerMobile", os.path.join(ROOT, "tutorials/soilWaterSph/saturatedSoil"),
                     soilEdits + [("system/controlDict", "endTime", "0.02"), ("system/controlDict", "writeInterval", "0.02"),
                                  ("constant/soilProperties", "skeleton", "elastoplastic"),
                                  ("constant/soilProperties", "constitutiveLaw", "{ type DruckerPrager; E 1e7; nu 0.3; phi 30; c 0; }"),
                                  ("constant/soilProperties", "mobileSoil", "{ initialStress geostatic; }")])
    r = best_of(mobile, 2, "soilWaterSph")
    rows.append(dict(benchmark="saturated soil layer (moving skeleton)", dim=2, threads=2, **r))
    print(rows[-1], flush=True)
    # The mixer's moving walls (issue 14): the stirred tank's rotating paddle
    # against a dam break of about the same liquid particle count.
    mixer = prepare("stirredTank", os.path.join(ROOT, "tutorials/liquidSph/stirredTank"),
                    [("system/controlDict", "endTime", "1"), ("system/controlDict", "writeInterval", "1"),
                     ("system/controlDict", "functions", "{}")])
    r = best_of(mixer, 2)
    rows.append(dict(benchmark="stirred tank 2D (rotating paddle)", dim=2, threads=2, **r))
    print(rows[-1], flush=True)
    same = prepare("damBreakSameCount", os.path.join(ROOT, "benchmarks/cases/damBreakReference"),
                   [("system/fillDict", "dp", "0.018"), ("system/controlDict", "endTime", "0.1"),
                    ("system/controlDict", "writeInterval", "0.1")])
    r = best_of(same, 2)
    rows.append(dict(benchmark="dam break 2D, the stirred tank's particle count", dim=2, threads=2, **r))
    print(rows[-1], flush=True)
    if full:
        case = prepare("damBreakReferenceFull", os.path.join(ROOT, "benchmarks/cases/damBreakReference"), [])
        r = solve(case, 2)
        rows.append(dict(benchmark="damBreakReference 2D to 0.8 s", dim=2, threads=2, **r))
        print(rows[-1], flush=True)
    report(rows)


def front_speed_error():
    """Front speed dZ/dT over 1.5 <= T <= 3 of the full reference run against Martin & Moyce (a = 1 m)."""
    import numpy as np
    d = np.loadtxt(os.path.join(WORK, "damBreakReferenceFull/postProcessing/front/0/front.dat"), comments="#")
    exp = np.array([[float(v) for v in l.split(",")] for l in open(os.path.join(ROOT, "data/validation/martin_moyce_1952.csv")) if l[:1].isdigit()])
    T, Z = d[:, 0] * math.sqrt(2 * 9.81), d[:, 1] + 0.005
    m, me = (T >= 1.5) & (T <= 3), (exp[:, 0] >= 1.5) & (exp[:, 0] <= 3)
    v, ve = np.polyfit(T[m], Z[m], 1)[0], np.polyfit(exp[me, 0], exp[me, 1], 1)[0]
    return f"front speed {v:.4f} vs Martin & Moyce {ve:.4f} ({100 * (v / ve - 1):+.1f} %)"


def report(rows):
    fields = ["benchmark", "dim", "threads", "particles", "total", "steps", "wall_s", "compute_s",
              "particle_steps_per_s", "ns_per_interaction", "peak_MiB", "bytes_per_particle"]
    with open(os.path.join(OUT, "benchmarks.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=fields)
        w.writeheader()
        for r in rows:
            w.writerow({k: r.get(k, "") for k in fields})
    commit = subprocess.run(["git", "rev-parse", "--short", "HEAD"], cwd=ROOT, capture_output=True, text=True).stdout.strip()
    cpu = next((l.split(":", 1)[1].strip() for l in open("/proc/cpuinfo") if l.startswith("model name")), platform.processor())
    get = lambda name, t: next((r for r in rows if r["benchmark"] == name and r["threads"] == t), None)
    lines = ["# Benchmarks", "",
             f"Generated by `benchmarks/run` on {datetime.date.today()}, commit `{commit}`, {os.cpu_count()} cores ({cpu}).",
             "Throughput counts liquid particles and the compute phases of the solver's timing breakdown",
             "(integration, neighbour search, porosity and drag, density, walls, forces); start-up and output are excluded.",
             "ns / interaction: wall time per liquid-liquid pair (liquidSph and the idealised pass; wall pairs not counted).", "",
             "| benchmark | threads | liquid particles | steps | particle-steps/s | ns / interaction | peak memory / particle |",
             "|---|---|---|---|---|---|---|"]
    for r in rows:
        ns = f"{r['ns_per_interaction']:.2f}" if r.get("ns_per_interaction") else ""
        mem = f"{r['bytes_per_particle']:.0f} B" if "bytes_per_particle" in r else ""
        lines.append(f"| {r['benchmark']} | {r['threads']} | {r['particles']:,} | {r.get('steps', '')} | "
                     f"{r['particle_steps_per_s'] / 1e6:.2f} M | {ns} | {mem} |")
    lines.append("")
    for t in (1, 2):
        s, i = get("damBreakReference 2D", t), get("ideal force pass 2D", t)
        if s and i:
            lines.append(f"- {t} thread(s): solver at {100 * s['particle_steps_per_s'] / i['particle_steps_per_s']:.0f} % of the idealised force pass.")
    l2, sw = get("damBreakReference 2D", 2), get("damBreakReference 2D in soilWaterSph", 2)
    if l2 and sw:
        lines.append(f"- Liquid-only dam break in soilWaterSph: {100 * (l2['particle_steps_per_s'] / sw['particle_steps_per_s'] - 1):+.1f} % time per step against liquidSph (target within 5 %).")
    ws, ns = get("saturated soil layer (fixed skeleton)", 2), get("same liquid without soil", 2)
    if ws and ns:
        cost = lambda r: r["compute_s"] / r["steps"]
        lines.append(f"- Fixed soil skeleton: {100 * (cost(ws) / cost(ns) - 1):+.0f} % time per step against the same liquid without soil (target at most +30 %).")
    ms = get("saturated soil layer (moving skeleton)", 2)
    if ms and ws:
        cost = lambda r: r["compute_s"] / r["steps"]
        lines.append(f"- Moving soil skeleton coupled with the water: {cost(ms) / cost(ws):.2f}x the time per step of the same layer with "
                     f"skeleton fixed (target at most 2x).")
    mx, db = get("stirred tank 2D (rotating paddle)", 2), get("dam break 2D, the stirred tank's particle count", 2)
    if mx and db:
        lines.append(f"- Stirred tank (a rotating paddle, {mx['particles']:,} liquid particles): {100 * mx['particle_steps_per_s'] / db['particle_steps_per_s']:.0f} % "
                     f"of the particle-steps/s of a dam break with {db['particles']:,} (target at least 70 %).")
    s1, s2 = get("damBreakReference 2D", 1), get("damBreakReference 2D", 2)
    if s1 and s2:
        lines.append(f"- 2 threads / 1 thread: {s2['particle_steps_per_s'] / s1['particle_steps_per_s']:.2f}x (target 1.8x).")
    growth = [r for r in rows if r["benchmark"] == "cost growth 2D"]
    if growth:
        base = growth[0]["compute_s"] / (growth[0]["steps"] * growth[0]["particles"])
        lines.append("- Cost per step per particle, relative to N = %s: " % f"{growth[0]['particles']:,}" + ", ".join(
            f"N = {g['particles']:,}: {g['compute_s'] / (g['steps'] * g['particles']) / base:.2f}" for g in growth) + " (target within 0.9-1.1).")
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(figsize=(5, 3.5))
        ax.semilogx([g["particles"] for g in growth], [1e9 * g["compute_s"] / (g["steps"] * g["particles"]) for g in growth], "o-")
        ax.set_xlabel("liquid particles N")
        ax.set_ylabel("ns per particle-step")
        ax.set_ylim(bottom=0)
        ax.grid(alpha=0.3)
        ax.set_title("Cost growth, 2D, 2 threads")
        fig.tight_layout()
        fig.savefig(os.path.join(OUT, "scaling.png"), dpi=120)
        lines.append("")
        lines.append("![cost growth](benchmarks/scaling.png)")
    full = next((r for r in rows if r["benchmark"].endswith("0.8 s")), None)
    if full:
        lines.append(f"- Reference dam break to t = 0.8 s: {full['wall_s']:.0f} s wall time, {full['steps']} steps "
                     f"(reference code: 321 s, 27,559 steps; target 160 s); {front_speed_error()}.")
    open(os.path.join(ROOT, "docs", "benchmarks.md"), "w").write("\n".join(lines) + "\n")
    print("\n".join(lines))


if __name__ == "__main__":
    if "--accuracy" in sys.argv[1:]:
        sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
        import accuracy
        accuracy.main(tuple(a for a in sys.argv[1:] if a in accuracy.CASES))
    else:
        main("--full" in sys.argv[1:])
