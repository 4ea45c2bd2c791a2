#!/usr/bin/python3
"""Constant-head test: the steady flux q out through the outlet (the last
logged step of each run's log.seepageSph) against Darcy's K i, i = h/L with h
the reservoir's level above the outlet. Writes constantHead.dat and
constantHead.png; exits 1 when |q/(K i) - 1| > 2 % for a run."""
import glob
import os
import re
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
K, L = 5.5e-5, 0.04


def result(case):
    log = open(os.path.join(case, "log.seepageSph")).read()
    q = float(re.findall(r"^Outlet: mean seepage velocity out q = (\S+) m/s", log, re.M)[-1])
    h = float(re.findall(r"pond\(s\), level (\S+) m", log)[-1])
    return q, h


def main():
    ok = True
    lines = ["# Constant head (JIS A 1218) with seepageSph at K = 5.5e-5 m/s, L = 0.04 m, reservoir held 0.1 m above the outlet, dp 1 mm",
             "# q: mean seepage velocity out through the outlet; target |q/(K i) - 1| <= 2 %",
             "# n     h[m]      i        q[m/s]      K i[m/s]    q/(K i)-1"]
    rows = []
    for case in sorted(glob.glob(os.path.join(HERE, "n0.*"))):
        n = float(os.path.basename(case)[1:])
        q, h = result(case)
        err = q / (K * h / L) - 1
        ok &= abs(err) <= 0.02
        rows.append((n, err))
        lines.append(f"{n:4.1f}  {h:.5f}  {h / L:.4f}  {q:10.4g}  {K * h / L:10.4g}  {100 * err:+6.2f} %")
    ok &= len(rows) > 0
    lines.append("# every run within 2 %" if ok else "# target MISSED")
    text = "\n".join(lines)
    open(os.path.join(HERE, "constantHead.dat"), "w").write(text + "\n")
    print(text)

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(5.5, 4))
    ax.axhspan(-2, 2, color="0.9", label="target 2 %")
    ax.plot([r[0] for r in rows], [100 * r[1] for r in rows], "o-", label="seepageSph, K = 5.5e-5 m/s, dp 1 mm")
    ax.axhline(0, color="k", lw=1)
    ax.set_xlabel("porosity n")
    ax.set_ylabel("q / (K i) - 1 [%]")
    ax.set_ylim(-4, 4)
    ax.set_title("Constant-head test: steady flux against Darcy")
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(HERE, "constantHead.png"), dpi=110)
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
