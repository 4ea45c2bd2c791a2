#!/usr/bin/python3
"""Poiseuille flow: SPH velocity profile against the analytic transient series
u(y,t) = F/(2 nu) y (L - y) - sum_n 4 F L^2/(nu pi^3 (2n+1)^3) sin((2n+1) pi y/L) exp(-(2n+1)^2 pi^2 nu t/L^2)
(Morris et al. 1997). Writes profileError.dat and profile.png."""
import math
import os

import numpy as np

F, NU, L = 1e-4, 1e-6, 1e-3
HERE = os.path.dirname(os.path.abspath(__file__))


def run_time(log):
    """Last 'ClockTime = X s' of a solver log (wall time of the run)."""
    import re
    times = re.findall(r"ClockTime = ([0-9.]+) s", open(log).read()) if os.path.exists(log) else []
    return float(times[-1]) if times else float("nan")


def analytic(y, t):
    u = F / (2 * NU) * y * (L - y)
    for n in range(60):
        k = 2 * n + 1
        u -= 4 * F * L**2 / (NU * math.pi**3 * k**3) * np.sin(k * math.pi * y / L) * math.exp(-k * k * math.pi**2 * NU * t / L**2)
    return u


def particles(folder):
    text = open(os.path.join(HERE, folder, "liquid")).read()
    return np.loadtxt(text.split("\ndata\n", 1)[1].splitlines())


def main():
    times = sorted((d for d in os.listdir(HERE) if d.replace(".", "").replace("e-", "").isdigit() and d != "0"), key=float)
    lines = ["# Poiseuille flow, relative L2 error of u_x over all liquid particles", "# time[s]  L2error  umax_sim  umax_exact"]
    shown = []
    for name in times:
        t = float(name)
        p = particles(name)
        y, u = p[:, 2], p[:, 3]
        ua = analytic(y, t)
        l2 = math.sqrt(np.sum((u - ua) ** 2) / np.sum(ua**2))
        lines.append(f"{t:8.3f}  {l2:8.4f}  {u.max():.5e}  {ua.max():.5e}")
        if name in ("0.05", "0.1", "0.2", "1"):
            shown.append((t, y, u))
    lines.append(f"# run time (liquidSph wall clock): {run_time(os.path.join(HERE, 'log.liquidSph')):.1f} s")
    text = "\n".join(lines)
    open(os.path.join(HERE, "profileError.dat"), "w").write(text + "\n")
    print(text)

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(6, 4.5))
    yy = np.linspace(0, L, 200)
    for t, y, u in shown:
        ax.plot(analytic(yy, t) * 1e6, yy * 1e3, "k-", lw=1)
        ax.plot(u * 1e6, y * 1e3, ".", ms=3, label=f"SPH t = {t:g} s")
    ax.set_xlabel(r"$u_x$ [$\mu$m/s]")
    ax.set_ylabel("y [mm]")
    ax.set_title("Poiseuille flow: SPH (dots) vs analytic series (lines)")
    ax.legend()
    fig.tight_layout()
    fig.savefig(os.path.join(HERE, "profile.png"), dpi=120)


if __name__ == "__main__":
    main()
