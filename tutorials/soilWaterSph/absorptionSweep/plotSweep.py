#!/usr/bin/python3
"""Absorption sweep: each sand's front depth against Green-Ampt.

    plotSweep.py [CASE...]      (default: every case folder here)

Front depth z = soil surface - lower end of the water (waterExtent 'tube');
theta behind the front = water in the sand / z, the mean over the records of
the second half of the run with z > 5 dp (waterContent 'sandWater'), as
../waterAbsorption/plotAbsorption.py. The error z/z_GA - 1 is judged on every
record once z > 5 dp, against Green-Ampt (falling pond) with dTheta = n and with
dTheta = theta behind; a sand meets the target when the latter stays within 10 %.
Writes sweep.dat, sweep.md and sweepError.png; exits 1 unless every sand meets it."""
import math
import os
import sys

import numpy as np

sys.dont_write_bytecode = True  # no __pycache__ left in this or the waterAbsorption tutorial
HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "waterAbsorption"))
sys.path.insert(0, HERE)
from plotAbsorption import entry, green_ampt_depth, table  # noqa: E402  (importing runs nothing)
import sweepCases  # noqa: E402

TARGET = 0.10
BLOW_UP = "simulation blew up"  # CaseRunner.cpp's report


def case_folders():
    here = [d for d in os.listdir(HERE) if os.path.isdir(os.path.join(HERE, d))]
    ours = [d for d in sweepCases.names() if d in here]
    return ours + sorted(d for d in here if d not in ours and d[:1] == "n" and _parses(d))


def _parses(name):
    try:
        sweepCases.parse(name)
        return True
    except ValueError:
        return False


def value(path, key):
    """An entry of a case's dictionary, nan where the set-up stopped before writing it."""
    try:
        return entry(path, key)
    except (OSError, AttributeError):
        return math.nan


def worst(t, z, ga):
    """Signed z/z_GA - 1 where |.| is largest, with its time and depth."""
    err = z / ga - 1
    if not np.isfinite(err).any():
        return math.nan, math.nan, math.nan
    k = int(np.nanargmax(np.abs(err)))
    return float(err[k]), float(t[k]), float(z[k])


def evaluate(name):
    case = os.path.join(HERE, name)
    n, d10, k = sweepCases.parse(name)
    r = dict(case=name, n=n, D10=d10, K=k, hc=math.nan, endTime=math.nan, c0=math.nan, theta=math.nan,
             maxN=(math.nan,) * 3, maxT=(math.nan,) * 3, lastN=math.nan, lastT=math.nan)
    if not os.path.isdir(case):
        return dict(r, status="did not finish")
    ga_dict = os.path.join(case, "system", "greenAmptDict")
    r.update(hc=value(ga_dict, "wettingFrontHead"), endTime=value(os.path.join(case, "system", "controlDict"), "endTime"),
             c0=value(os.path.join(case, "constant", "liquidProperties"), "c0"))
    log = os.path.join(case, "log.soilWaterSph")
    text = open(log).read() if os.path.exists(log) else ""
    tube = table(os.path.join(case, "postProcessing", "tube", "0", "tube.dat"))
    sand = table(os.path.join(case, "postProcessing", "sandWater", "0", "sandWater.dat"))
    if BLOW_UP in text:
        return dict(r, status="blew up")
    if "\nEnd\n" not in text or tube is None or sand is None:
        return dict(r, status="did not finish")

    dp = entry(os.path.join(case, "system", "fillDict"), "dp")
    y0, K, H0 = entry(ga_dict, "soilSurface"), entry(ga_dict, "hydraulicConductivity"), entry(ga_dict, "pondingDepth")
    n_ga = entry(ga_dict, "deltaTheta")
    t, z = tube[:, 0], y0 - tube[:, 2]
    st, theta_box = sand[:, 0], sand[:, 1]
    late = (st > 0.5 * st[-1]) & (np.interp(st, t, z) > 5 * dp)
    theta = float(np.mean(theta_box[late] * y0 / np.interp(st[late], t, z))) if late.any() else math.nan

    def ga(dtheta, times):
        return np.array([green_ampt_depth(tk, K, dtheta, H0, r["hc"]) for tk in times])

    deep = (z > 5 * dp) & (t > 0)
    r["theta"] = theta
    if not deep.any():
        return dict(r, status="not judged (z < 5 dp)")
    tj, zj = t[deep], z[deep]
    r["maxN"], r["maxT"] = worst(tj, zj, ga(n_ga, tj)), worst(tj, zj, ga(theta, tj))
    r["lastN"] = z[-1] / ga(n_ga, t[-1:])[0] - 1
    r["lastT"] = z[-1] / ga(theta, t[-1:])[0] - 1
    r["dp"] = dp
    return dict(r, status="meets 10 %" if abs(r["maxT"][0]) <= TARGET else "misses 10 %")


def pct(x):
    return f"{100 * x:+.1f} %" if np.isfinite(x) else "-"


def at(w, dp):
    """'-4.2 % (0.30 s, 5.6 dp)'"""
    return f"{pct(w[0])} ({w[1]:.3g} s, {w[2] / dp:.1f} dp)" if np.isfinite(w[0]) else "-"


def write_tables(rows):
    dat = ["# absorption sweep: SPH front depth z against Green-Ampt (falling pond), absolute k, Hazen suction",
           "# errors z/z_GA - 1 in % (+ ahead, - behind): max |.| over every record once z > 5 dp, with its",
           "# time [s] and depth [dp]; last = the last record. thetaB = theta behind the front",
           "# case n D10[m] K[m/s] h_c[m] endTime[s] c0[m/s] thetaB maxErr(n) t z/dp maxErr(thetaB) t z/dp "
           "lastErr(n) lastErr(thetaB) status"]
    md = ["| sand | n | D10 [m] | K [m/s] | h_c [m] | endTime [s] | c0 [m/s] | theta behind | "
          "max error, dTheta = n | max error, dTheta = theta behind | last record, n / theta | status |",
          "|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        dp = r.get("dp", 1.0)
        (en, tn, zn), (et, tt, zt) = r["maxN"], r["maxT"]
        dat.append(f"{r['case']:20s} {r['n']:5g} {sweepCases.short(r['D10']):>7s} {sweepCases.short(r['K']):>7s} {r['hc']:7.4g} {r['endTime']:6g} "
                   f"{r['c0']:6.4g} {r['theta']:6.3f} {100 * en:+6.1f} {tn:6.3g} {zn / dp:5.1f} {100 * et:+6.1f} "
                   f"{tt:6.3g} {zt / dp:5.1f} {100 * r['lastN']:+6.1f} {100 * r['lastT']:+6.1f}  {r['status']}".replace("+nan", " nan"))
        theta = f"{r['theta']:.3f}" if np.isfinite(r["theta"]) else "-"
        md.append(f"| {r['case']} | {r['n']:g} | {sweepCases.short(r['D10'])} | {sweepCases.short(r['K'])} | {r['hc']:.4g} | {r['endTime']:g} | "
                  f"{r['c0']:.4g} | {theta} | {at(r['maxN'], dp)} | {at(r['maxT'], dp)} | "
                  f"{pct(r['lastN'])} / {pct(r['lastT'])} | {r['status']} |")
    meets = sum(r["status"] == "meets 10 %" for r in rows)
    meets_n = sum(np.isfinite(r["maxN"][0]) and abs(r["maxN"][0]) <= TARGET for r in rows)
    others = {s: sum(r["status"] == s for r in rows) for s in ("blew up", "did not finish", "not judged (z < 5 dp)")}
    summary = (f"{meets} of {len(rows)} sands meet 10 % (max |z/z_GA - 1| once z > 5 dp, dTheta = theta behind the "
               f"front); {meets_n} with dTheta = n" + "".join(f"; {v} {s}" for s, v in others.items() if v))
    md += ["", f"**{summary}.**"]
    open(os.path.join(HERE, "sweep.dat"), "w").write("\n".join(dat + ["# " + summary]) + "\n")
    open(os.path.join(HERE, "sweep.md"), "w").write("\n".join(md) + "\n")
    return md, meets == len(rows)


def plot(rows):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import matplotlib.ticker
    ks = sorted({r["K"] for r in rows})
    styles = ["o-", "s--", "^:", "D-.", "v-"]
    ns = sorted({r["n"] for r in rows})
    top = max([15.0] + [110 * abs(r["maxT"][0]) for r in rows if np.isfinite(r["maxT"][0])])
    fig, axes = plt.subplots(1, len(ks), figsize=(4 * len(ks), 4), sharey=True, squeeze=False)
    for ax, k in zip(axes[0], ks):
        for i, n in enumerate(ns):
            sel = sorted((r for r in rows if r["K"] == k and r["n"] == n), key=lambda r: r["D10"])
            ok = [r for r in sel if np.isfinite(r["maxT"][0])]
            ax.plot([r["D10"] for r in ok], [100 * abs(r["maxT"][0]) for r in ok], styles[i % len(styles)],
                    color=f"C{i}", label=f"n = {n:g}")
            for r in sel:
                if not np.isfinite(r["maxT"][0]):  # blew up, did not finish, not judged: marked at the top
                    ax.plot(r["D10"], 0.95 * top, "x", color=f"C{i}", ms=9)
                    ax.annotate(r["status"], (r["D10"], 0.95 * top), fontsize=6, rotation=90, va="top",
                                xytext=(3, -6), textcoords="offset points")
        ax.axhline(100 * TARGET, color="0.3", ls="--", lw=1, label="target 10 %")
        ax.set_xscale("log")
        ax.set_xlim(min(r["D10"] for r in rows) / 1.6, max(r["D10"] for r in rows) * 1.6)  # the same in every panel
        ds = sorted({r["D10"] for r in rows})
        ax.set_xticks(ds, [sweepCases.short(d) for d in ds])
        ax.xaxis.set_minor_formatter(matplotlib.ticker.NullFormatter())
        ax.set_ylim(0, top)
        ax.set_xlabel("Hazen D10 [m]")
        ax.set_title(f"K = {sweepCases.short(k)} m/s")
    axes[0][0].set_ylabel("max |z/z_GA - 1| once z > 5 dp [%]\n(dTheta = theta behind the front)")
    axes[0][0].legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(HERE, "sweepError.png"), dpi=120)


def main(argv):
    names = argv or case_folders()
    if not names:
        sys.exit("plotSweep.py: no case here: run ./Allrun first")
    try:
        rows = [evaluate(c) for c in names]
    except ValueError as e:
        sys.exit(f"plotSweep.py: {e}")
    md, all_meet = write_tables(rows)
    print("\n".join(md))
    plot(rows)
    return 0 if all_meet else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
