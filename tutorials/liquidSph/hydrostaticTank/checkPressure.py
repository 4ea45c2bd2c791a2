#!/usr/bin/python3
"""Check C1 (docs/theory.md, Physical checks): still water of depth H = 1 m.

Pressure probes averaged over the last second against rho0 g z; every liquid
particle of the last time folder inside the tank; no particle lost.
Writes pressureError.dat and pressure.png.
"""
import glob
import os

import numpy as np

RHO0, G, H, WIDTH = 1000.0, 9.81, 1.0, 1.0
HERE = os.path.dirname(os.path.abspath(__file__))


def run_time(log):
    """Last 'ClockTime = X s' of a solver log (wall time of the run)."""
    import re
    times = re.findall(r"ClockTime = ([0-9.]+) s", open(log).read()) if os.path.exists(log) else []
    return float(times[-1]) if times else float("nan")


def read_particles(path):
    text = open(path).read()
    header, data = text.split("\ndata\n", 1)
    if "format      binary" in header:
        raise SystemExit("set writeFormat ascii for this check")
    return np.loadtxt(data.splitlines())


def main():
    probe = np.loadtxt(os.path.join(HERE, "postProcessing/pressure/0/pressure.dat"), comments="#")
    ys = []
    for line in open(os.path.join(HERE, "postProcessing/pressure/0/pressure.dat")):
        if line.startswith("# probe "):
            ys.append(float(line.split("(")[1].split()[1].rstrip(")")))
    t = probe[:, 0]
    late = t >= t[-1] - 1.0
    lines = ["# hydrostatic tank, check C1: probe pressure (mean over the last 1 s) vs rho0 g z",
             "# depth[m]  p_sim[Pa]  p_exact[Pa]  relError"]
    worst = 0.0
    for k, y in enumerate(ys):
        z = H - y
        p = probe[late, 1 + k].mean()
        exact = RHO0 * G * z
        err = p / exact - 1
        worst = max(worst, abs(err))
        lines.append(f"{z:9.3f}  {p:10.2f}  {exact:11.2f}  {err:+9.4f}")
    lines.append(f"# max |relError| = {worst:.4f} (target 0.01)")

    last = sorted((d for d in os.listdir(HERE) if d.replace(".", "").isdigit() and d != "0"), key=float)[-1]
    liq = read_particles(os.path.join(HERE, last, "liquid"))
    x, y = liq[:, 1], liq[:, 2]
    outside = int(np.sum((x < 0) | (x > WIDTH) | (y < 0)))
    n0 = len(read_particles(os.path.join(HERE, "0", "liquid")))
    lines.append(f"# time {last}: {len(liq)} of {n0} liquid particles, {outside} outside the tank walls")
    count = np.loadtxt(os.path.join(HERE, "postProcessing/count/0/count.dat"), comments="#")
    ke = count[:, 4]
    lines.append(f"# kinetic energy: max {ke.max():.4g} J/m, at end {ke[-1]:.4g} J/m")
    lines.append(f"# run time (liquidSph wall clock): {run_time(os.path.join(HERE, 'log.liquidSph')):.1f} s")
    verdict = worst <= 0.01 and outside == 0 and len(liq) == n0
    lines.append("# C1 " + ("PASSED" if verdict else "FAILED"))
    text = "\n".join(lines)
    open(os.path.join(HERE, "pressureError.dat"), "w").write(text + "\n")
    print(text)

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(5, 5))
    ax.plot(liq[:, 9], H - y, ".", ms=2, color="0.6", label=f"particles at t = {last} s")
    z = np.linspace(0, H, 10)
    ax.plot(RHO0 * G * z, z, "k-", label=r"$\rho_0 g z$")
    ax.plot([probe[late, 1 + k].mean() for k in range(len(ys))], [H - y for y in ys], "ro", label="probes (mean of last 1 s)")
    ax.invert_yaxis()
    ax.set_xlabel("pressure [Pa]")
    ax.set_ylabel("depth z [m]")
    ax.legend()
    ax.set_title("Hydrostatic tank (check C1)")
    fig.tight_layout()
    fig.savefig(os.path.join(HERE, "pressure.png"), dpi=120)
    raise SystemExit(0 if verdict else 1)


if __name__ == "__main__":
    main()
