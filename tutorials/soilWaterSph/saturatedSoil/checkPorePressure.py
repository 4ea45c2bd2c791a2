#!/usr/bin/python3
"""Check C2 (MODEL.md section 9): pore pressure in a saturated soil layer under
still water equals rho_L g z within 2 %; the water content in the soil equals n.
Writes porePressure.dat and porePressure.png (pressure against depth)."""
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

RHO, G, SURFACE, N = 1000.0, 9.81, 0.16, 0.4
HERE = os.path.dirname(os.path.abspath(__file__))


def plot(depths, pressures):
    fig, ax = plt.subplots(figsize=(5, 5))
    z = np.linspace(0, SURFACE + 0.01, 50)
    ax.plot(RHO * G * z, z, "k-", label="rho_L g z")
    ax.plot(pressures, depths, "o", label="soilWaterSph (probes, mean of the last 0.2 s)")
    ax.axhline(SURFACE - 0.08, color="0.6", ls="--", lw=1, label="soil surface")
    ax.invert_yaxis()
    ax.set_xlabel("pore pressure [Pa]")
    ax.set_ylabel("depth below the water surface [m]")
    ax.set_title("Saturated soil, n = 0.4 (check C2)")
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(HERE, "porePressure.png"), dpi=120)


def main():
    path = os.path.join(HERE, "postProcessing/porePressure/0/porePressure.dat")
    ys = [float(l.split("(")[1].split()[1].rstrip(")")) for l in open(path) if l.startswith("# probe ")]
    d = np.loadtxt(path, comments="#")
    late = d[:, 0] >= d[-1, 0] - 0.2
    lines = ["# saturated soil (n = 0.4), check C2: pore pressure (mean of the last 0.2 s) vs rho_L g z",
             "# depth[m]  p_sim[Pa]  p_exact[Pa]  relError"]
    worst = 0.0
    depths, pressures = [], []
    for k, y in enumerate(ys):
        z = SURFACE - y
        p = d[late, 1 + k].mean()
        err = p / (RHO * G * z) - 1
        worst = max(worst, abs(err))
        depths.append(z)
        pressures.append(p)
        lines.append(f"{z:9.3f}  {p:9.2f}  {RHO * G * z:11.2f}  {err:+9.4f}")
    plot(depths, pressures)
    w = np.loadtxt(os.path.join(HERE, "postProcessing/water/0/water.dat"), comments="#")
    theta = w[-1, 1]
    lines.append(f"# max |relError| = {worst:.4f} (target 0.02)")
    lines.append(f"# water content in the soil at t = {w[-1, 0]:g} s: theta = {theta:.4f}, n = {N} (|theta - n| = {abs(theta - N):.4f}, target 0.01)")
    ok = worst <= 0.02 and abs(theta - N) <= 0.01
    lines.append("# C2 " + ("PASSED" if ok else "FAILED"))
    text = "\n".join(lines)
    open(os.path.join(HERE, "porePressure.dat"), "w").write(text + "\n")
    print(text)
    raise SystemExit(0 if ok else 1)


if __name__ == "__main__":
    main()
