#!/usr/bin/python3
"""soilSPH benchmark suite (issue 5), one command: benchmarks/run [--full] [--repeats=N].

Runs, on the built tree, with 1 and 2 OpenMP threads:
  - throughput of liquidSph on the reference 2D dam break (4 m x 3 m tank,
    1 m x 2 m column, dp = 0.01 m, c0 = 88 m/s) and on the 3D dam break;
  - the idealised force pass (sphIdealPass), for the ratio in the same run;
  - cost growth: time per step per particle for N = 1e4 ... 1e6 (2D);
  - peak resident memory per particle.
Each case runs 5 times (--repeats=N), interleaved with the other side of its
ratios (A B A B ...); the table shows the median run, each ratio its median over
the rounds' pairs and its spread, and a target is met only when the spread is.
--full also runs the reference dam break to t = 0.8 s (the reference code: 321 s).
--accuracy instead runs the run-time-against-error study (accuracy.py); with
case names ("dam break", "Poiseuille", "falling head") only those are rerun;
--reuse re-evaluates the soil mixer's finished runs without running them again.
--parallel instead runs the parallel scaling study (parallel.py: liquidSph -parallel
on 1 and 2 processes, strong and weak scaling).
Writes docs/benchmarks/benchmarks.csv, docs/benchmarks/ratios.csv, docs/benchmarks/scaling.png
and docs/benchmarks.md.
"""
import csv
import datetime
import math
import os
import platform
import re
import shutil
import statistics
import subprocess
import sys

LOAD_AT_START = open("/proc/loadavg").read().split()[0]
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
    return parse_log(log)


def parse_log(log):
    """A solver log's throughput, memory and neighbour figures."""
    counts = [int(v) for v in re.search(r"particles: liquid (\d+), solid (\d+), wall (\d+)", log).groups()]
    n, total = counts[0], sum(counts)
    steps = int(re.search(r"^Steps (\d+)", log, re.M).group(1))
    wall = float(re.findall(r"ClockTime = ([0-9.]+) s", log)[-1])
    compute = sum(float(s) for name, s in re.findall(r"^    ([a-z ]+?)\s+([0-9.]+) s", log, re.M) if name.strip() in COMPUTE)
    mem = float(re.search(r"Peak memory ([0-9.]+) MiB", log).group(1))
    r = dict(particles=n, integrated=counts[0] + counts[1], total=total, steps=steps, wall_s=wall, compute_s=compute,
             particle_steps_per_s=n * steps / compute if compute > 0 else float("nan"),  # nan: below the timers' 0.01 s
             peak_MiB=mem, bytes_per_particle=mem * 1048576 / total,
             # with a moving soil both phases are integrated: the soil mixer's ratio counts them
             integrated_steps_per_s=(counts[0] + counts[1]) * steps / compute if compute > 0 else float("nan"))
    # liquidSph reports its mean liquid neighbour count: wall time per liquid pair
    # interaction (wall pairs not counted), as the idealised pass counts it.
    h = re.search(r"Halo \(the master's, at the end\): (\d+) own (?:liquid|soil) particles, (\d+) ghosts from (\d+)", log)
    if h:  # a parallel run (liquidSph -parallel)
        r.update(own=int(h.group(1)), ghosts=int(h.group(2)), peers=int(h.group(3)))
    m = re.search(r"mean ([0-9.e+]+) liquid neighbours per particle", log)
    if m and float(m.group(1)) > 0 and compute > 0:
        r["ns_per_interaction"] = 1e9 * compute / (n * steps * float(m.group(1)))
    return r


def ideal_pass(threads):
    pattern = r"particles (\d+) neighbours/particle ([0-9.]+) particle-steps/s ([0-9.e+]+) ns/interaction ([0-9.]+)"
    m = re.search(pattern, run([os.path.join(BIN, "sphIdealPass"), "-passes", "400"], threads=threads))  # ~1-2 s
    return dict(particles=int(m.group(1)), particle_steps_per_s=float(m.group(3)), ns_per_interaction=float(m.group(4)))


def interleaved(runs, reps):
    """Runs each named thunk once per round, round-robin (A B C A B C ...), for reps
    rounds: a slow spell of the shared machine then falls on every side of a ratio
    alike. (Each side the fastest of three, run side after side, moved the ratios by
    up to 18 points between two suites on the same commit, issue 17.)"""
    out = {name: [] for name in runs}
    for _ in range(reps):
        for name, f in runs.items():
            out[name].append(f())
            print(name, out[name][-1], flush=True)
    return out


def median_run(results):
    """The run of median throughput: the row the table shows."""
    return sorted(results, key=lambda r: r["particle_steps_per_s"])[len(results) // 2]


def paired(num, den, f):
    """f(a, b) of each round's pair: the median and the spread (min, max) over the rounds."""
    v = sorted(f(a, b) for a, b in zip(num, den))
    return dict(median=statistics.median(v), lo=v[0], hi=v[-1], n=len(v))


def per_step(r):
    return r["compute_s"] / r["steps"]


def main(full, reps):
    os.makedirs(WORK, exist_ok=True)
    os.makedirs(OUT, exist_ok=True)
    groups = {}   # name -> list of runs, in round order
    rows = []     # (benchmark, dim, threads, name): the table's rows, the median run of each
    # Runs of a few seconds each: one-second runs scattered by +-5 % on this machine.
    ref = prepare("damBreakReference", os.path.join(ROOT, "benchmarks/cases/damBreakReference"),
                  [("system/controlDict", "endTime", "0.05"), ("system/controlDict", "writeInterval", "0.05")])
    d3 = prepare("damBreak3D", os.path.join(ROOT, "tutorials/liquidSph/damBreak3D"),
                 [("system/controlDict", "endTime", "0.04"), ("system/controlDict", "writeInterval", "0.04")])
    # The solver against the idealised pass at 1 and 2 threads, and 2 threads against 1: one rotation.
    runs = {}
    for t in (1, 2):
        runs[f"2D {t}"] = lambda t=t: solve(ref, t)
        runs[f"ideal {t}"] = lambda t=t: ideal_pass(t)
        runs[f"3D {t}"] = lambda t=t: solve(d3, t)
        rows += [("damBreakReference 2D", 2, t, f"2D {t}"), ("damBreak 3D", 3, t, f"3D {t}"), ("ideal force pass 2D", 2, t, f"ideal {t}")]
    groups.update(interleaved(runs, reps))
    # Cost growth: a still block of N particles, fixed steps, about 2e7 particle-steps each
    # so that the small cases are not lost in timer resolution.
    runs = {}
    for target in (1e4, 1e5, 1e6):
        dp = math.sqrt(0.5 / target)
        steps = int(max(20, 2e7 / target))
        case = prepare(f"block{int(target)}", os.path.join(ROOT, "tutorials/liquidSph/hydrostaticTank"),
                       [("system/fillDict", "dp", repr(dp)), ("system/fillDict", "regions/water/max", "(1 0.5)"),
                        ("system/fillDict", "regions/tank/max", "(1 0.6)"), ("system/controlDict", "adjustTimeStep", "no"),
                        ("system/controlDict", "deltaT", repr(1e-6)), ("system/controlDict", "endTime", repr(steps * 1e-6)),
                        ("system/controlDict", "writeInterval", repr(steps * 1e-6)), ("system/controlDict", "writeFormat", "binary"),
                        ("system/controlDict", "functions", "{}")])
        runs[f"block {int(target)}"] = lambda case=case: solve(case, 2)
        rows.append(("cost growth 2D", 2, 2, f"block {int(target)}"))
    groups.update(interleaved(runs, reps))
    # What a scene does not use: the liquid-only dam break in the two-phase solver,
    # and a fixed soil skeleton against the same liquid without soil. And the same
    # layer with a moving skeleton coupled with the water (issue 13): its step is
    # set by the soil's P-wave (E 1e7: about a third of the liquid's), so it runs a
    # shorter time; the comparison is the cost per step.
    soilEdits = [("system/fillDict", "dp", "0.0025"), ("system/fillDict", "regions/floor/max", "(0.2 0)"),
                 ("system/fillDict", "regions/soil/max", "(0.2 0.08)"), ("system/fillDict", "regions/water/max", "(0.2 0.16)"),
                 ("constant/domain", "max", "(0.2 0.3)"), ("system/controlDict", "endTime", "0.06"),
                 ("system/controlDict", "writeInterval", "0.06"), ("system/controlDict", "functions", "{}")]
    withSoil = prepare("soilLayer", os.path.join(ROOT, "tutorials/soilWaterSph/saturatedSoil"), soilEdits)
    noSoil = prepare("soilLayerWithoutSoil", os.path.join(ROOT, "tutorials/soilWaterSph/saturatedSoil"),
                     soilEdits + [("system/fillDict", "regions/soil/porosity", "0.999")])
    os.remove(os.path.join(noSoil, "0", "solid"))  # the same liquid particles, no skeleton
    mobile = prepare("soilLayerMobile", os.path.join(ROOT, "tutorials/soilWaterSph/saturatedSoil"),
                     soilEdits + [("system/controlDict", "endTime", "0.01"), ("system/controlDict", "writeInterval", "0.01"),
                                  ("constant/soilProperties", "skeleton", "elastoplastic"),
                                  ("constant/soilProperties", "constitutiveLaw", "{ type DruckerPrager; E 1e7; nu 0.3; phi 30; c 0; }"),
                                  ("constant/soilProperties", "mobileSoil", "{ initialStress geostatic; }")])
    # The mixer's moving walls (issue 14): the stirred tank's rotating paddle
    # against a dam break of about the same liquid particle count.
    mixer = prepare("stirredTank", os.path.join(ROOT, "tutorials/liquidSph/stirredTank"),
                    [("system/controlDict", "endTime", "1"), ("system/controlDict", "writeInterval", "1"),
                     ("system/controlDict", "functions", "{}")])
    same = prepare("damBreakSameCount", os.path.join(ROOT, "benchmarks/cases/damBreakReference"),
                   [("system/fillDict", "dp", "0.018"), ("system/controlDict", "endTime", "0.1"),
                    ("system/controlDict", "writeInterval", "0.1")])
    # The soil mixer (issue 14): paddleMixer2D's first 0.3 s (moving soil with its
    # water and the agent, two rotating shafts, its mixing index and loads), against
    # a dam break of about its soil and liquid particle count (4,480; 5,000 here).
    soilMixer = prepare("paddleMixer2D", os.path.join(ROOT, "tutorials/soilMixer/paddleMixer2D"),
                        [("system/controlDict", "endTime", "0.3"), ("system/controlDict", "writeInterval", "0.3")])
    # The same mixer without the soil's wall contact (soil and pore water): what the contact costs.
    soilMixerNoContact = prepare("paddleMixer2DNoContact", os.path.join(ROOT, "tutorials/soilMixer/paddleMixer2D"),
                                 [("system/controlDict", "endTime", "0.3"), ("system/controlDict", "writeInterval", "0.3"),
                                  ("constant/soilProperties", "mobileSoil/wallContact", "0")])
    mixerCount = prepare("damBreakMixerCount", os.path.join(ROOT, "benchmarks/cases/damBreakReference"),
                         [("system/fillDict", "dp", "0.02"), ("system/controlDict", "endTime", "0.1"),
                          ("system/controlDict", "writeInterval", "0.1")])
    # A 3D saturated soil at low porosity (the waterContent box in 3D, n = 0.12):
    # spread pore water 1.5 dp apart under free water, an adaptive h that varies
    # 1.8 times between them (the water's list, issue 17).
    soil3D = prepare("soil3DLowPorosity", os.path.join(ROOT, "tutorials/soilWaterSph/waterContent"),
                     [("system/fillDict", "dimension", "3"), ("system/fillDict", "regions/floor/min", "(0 -0.02 0)"),
                      ("system/fillDict", "regions/floor/max", "(0.04 0 0.04)"), ("system/fillDict", "regions/soil/min", "(0 0 0)"),
                      ("system/fillDict", "regions/soil/max", "(0.04 0.08 0.04)"), ("system/fillDict", "regions/water/min", "(0 0 0)"),
                      ("system/fillDict", "regions/water/max", "(0.04 0.16 0.04)"), ("system/fillDict", "regions/soil/porosity", "0.12"),
                      ("constant/soilProperties", "waterContent/thetaS", "0.12"), ("constant/domain", "min", "(0 -0.02 0)"),
                      ("constant/domain", "max", "(0.04 0.3 0.04)"), ("constant/domain", "periodic", "(x z)"),
                      ("constant/g", "value", "(0 -9.81 0)"), ("system/controlDict", "endTime", "0.05"),
                      ("system/controlDict", "writeInterval", "0.05"), ("system/controlDict", "functions", "{}")])
    runs = {"liquidSph 2": lambda: solve(ref, 2), "soilWaterSph liquid": lambda: solve(ref, 2, "soilWaterSph"),
            "soil 3D low porosity": lambda: solve(soil3D, 2, "soilWaterSph"),
            "fixed skeleton": lambda: solve(withSoil, 2, "soilWaterSph"), "no soil": lambda: solve(noSoil, 2, "soilWaterSph"),
            "moving skeleton": lambda: solve(mobile, 2, "soilWaterSph"),
            "stirred tank": lambda: solve(mixer, 2), "dam break same count": lambda: solve(same, 2),
            "soil mixer": lambda: solve(soilMixer, 2, "soilWaterSph"), "dam break mixer count": lambda: solve(mixerCount, 2),
            "soil mixer no contact": lambda: solve(soilMixerNoContact, 2, "soilWaterSph")}
    groups.update(interleaved(runs, reps))
    rows += [("damBreakReference 2D in soilWaterSph", 2, 2, "soilWaterSph liquid"),
             ("saturated soil layer (fixed skeleton)", 2, 2, "fixed skeleton"), ("same liquid without soil", 2, 2, "no soil"),
             ("saturated soil layer (moving skeleton)", 2, 2, "moving skeleton"),
             ("saturated soil 3D, n = 0.12 (spread pore water)", 3, 2, "soil 3D low porosity"),
             ("stirred tank 2D (rotating paddle)", 2, 2, "stirred tank"),
             ("dam break 2D, the stirred tank's particle count", 2, 2, "dam break same count"),
             ("paddle mixer 2D (moving soil and water, two shafts)", 2, 2, "soil mixer"),
             ("dam break 2D, the soil mixer's particle count", 2, 2, "dam break mixer count"),
             ("paddle mixer 2D without the soil's wall contact", 2, 2, "soil mixer no contact")]
    table = [dict(benchmark=b, dim=d, threads=t, runs=len(groups[k]), **median_run(groups[k])) for b, d, t, k in rows]
    if full:
        case = prepare("damBreakReferenceFull", os.path.join(ROOT, "benchmarks/cases/damBreakReference"), [])
        r = solve(case, 2)
        table.append(dict(benchmark="damBreakReference 2D to 0.8 s", dim=2, threads=2, runs=1, **r))
        print(table[-1], flush=True)
    report(table, ratios(groups), reps)


def ratios(g):
    """The suite's ratios, each over the rounds' pairs: (statement, pair stats, format, target kind, target)."""
    pss = lambda a, b: a["particle_steps_per_s"] / b["particle_steps_per_s"]
    out = []
    for t in (1, 2):
        out.append((f"{t} thread(s): solver at {{}} of the idealised force pass", paired(g[f"2D {t}"], g[f"ideal {t}"], pss),
                    "pct", None, None))
    out.append(("Liquid-only dam break in soilWaterSph: {} time per step against liquidSph",
                paired(g["soilWaterSph liquid"], g["liquidSph 2"], lambda a, b: per_step(a) / per_step(b) - 1), "signed", "within", 0.05))
    out.append(("Fixed soil skeleton: {} time per step against the same liquid without soil",
                paired(g["fixed skeleton"], g["no soil"], lambda a, b: per_step(a) / per_step(b) - 1), "signed", "at most", 0.30))
    out.append(("Moving soil skeleton coupled with the water: {} the time per step of the same layer with skeleton fixed",
                paired(g["moving skeleton"], g["fixed skeleton"], lambda a, b: per_step(a) / per_step(b)), "times", "at most", 2.0))
    out.append(("Stirred tank (a rotating paddle): {} of the particle-steps/s of a dam break with about the same liquid particle count",
                paired(g["stirred tank"], g["dam break same count"], pss), "pct", "at least", 0.70))
    out.append(("Soil mixer (paddleMixer2D, soil and water both moving): {} of the particle-steps/s of a dam break with "
                "about the same particle count (soil and liquid counted)",
                paired(g["soil mixer"], g["dam break mixer count"],
                       lambda a, b: a["integrated_steps_per_s"] / b["integrated_steps_per_s"]), "pct", "at least", 0.70))
    out.append(("Soil mixer: the soil's wall contact (soil and pore water) takes {} the time per step of the same mixer without it",
                paired(g["soil mixer"], g["soil mixer no contact"], lambda a, b: per_step(a) / per_step(b)), "times", None, None))
    out.append(("2 threads / 1 thread (2D dam break): {}", paired(g["2D 2"], g["2D 1"], pss), "times", "at least", 1.8))
    cost = lambda r: r["compute_s"] / (r["steps"] * r["particles"])
    for n in ("1e5", "1e6"):
        key = f"block {int(float(n))}"
        out.append((f"Cost per step per particle at N = {n} against N = 1e4: {{}}",
                    paired(g[key], g["block 10000"], lambda a, b: cost(a) / cost(b)), "times", "band", (0.9, 1.1)))
    return out


def verdict(st, kind, target):
    """Met only when the whole spread [lo, hi] meets the target; missed when none of it does."""
    if kind is None:
        return ""
    lo, hi = st["lo"], st["hi"]
    if kind == "band":
        a, b = target
    else:
        a, b = {"at most": (-math.inf, target), "at least": (target, math.inf), "within": (-target, target)}[kind]
    if a <= lo and hi <= b:
        return "met"
    if hi < a or lo > b:
        return "missed"
    return "not decided: the spread straddles the target"


def fmt(v, form):
    return {"pct": f"{100 * v:.0f} %", "signed": f"{100 * v:+.1f} %", "times": f"{v:.2f}x"}[form]


def target_text(kind, target, form):
    if kind is None:
        return ""
    if kind == "band":
        return f"target {target[0]:.1f}-{target[1]:.1f}"
    return f"target {kind} {fmt(target, form).lstrip('+')}"


def front_speed_error():
    """Front speed dZ/dT over 1.5 <= T <= 3 of the full reference run against Martin & Moyce (a = 1 m)."""
    import numpy as np
    d = np.loadtxt(os.path.join(WORK, "damBreakReferenceFull/postProcessing/front/0/front.dat"), comments="#")
    exp = np.array([[float(v) for v in l.split(",")] for l in open(os.path.join(ROOT, "data/validation/martin_moyce_1952.csv")) if l[:1].isdigit()])
    T, Z = d[:, 0] * math.sqrt(2 * 9.81), d[:, 1] + 0.005
    m, me = (T >= 1.5) & (T <= 3), (exp[:, 0] >= 1.5) & (exp[:, 0] <= 3)
    v, ve = np.polyfit(T[m], Z[m], 1)[0], np.polyfit(exp[me, 0], exp[me, 1], 1)[0]
    return f"front speed {v:.4f} vs Martin & Moyce {ve:.4f} ({100 * (v / ve - 1):+.1f} %)"


def report(rows, ratio_list, reps):
    fields = ["benchmark", "dim", "threads", "runs", "particles", "total", "steps", "wall_s", "compute_s",
              "particle_steps_per_s", "integrated_steps_per_s", "ns_per_interaction", "peak_MiB", "bytes_per_particle"]
    with open(os.path.join(OUT, "benchmarks.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=fields)
        w.writeheader()
        for r in rows:
            w.writerow({k: r.get(k, "") for k in fields})
    with open(os.path.join(OUT, "ratios.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["ratio", "median", "min", "max", "pairs", "target", "verdict"])
        for text, st, form, kind, target in ratio_list:
            w.writerow([text.format("x"), f"{st['median']:.4f}", f"{st['lo']:.4f}", f"{st['hi']:.4f}", st["n"],
                        target_text(kind, target, form), verdict(st, kind, target)])
    commit = subprocess.run(["git", "rev-parse", "--short", "HEAD"], cwd=ROOT, capture_output=True, text=True).stdout.strip()
    cpu = next((l.split(":", 1)[1].strip() for l in open("/proc/cpuinfo") if l.startswith("model name")), platform.processor())
    lines = ["# Benchmarks", "",
             f"Generated by `benchmarks/run` on {datetime.date.today()}, commit `{commit}`, {os.cpu_count()} cores ({cpu}); "
             f"load average {LOAD_AT_START} at the start (it must be near 0: nothing else may run).",
             "Throughput counts liquid particles and the compute phases of the solver's timing breakdown",
             "(integration, neighbour search, porosity and drag, density, walls, forces); start-up and output are excluded.",
             "The soil mixer's ratio counts its soil and liquid particles, both integrated (benchmarks.csv: integrated_steps_per_s).",
             "ns / interaction: wall time per liquid-liquid pair (liquidSph and the idealised pass; wall pairs not counted).",
             f"Each benchmark ran {reps} times, the cases of each group interleaved (A B C A B C ...); a row shows its median run.", "",
             "| benchmark | threads | liquid particles | steps | particle-steps/s | ns / interaction | peak memory / particle |",
             "|---|---|---|---|---|---|---|"]
    for r in rows:
        ns = f"{r['ns_per_interaction']:.2f}" if r.get("ns_per_interaction") else ""
        mem = f"{r['bytes_per_particle']:.0f} B" if "bytes_per_particle" in r else ""
        lines.append(f"| {r['benchmark']} | {r['threads']} | {r['particles']:,} | {r.get('steps', '')} | "
                     f"{r['particle_steps_per_s'] / 1e6:.2f} M | {ns} | {mem} |")
    lines += ["", f"Ratios: the median over the {reps} rounds' pairs, with the spread (smallest to largest pair). "
              "A target is met only when the whole spread meets it.", ""]
    for text, st, form, kind, target in ratio_list:
        tt = target_text(kind, target, form)
        v = verdict(st, kind, target)
        lines.append(f"- {text.format(fmt(st['median'], form))} (spread {fmt(st['lo'], form)} to {fmt(st['hi'], form)})"
                     + (f"; {tt}: **{v}**" if tt else "") + ".")
    growth = [r for r in rows if r["benchmark"] == "cost growth 2D"]
    if growth:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(figsize=(5, 3.5))
        ax.semilogx([g["particles"] for g in growth], [1e9 * g["compute_s"] / (g["steps"] * g["particles"]) for g in growth], "o-")
        ax.set_xlabel("liquid particles N")
        ax.set_ylabel("ns per particle-step")
        ax.set_ylim(bottom=0)
        ax.grid(alpha=0.3)
        ax.set_title("Cost growth, 2D, 2 threads (median runs)")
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
    if "--parallel" in sys.argv[1:]:
        sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
        import parallel
        parallel.main(next((int(a.split("=")[1]) for a in sys.argv[1:] if a.startswith("--repeats=")), 5))
    elif "--accuracy" in sys.argv[1:]:
        sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
        import accuracy
        accuracy.main(tuple(a for a in sys.argv[1:] if a in accuracy.CASES), reuse="--reuse" in sys.argv[1:])
    else:
        reps = next((int(a.split("=")[1]) for a in sys.argv[1:] if a.startswith("--repeats=")), 5)
        if reps < 1:
            sys.exit("benchmarks/run: --repeats=N needs N >= 1")
        main("--full" in sys.argv[1:], reps)
