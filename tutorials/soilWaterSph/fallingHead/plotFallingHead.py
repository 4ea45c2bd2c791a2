#!/usr/bin/python3
"""Falling-head test: measured against input K (the paper's Fig. 3), read from
each run's log.sphFallingHead. Writes fallingHead.dat and fallingHead.png."""
import glob
import os
import re

HERE = os.path.dirname(os.path.abspath(__file__))


def result(case):
    log = os.path.join(case, "log.sphFallingHead")
    if not os.path.exists(log):
        return float("nan")
    m = re.search(r"^K = (\S+) m/s", open(log).read(), re.M)
    return float(m.group(1)) if m else float("nan")


def spacing(case):
    m = re.search(r"^dp\s+(\S+);", open(os.path.join(case, "system", "fillDict")).read(), re.M)
    return float(m.group(1)) if m else float("nan")


def main():
    rows, dps = [], {}
    for case in sorted(glob.glob(os.path.join(HERE, "*_n*_K*"))):
        m = re.match(r"(\w+)_n([\d.]+)_K([\de.+-]+)$", os.path.basename(case))
        if m:
            rows.append((m.group(1), float(m.group(2)), float(m.group(3)), result(case)))
            dps[rows[-1][:3]] = spacing(case)
    lines = ["# falling-head test, K = (a L/(A dt)) ln(h1/h2) from the standpipe level (a = A, L = 0.04 m; 0.16 m at K = 1e-1)",
             "# target |K/Kin - 1| <= 5 % (paper: up to 26.1 %); nan: the run did not finish",
             "# model     n     Kin[m/s]   dp[mm]  K[m/s]     K/Kin-1"]
    worst = {}
    for model, n, Kin, K in sorted(rows):
        err = K / Kin - 1
        lines.append(f"{model:9s} {n:4.1f}  {Kin:9.3g}  {1e3 * dps[(model, n, Kin)]:5.1f}  {K:9.4g}  {100 * err:+7.1f} %")
        worst[model] = max(worst.get(model, 0), abs(err)) if err == err else float("inf")
    for model, w in worst.items():
        lines.append(f"# {model}: max |K/Kin - 1| = {100 * w:.1f} %" if w < float("inf") else f"# {model}: a run did not finish")
    text = "\n".join(lines)
    open(os.path.join(HERE, "fallingHead.dat"), "w").write(text + "\n")
    print(text)

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(10, 4.2))
    for model, marker in (("improved", "o"), ("previous", "s")):
        pts = [(n, K / Kin) for m, n, Kin, K in rows if m == model and Kin == 1e-2]
        a1.plot([p[0] for p in pts], [p[1] for p in pts], marker, label=model.capitalize())
        pts = [(Kin, K) for m, n, Kin, K in rows if m == model and n == 0.4]
        a2.loglog([p[0] for p in pts], [p[1] for p in pts], marker, label=model.capitalize())
    a1.axhspan(0.95, 1.05, color="0.9", label="target 5 %")
    a1.axhline(1, color="k", lw=1)
    a1.set_xlabel("porosity n")
    a1.set_ylabel("K measured / K input (K = 1e-2 m/s)")
    a1.legend(fontsize=8)
    a2.loglog([5e-4, 2e-1], [5e-4, 2e-1], "k-", lw=1, label="K measured = K input")
    a2.set_xlabel("K input [m/s]")
    a2.set_ylabel("K measured [m/s] (n = 0.4)")
    a2.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(HERE, "fallingHead.png"), dpi=120)


if __name__ == "__main__":
    main()
