#!/usr/bin/python3
"""Check C2 (MODEL.md section 9): pore pressure in a saturated soil layer under
still water equals rho_L g z within 2 %; the water content in the soil equals n."""
import os

import numpy as np

RHO, G, SURFACE, N = 1000.0, 9.81, 0.16, 0.4
HERE = os.path.dirname(os.path.abspath(__file__))


def main():
    path = os.path.join(HERE, "postProcessing/porePressure/0/porePressure.dat")
    ys = [float(l.split("(")[1].split()[1].rstrip(")")) for l in open(path) if l.startswith("# probe ")]
    d = np.loadtxt(path, comments="#")
    late = d[:, 0] >= d[-1, 0] - 0.2
    lines = ["# saturated soil (n = 0.4), check C2: pore pressure (mean of the last 0.2 s) vs rho_L g z",
             "# depth[m]  p_sim[Pa]  p_exact[Pa]  relError"]
    worst = 0.0
    for k, y in enumerate(ys):
        z = SURFACE - y
        p = d[late, 1 + k].mean()
        err = p / (RHO * G * z) - 1
        worst = max(worst, abs(err))
        lines.append(f"{z:9.3f}  {p:9.2f}  {RHO * G * z:11.2f}  {err:+9.4f}")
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
