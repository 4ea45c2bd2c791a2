#!/usr/bin/python3
"""Submerged slopes and a submerged column collapse (issue 13, validation 4).

Slopes (cases slope<beta>): a cohesionless bank (phi 30 deg) under still
water, the face at beta degrees. An infinite submerged slope is safe by
F = tan(phi)/tan(beta), as it is dry: 0.58 at 45 deg (fails), 1.59 at 20 deg
(stays). Reported per slope: the start's adjustment (the largest displacement
from t = 0 to SETTLE, when the geostatic start of a sloped bank finds its
shear stress), the creep (the largest displacement from SETTLE to the last
time folder, over 5 s), the share of the bank that moved more than dp, and the
final face's angle (through 1/4 and 3/4 of the bank's height). Targets: F < 1
fails (more than 10 % of the bank moves over dp); F > 1 stays (creep under
0.1 dp over the 5 s).

Columns (columnDry, columnWet, columnWetCoarse): a square column (a = H0/L0
= 1) of the same sand, collapsing dry, under water, and under water with a
ten times higher K: runout (L_inf - L0)/L0 (the toe: the farthest particle
with two neighbours within 1.5 dp, plus dp/2), final height H_inf/L0, the
deposit's face angle (as the slopes'), the time to 95 % of the final runout,
and the toe's speed over the last 0.5 s (how near rest the run ended); the
dry law of Lajeunesse et al. (2005), 1.2 a and a, beside them for reference.

Writes slope.png; exits 1 when a slope target is missed.
"""
import math
import os
import re
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
# The sibling collapse checks' readers (importing runs nothing).
sys.path.insert(0, os.path.join(HERE, "..", "collapseScaling"))
sys.path.insert(0, os.path.join(HERE, "..", "columnCollapse"))
from checkScaling import read_particles  # noqa: E402  (a time folder's fields and dp)
from checkCollapse import toe as crossing  # noqa: E402  (where a profile comes down through a level)
PHI, H, L0 = 30.0, 0.04, 0.04
SETTLE = 0.5
SLOPES = (45, 20)


def times(case):
    t = [d for d in os.listdir(case) if re.fullmatch(r"[0-9.e+-]+", d)]
    return sorted(t, key=float)


def soil(case, t):
    """Soil positions at time folder t, in the order of the particles' ids, and dp."""
    p, dp = read_particles(os.path.join(case, t, "solid"))
    order = np.argsort(p["id"])
    return p["position"][order], dp


def displacement(a, b):
    return np.linalg.norm(b - a, axis=1)


def profile(x, dp, at):
    """Top of the soil (highest centre + dp/2) within dp/2 of each x in `at`; 0 where there is none."""
    h = np.zeros(len(at))
    for k, xe in enumerate(at):
        m = np.abs(x[:, 0] - xe) <= dp / 2
        h[k] = x[m, 1].max() + dp / 2 if m.any() else 0.0
    return h


def face_angle(x, dp):
    xs = np.arange(dp / 2, 0.2, dp)
    hs = profile(x, dp, xs)
    hi, lo = crossing(xs, hs, 0.75 * H), crossing(xs, hs, 0.25 * H)
    return math.degrees(math.atan2(0.5 * H, lo - hi)), xs, hs


def toe(x, dp):
    d2 = ((x[:, None, :] - x[None, :, :]) ** 2).sum(-1)
    held = (d2 < (1.5 * dp) ** 2).sum(1) - 1 >= 2
    return x[held, 0].max() + dp / 2


def run_time(case):
    log = os.path.join(case, "log.soilWaterSph")
    t = re.findall(r"ClockTime = ([0-9.]+) s", open(log).read()) if os.path.exists(log) else []
    return float(t[-1]) if t else float("nan")


def check_slopes(lines, plots):
    ok = True
    lines += ["# Submerged slopes, phi 30 deg, c 0, H = 0.04 m = 20 dp, K 1e-3 m/s, under 0.03 m of water",
              f"# beta  F=tan(phi)/tan(beta)  start[dp] (0-{SETTLE:g} s)  creep[dp] ({SETTLE:g} s-end)  moved>dp  "
              "face[deg] (0 s -> end)  end[s]  runTime[s]  target"]
    for beta in SLOPES:
        case = os.path.join(HERE, f"slope{beta}")
        ts = times(case)
        x0, dp = soil(case, ts[0])
        xs, _ = soil(case, min(ts[1:], key=lambda t: abs(float(t) - SETTLE)))
        xe, _ = soil(case, ts[-1])
        start = displacement(x0, xs).max() / dp
        creep = displacement(xs, xe).max() / dp
        moved = float(np.mean(displacement(x0, xe) > dp))
        a0, px, h0 = face_angle(x0, dp)
        ae, _, he = face_angle(xe, dp)
        F = math.tan(math.radians(PHI)) / math.tan(math.radians(beta))
        if F < 1:
            met = moved > 0.10
            target = "fails (>10 % moved > dp): " + ("met" if met else "MISSED")
        else:
            met = creep < 0.1 and float(ts[-1]) - float(SETTLE) >= 5 - 1e-9
            target = "stays (creep < 0.1 dp over 5 s): " + ("met" if met else "MISSED")
        ok &= met
        lines.append(f"  {beta:<4d}  {F:5.2f}                 {start:6.3f}                 {creep:6.3f}               "
                     f"{moved:6.1%}    {a0:4.1f} -> {ae:4.1f}           {float(ts[-1]):4.2f}    {run_time(case):5.0f}       {target}")
        plots.append((f"slope {beta} deg", px, h0, he))
    return ok


def check_columns(lines, plots, series):
    lines += ["", "# Column collapse, a = H0/L0 = 1, L0 = 0.04 m = 20 dp, the same sand, dry and under water",
              "# case             K[m/s]  dL/L0  Hinf/L0  face[deg]  t95[s]  toe speed[mm/s] (last 0.5 s)  end[s]  runTime[s]",
              "# (the dry law of Lajeunesse et al. 2005 at a = 1: dL/L0 1.2, Hinf/L0 1.0)"]
    result = {}
    for name, K in (("columnDry", "-"), ("columnWet", "1e-3"), ("columnWetCoarse", "1e-2")):
        case = os.path.join(HERE, name)
        ts = times(case)
        toes = []
        for t in ts:
            x, dp = soil(case, t)
            toes.append(toe(x, dp))
        toes = np.array(toes)
        tt = np.array([float(t) for t in ts])
        run = (toes[-1] - L0) / L0
        hinf = (x[:, 1].max() + dp / 2) / L0
        t95 = tt[np.nonzero(toes - L0 >= 0.95 * (toes[-1] - L0))[0][0]]
        back = np.nonzero(tt <= tt[-1] - 0.5 + 1e-9)[0][-1]
        speed = (toes[-1] - toes[back]) / (tt[-1] - tt[back]) * 1e3
        face = face_angle(x, dp)[0]
        lines.append(f"  {name:<15s}  {K:>6s}  {run:5.3f}  {hinf:6.3f}   {face:5.1f}      {t95:5.2f}   {speed:6.2f}                        "
                     f"{tt[-1]:4.2f}    {run_time(case):5.0f}")
        x0, _ = soil(case, ts[0])
        px = np.arange(dp / 2, 0.2, dp)
        plots.append((name, px, profile(x0, dp, px), profile(x, dp, px)))
        series.append((name, tt, toes))
        result[name] = (run, hinf, t95)
    d = result["columnDry"]
    for name in ("columnWet", "columnWetCoarse"):
        w = result[name]
        lines.append(f"# {name}: runout {w[0] / d[0]:.2f} of the dry one, final height {w[1] / d[1]:.2f} of it, "
                     f"{w[2] / d[2]:.1f} times as long to 95 % of its runout")


def plot(plots, series):
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("# matplotlib not found: no plot")
        return
    fig, ax = plt.subplots(1, 3, figsize=(14, 3.8))
    for k, (name, px, h0, he) in enumerate(plots):
        slope = name.startswith("slope")
        a = ax[0] if slope else ax[1]
        line, = a.plot(px, he, "-", label=f"{name}, end")
        if slope or name == "columnDry":  # the columns start alike
            a.plot(px, h0, ":", color=line.get_color() if slope else "k", label=f"{name}, start" if slope else "column, start")
    for name, tt, toes in series:
        ax[2].plot(tt, (toes - L0) / L0, "o-", ms=3, label=name)
    ax[2].axhline(1.2, color="k", lw=0.8, ls="--", label="dry law (Lajeunesse 2005)")
    ax[0].set_title("submerged slopes (phi 30 deg)")
    ax[1].set_title("column collapse, a = 1")
    ax[2].set_title("runout against time")
    for a in ax[:2]:
        a.set_xlabel("x [m]"); a.set_ylabel("surface [m]"); a.set_xlim(0, 0.16); a.set_ylim(0, 0.05)
    ax[2].set_xlabel("t [s]"); ax[2].set_ylabel("(L - L0)/L0")
    for a in ax:
        a.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(HERE, "slope.png"), dpi=130)


def main():
    lines, plots, series = [], [], []
    ok = check_slopes(lines, plots)
    check_columns(lines, plots, series)
    lines.append("# targets: " + ("met" if ok else "MISSED"))
    print("\n".join(lines))
    plot(plots, series)
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
