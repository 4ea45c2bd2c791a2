#!/usr/bin/python3
"""Couette cell: u_theta(r) against A r + B/r and the inner cylinder's torque
against 4 pi mu omega R1^2 R2^2/(R2^2 - R1^2), at each resolution of Allrun.
Targets (issue 14): relative L2 of u_theta and the torque within 2 % at the
finest resolution, both errors falling with dp. Writes couette.png; exits 1
on a missed target."""
import math
import os
import re
import sys

import numpy as np

R1, R2, OMEGA, MU = 0.5, 1.0, 1.0, 250.0
A = -OMEGA * R1**2 / (R2**2 - R1**2)
B = OMEGA * R1**2 * R2**2 / (R2**2 - R1**2)
TORQUE = 4 * math.pi * MU * OMEGA * R1**2 * R2**2 / (R2**2 - R1**2)
HERE = os.path.dirname(os.path.abspath(__file__))


def liquid(case, time):
    text = open(os.path.join(case, time, "liquid")).read()
    rows = [list(map(float, l.split())) for l in text.split("\ndata\n", 1)[1].splitlines() if l.strip()]
    a = np.array(rows)
    x, y, vx, vy = a[:, 1], a[:, 2], a[:, 3], a[:, 4]
    r = np.hypot(x, y)
    return r, (x * vy - y * vx) / r


def loads(case):
    f = os.path.join(case, "postProcessing", "loads", "0", "loads.dat")
    head = [l for l in open(f) if l.startswith("# time")][0].split()[1:]
    data = np.loadtxt(f)
    return data[:, 0], data[:, head.index("inner_Tz[N.m]")], data[:, head.index("outer_Tz[N.m]")]


def clock(case):
    t = re.findall(r"ClockTime = ([0-9.]+) s", open(os.path.join(case, "log.liquidSph")).read())
    return float(t[-1])


def main():
    rows = []
    for n in (10, 20, 40):
        case = os.path.join(HERE, f"rings{n}")
        times = sorted((d for d in os.listdir(case) if re.fullmatch(r"[0-9.]+", d) and d != "0"), key=float)
        r, ut = liquid(case, times[-1])
        exact = A * r + B / r
        l2 = math.sqrt(((ut - exact) ** 2).sum() / (exact**2).sum())
        t, inner, outer = loads(case)
        late = t >= 0.8 * t[-1]
        drift = (inner[late].max() - inner[late].min()) / TORQUE  # steady: the torque no longer moves
        rows.append((n, l2, -inner[-1] / TORQUE - 1, outer[-1] / TORQUE - 1, drift, clock(case), r, ut, t, inner))
    print(f"# Couette cell R1 {R1} m, R2 {R2} m, omega {OMEGA} rad/s, mu {MU} Pa s; exact torque {TORQUE:.2f} N m/m")
    print("# rings  L2(u_theta)  torque inner  torque outer  drift(last 20%)  wall time [s]")
    for n, l2, ti, to, dr, ck, *_ in rows:
        print(f"{n:7d}  {100 * l2:10.2f} %  {100 * ti:+10.2f} %  {100 * to:+10.2f} %  {100 * dr:12.4f} %  {ck:10.1f}")
    ok = True
    fin = rows[-1]
    if fin[1] > 0.02 or abs(fin[2]) > 0.02:
        print("FAILED: the finest resolution misses the 2 % targets"); ok = False
    for a, b in zip(rows, rows[1:]):
        if not (b[1] < a[1] and abs(b[2]) < abs(a[2])):
            print(f"FAILED: no convergence from {a[0]} to {b[0]} rings"); ok = False
    if any(r[4] > 1e-3 for r in rows):
        print("FAILED: the torque is not steady at the end of a run"); ok = False
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, (a1, a2) = plt.subplots(1, 2, figsize=(10, 4))
        rr = np.linspace(R1, R2, 200)
        a1.plot(rr, A * rr + B / rr, "k-", label="A r + B/r")
        for n, *_rest in rows:
            r, ut = _rest[5], _rest[6]
            order = np.argsort(r)
            a1.plot(r[order][::max(1, len(r) // 400)], ut[order][::max(1, len(r) // 400)], ".", ms=2, label=f"SPH, {n} rings")
        a1.set_xlabel("r [m]"); a1.set_ylabel("u_theta [m/s]"); a1.legend()
        for n, *_rest in rows:
            a2.plot(_rest[7], -_rest[8], label=f"{n} rings")
        a2.axhline(TORQUE, color="k", ls="--", label="4 pi mu omega R1^2 R2^2/(R2^2 - R1^2)")
        a2.set_xlabel("t [s]"); a2.set_ylabel("torque on the inner cylinder [N m/m]"); a2.set_ylim(0, 1.5 * TORQUE); a2.legend()
        fig.tight_layout()
        fig.savefig(os.path.join(HERE, "couette.png"), dpi=120)
    except ImportError:
        print("matplotlib missing: no couette.png")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
