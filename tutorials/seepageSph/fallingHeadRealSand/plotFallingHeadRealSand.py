#!/usr/bin/python3
"""Falling head at the real sand's K with seepageSph, and the check against
soilWaterSph at K = 1e-2 m/s. Reads each run's log.sphFallingHead and its
standpipe record; writes fallingHeadRealSand.dat and fallingHeadRealSand.png.
Exits 1 when a target is missed: K within 5 % at the real K; within 2 % of the
weakly compressible solver's K and its level within 1 % of the head at K = 1e-2."""
import os
import re
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))


def measured(case):
    text = open(os.path.join(HERE, case, "log.sphFallingHead")).read()
    return float(re.search(r"^K = (\S+) m/s", text, re.M).group(1))


def level(case):
    return np.loadtxt(os.path.join(HERE, case, "postProcessing/standpipe/0/standpipe.dat"), comments="#")


def wall(case, solver):
    return float(re.findall(r"ClockTime = ([0-9.]+) s", open(os.path.join(HERE, case, f"log.{solver}")).read())[-1])


def main():
    ok = True
    lines = ["# Falling head (JIS A 1218) with seepageSph at K = 5.5e-5 m/s, dp 1 mm (L = 0.04 m, head 0.1 m, a = A)",
             "# K = (a L/(A dt)) ln(h1/h2) over the last four fifths of a 20 % head fall; target |K/Kin - 1| <= 5 %",
             "# n     K[m/s]      K/Kin-1   wall[s]"]
    real = []
    for n in (0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9):
        case = f"realSand_n{n}"
        K = measured(case)
        real.append((n, K / 5.5e-5 - 1))
        ok &= abs(real[-1][1]) <= 0.05
        lines.append(f"{n:4.1f}  {K:10.4g}  {100 * real[-1][1]:+7.2f} %  {wall(case, 'seepageSph'):7.1f}")
    lines += ["", "# Where both run: K = 1e-2 m/s, dp 1 mm; level h read at y >= 0.05 m by both",
              "# targets: |K_implicit/K_explicit - 1| <= 2 %, max |h_implicit - h_explicit| <= 1 % of the head 0.1 m",
              "# n     K_explicit  K_implicit  ratio-1   max|dh|/h0  wall explicit/implicit [s]"]
    comp = []
    for n in (0.2, 0.4, 0.8):
        ke, ki = measured(f"explicit_n{n}"), measured(f"implicit_n{n}")
        le, li = level(f"explicit_n{n}"), level(f"implicit_n{n}")
        dh = np.max(np.abs(np.interp(le[:, 0], li[:, 0], li[:, 1]) - le[:, 1])) / 0.1
        comp.append((n, le, li))
        ok &= abs(ki / ke - 1) <= 0.02 and dh <= 0.01
        lines.append(f"{n:4.1f}  {ke:10.4g}  {ki:10.4g}  {100 * (ki / ke - 1):+6.2f} %  {100 * dh:7.2f} %   "
                     f"{wall(f'explicit_n{n}', 'soilWaterSph'):7.1f} / {wall(f'implicit_n{n}', 'seepageSph'):.1f}")
    lines.append("# every target met" if ok else "# a target is MISSED")
    text = "\n".join(lines)
    open(os.path.join(HERE, "fallingHeadRealSand.dat"), "w").write(text + "\n")
    print(text)

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(10, 4.2))
    a1.axhspan(-5, 5, color="0.9", label="target 5 %")
    a1.plot([r[0] for r in real], [100 * r[1] for r in real], "o-", label="seepageSph, K = 5.5e-5 m/s, dp 1 mm")
    a1.axhline(0, color="k", lw=1)
    a1.set_xlabel("porosity n")
    a1.set_ylabel("K measured / K input - 1 [%]")
    a1.set_ylim(-8, 8)
    a1.legend(fontsize=8)
    a2.axhspan(-1, 1, color="0.9", label="target 1 % of the head")
    for n, le, li in comp:
        a2.plot(le[:, 0], 100 * (np.interp(le[:, 0], li[:, 0], li[:, 1]) - le[:, 1]) / 0.1, "-", label=f"n = {n}")
    a2.axhline(0, color="k", lw=1)
    a2.set_xlabel("t [s] (K = 1e-2 m/s)")
    a2.set_ylabel("level, seepageSph - soilWaterSph [% of the head]")
    a2.set_ylim(-2, 2)
    a2.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(HERE, "fallingHeadRealSand.png"), dpi=110)
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
