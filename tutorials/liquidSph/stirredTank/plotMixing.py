#!/usr/bin/python3
"""Stirred tank: Lacey's mixing index of the agent and the paddle's torque and
power against time, and the energy the paddle spent to reach each M.
Checks what must hold for any laminar stirring: the tank starts segregated
(M < 0.05), M grows, the paddle drives the liquid (power drawn > 0 after the
start), and at the end the torques on paddle and tank balance within 10 %
(the liquid's angular momentum is steady). Writes mixing.png; exits 1 on a failed check."""
import os
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))


def table(name):
    f = os.path.join(HERE, "postProcessing", name, "0", name + ".dat")
    head = [l for l in open(f) if l.startswith("# time")][0].split()[1:]
    return head, np.loadtxt(f, ndmin=2)


def main():
    mh, mix = table("mixing")
    lh, loads = table("loads")
    t, M = mix[:, 0], mix[:, mh.index("laceyIndex")]
    tl = loads[:, 0]
    torque = loads[:, lh.index("paddle_Tz[N.m]")]
    tankTorque = loads[:, lh.index("tank_Tz[N.m]")]
    drawn = -loads[:, lh.index("paddle_power[W]")]  # what the drive delivers to the liquid
    energy = np.concatenate([[0], np.cumsum(0.5 * (drawn[1:] + drawn[:-1]) * np.diff(tl))])
    print("# stirred tank: Lacey index M of the agent (8 x 8 cells), the paddle's torque and the power it draws (per metre of depth)")
    print("# time[s]  M       paddle torque[N m/m]  power drawn[W/m]  energy spent[J/m]")
    for target in np.arange(0, t[-1] + 1e-9, 1.0):
        k = int(np.argmin(abs(t - target)))
        j = int(np.argmin(abs(tl - target)))
        print(f"{t[k]:8.2f}  {M[k]:6.3f}  {torque[j]:20.4f}  {drawn[j]:16.4f}  {energy[j]:16.4f}")
    ok = True
    if not M[0] < 0.05:
        print(f"FAILED: the tank does not start segregated (M = {M[0]:.3f})"); ok = False
    if not M[-1] > M[0] + 0.2:
        print(f"FAILED: M did not grow ({M[0]:.3f} -> {M[-1]:.3f})"); ok = False
    late = tl > 0.1 * tl[-1]
    if not (drawn[late] > 0).all():
        print("FAILED: the paddle does not always drive the liquid"); ok = False
    end = tl > 0.9 * tl[-1]
    imbalance = abs(torque[end].mean() + tankTorque[end].mean()) / abs(torque[end].mean())
    print(f"# torque balance over the last 10 %: paddle {torque[end].mean():.4f}, tank {tankTorque[end].mean():.4f} N m/m ({100 * imbalance:.1f} %)")
    if imbalance > 0.1:
        print("FAILED: paddle and tank torques do not balance"); ok = False
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, (a1, a2) = plt.subplots(1, 2, figsize=(10, 4))
        a1.plot(t, M)
        a1.set_xlabel("t [s]"); a1.set_ylabel("Lacey mixing index M"); a1.set_ylim(0, 1)
        a2.plot(tl, drawn, label="power drawn [W/m]")
        a2.plot(tl, -torque, label="-paddle torque [N m/m]")
        a2.set_xlabel("t [s]"); a2.legend()
        fig.tight_layout()
        fig.savefig(os.path.join(HERE, "mixing.png"), dpi=120)
    except ImportError:
        print("matplotlib missing: no mixing.png")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
