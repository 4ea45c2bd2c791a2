#!/usr/bin/python3
"""Saturated water content theta (liquid volume per bulk volume in the soil box)
against porosity n, for the 'improved' and 'previous' models (paper's Fig. 2).
Writes waterContent.dat and waterContent.png."""
import glob
import os

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))


def final_theta(case):
    path = os.path.join(case, "postProcessing", "water", "0", "water.dat")
    if not os.path.exists(path):
        return float("nan"), float("nan")
    d = np.atleast_2d(np.loadtxt(path, comments="#"))
    finished = os.path.exists(os.path.join(case, "log.soilWaterSph")) and "\nEnd\n" in open(os.path.join(case, "log.soilWaterSph")).read()
    return (d[-1, 1] if finished else float("nan")), d[-1, 0]


def main():
    rows = []
    for model in ("improved", "previous"):
        for case in sorted(glob.glob(os.path.join(HERE, f"{model}_n*"))):
            n = float(case.rsplit("_n", 1)[1])
            theta, t = final_theta(case)
            rows.append((model, n, theta))
    lines = ["# saturated volumetric water content vs porosity (target |theta - n| <= 0.01; paper: up to 0.044)",
             "# model     n     theta    theta-n"]
    worst = {}
    for model, n, theta in rows:
        lines.append(f"{model:9s} {n:4.1f}  {theta:8.4f}  {theta - n:+8.4f}")
        worst[model] = max(worst.get(model, 0), abs(theta - n)) if theta == theta else float("inf")
    for m, w in worst.items():
        lines.append(f"# {m}: max |theta - n| = {w:.4f}" + ("" if w < float("inf") else " (a run did not finish)"))
    text = "\n".join(lines)
    open(os.path.join(HERE, "waterContent.dat"), "w").write(text + "\n")
    print(text)

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(5, 5))
    ax.plot([0, 1], [0, 1], "k-", lw=1, label=r"$\theta = n$")
    for model, marker in (("improved", "o"), ("previous", "s")):
        pts = [(n, t) for m, n, t in rows if m == model]
        ax.plot([p[0] for p in pts], [p[1] for p in pts], marker, label=model.capitalize())
    ax.set_xlabel("porosity n")
    ax.set_ylabel(r"saturated water content $\theta$")
    ax.set_xlim(0, 1)
    ax.set_ylim(0, 1.05)
    ax.legend()
    ax.set_title("Water content of saturated soil (Fig. 2)")
    fig.tight_layout()
    fig.savefig(os.path.join(HERE, "waterContent.png"), dpi=120)


if __name__ == "__main__":
    main()
