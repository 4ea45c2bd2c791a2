#!/usr/bin/python3
"""Surge front of the dam-break runs against Martin & Moyce (1952), check C4.

Reads aOverDp<N>/postProcessing/front/0/front.dat (time, front position of the
outermost connected liquid particle centre) for each resolution N given on the
command line. The front of the liquid is that centre plus dp/2. No time shift
and no tuned coefficient. Writes frontError.dat and front.png.
"""
import math
import os
import sys

import numpy as np

A = 1.0        # column width [m] (system/fillDict)
G = 9.81
HERE = os.path.dirname(os.path.abspath(__file__))
# The experiment's data ship with the toolkit (data/validation/, source in its header).
DATA = os.path.normpath(os.path.join(HERE, "../../../data/validation/martin_moyce_1952.csv"))


def run_time(log):
    """Last 'ClockTime = X s' of a solver log (wall time of the run)."""
    import re
    times = re.findall(r"ClockTime = ([0-9.]+) s", open(log).read()) if os.path.exists(log) else []
    return float(times[-1]) if times else float("nan")


def experiment():
    if not os.path.isfile(DATA):
        sys.exit(f"frontError.py: the Martin & Moyce data {DATA} is missing "
                 "(it is part of the repository: restore data/validation/)")
    rows = [l.split(",") for l in open(DATA) if l[:1].isdigit()]
    return np.array([[float(t), float(z)] for t, z in rows])


def simulated(n):
    path = os.path.join(HERE, f"aOverDp{n}", "postProcessing", "front", "0", "front.dat")
    if not os.path.isfile(path):
        sys.exit(f"frontError.py: no front recorded for a/dp = {n}: {path} is missing (run ./Allrun)")
    d = np.loadtxt(path, comments="#")
    dp = A / n
    return d[:, 0] * math.sqrt(2 * G / A), (d[:, 1] + dp / 2) / A


def speed(T, Z, lo=1.5, hi=3.0):
    m = (T >= lo) & (T <= hi)
    return np.polyfit(T[m], Z[m], 1)[0]


def main(res):
    exp = experiment()
    vexp = speed(exp[:, 0], exp[:, 1])
    out, curves = [], {}
    for n in res:
        T, Z = simulated(n)
        curves[n] = (T, Z)
        zs = np.interp(exp[:, 0], T, Z)
        mre = np.mean(np.abs(zs - exp[:, 1]) / exp[:, 1])
        v = speed(T, Z)
        out.append((n, mre, v, v / vexp - 1, run_time(os.path.join(HERE, f"aOverDp{n}", "log.liquidSph"))))
    lines = ["# Martin & Moyce (1952) dam break, check C4 (docs/theory.md, Physical checks)",
             f"# experiment front speed dZ/dT over 1.5 <= T <= 3: {vexp:.4f}",
             "# a/dp  meanRelErrorZ  frontSpeed  speedError  wallTime[s]"]
    for n, mre, v, e, wt in out:
        lines.append(f"{n:6d}  {mre:13.4f}  {v:10.4f}  {e:+10.4f}  {wt:11.1f}")
    if len(res) >= 2:
        (n1, (T1, Z1)), (n2, (T2, Z2)) = list(curves.items())[-2:]
        Tc = np.linspace(max(T1[0], T2[0]), 3.3, 200)
        diff = np.max(np.abs(np.interp(Tc, T1, Z1) - np.interp(Tc, T2, Z2)))
        lines.append(f"# convergence: max |Z(a/dp={n1}) - Z(a/dp={n2})| over T <= 3.3 = {diff:.4f} a")
    text = "\n".join(lines)
    open(os.path.join(HERE, "frontError.dat"), "w").write(text + "\n")
    print(text)

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(6, 4.5))
    ax.plot(exp[:, 0], exp[:, 1], "ko", label="Martin & Moyce (1952)")
    for n, (T, Z) in curves.items():
        ax.plot(T, Z, "-", label=f"soilSPH a/dp = {n}")
    ax.set_xlabel(r"$T = t\sqrt{2g/a}$")
    ax.set_ylabel(r"$Z = x/a$")
    ax.set_xlim(0, 3.5)
    ax.set_ylim(1, 4.5)
    ax.grid(alpha=0.3)
    ax.legend()
    ax.set_title("Dam break surge front (check C4)")
    fig.tight_layout()
    fig.savefig(os.path.join(HERE, "front.png"), dpi=120)


if __name__ == "__main__":
    main([int(a) for a in sys.argv[1:]] or [25, 50, 100])
