#!/usr/bin/python3
"""The sands of the absorption sweep and the settings Allrun derives for each.

    sweepCases.py --names               the 27 case names, one a line
    sweepCases.py --list [CASE...]      a table of the settings (no run)
    sweepCases.py --params CASE [--endTime T]
                                        shell assignments for Allrun (T caps endTime, for quick checks)

A case name n<n>_D<D10>_K<K> (n0.40_D1e-4_K1e-3) holds the sand, so any
sand can be run by name, not only the sweep's."""
import math
import re
import sys

POROSITY = (0.30, 0.40, 0.485)
D10 = (2e-5, 1e-4, 3e-4)            # Hazen's effective grain size [m]
CONDUCTIVITY = (1e-5, 1e-4, 1e-3)   # saturated hydraulic conductivity K [m/s]

HAZEN_C = 1.5e-5        # [m^2], the waterAbsorption tutorial's suction/C
POND = 0.05             # H0 [m], the 50 mm of water in the fillDict
HALF_COLUMN = 0.04      # half of the 80 mm sand column: the run ends when Green-Ampt's front is there
MAX_END_TIME = 10.0     # [s], the waterAbsorption run's length
RECORD = 0.05           # the function objects' record interval [s]
THETA_S_PER_N = 0.430 / 0.485   # the paper's sand No. 9: thetaS 0.430 at n 0.485
C0_MIN = 10.0           # [m/s], the waterAbsorption tutorial's c0
C0_Z = 0.005            # [m], depth (5 dp) at which the Darcy flux sets c0


def short(x):
    """2e-05 -> 2e-5, 3.84e-05 -> 3.84e-5 (case names and tables)."""
    m, e = f"{x:.2e}".split("e")
    return f"{m.rstrip('0').rstrip('.')}e{int(e)}"


def case_name(n, d10, k):
    return f"n{n:.2f}_D{short(d10)}_K{short(k)}" if round(n, 2) == n else f"n{n:g}_D{short(d10)}_K{short(k)}"


def parse(name):
    m = re.fullmatch(r"n([0-9.]+)_D([0-9.e+-]+)_K([0-9.e+-]+)", name)
    if not m:
        raise ValueError(f"'{name}' is not a sweep case name n<porosity>_D<D10>_K<K> (e.g. n0.40_D1e-4_K1e-3)")
    n, d10, k = (float(g) for g in m.groups())
    if not (0 < n < 1 and d10 > 0 and k > 0):
        raise ValueError(f"'{name}': expected 0 < n < 1, D10 > 0, K > 0")
    return n, d10, k


def names():
    return [case_name(n, d, k) for n in POROSITY for d in D10 for k in CONDUCTIVITY]


def wetting_front_head(n, d10):
    """Hazen's suction head h_c = (C/D10)(1 - n)/n (soilProperties, modification 4)."""
    return HAZEN_C / d10 * (1 - n) / n


def green_ampt_time(z, k, dtheta, hf, h0=POND):
    """Green-Ampt time to reach depth z under a falling pond H = H0 - dTheta z (sphGreenAmpt's closed form,
    the t(z) that plotAbsorption.py's green_ampt_depth inverts): t = (dTheta/K)[z/b - (a/b^2) ln(1 + b z/a)],
    a = H0 + hf, b = 1 - dTheta."""
    a, b = h0 + hf, 1 - dtheta
    if b < 1e-12:
        return dtheta * z * z / (2 * k * a)
    return dtheta / k * (z / b - a / b ** 2 * math.log1p(b * z / a))


def green_ampt_depth(t, k, dtheta, hf, h0=POND):
    """The inverse of green_ampt_time, by bisection (the front depth at time t, for --list)."""
    lo, hi = 0.0, h0 / dtheta
    if t >= green_ampt_time(hi, k, dtheta, hf, h0):
        return float("nan")  # the pond is absorbed
    for _ in range(100):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if green_ampt_time(mid, k, dtheta, hf, h0) < t else (lo, mid)
    return 0.5 * (lo + hi)


def record_interval(end_time):
    """The function objects' interval: 0.05 s, finer for runs under 1 s so each has >= 20 records
    (endTime/40, rounded down to a divisor of 0.05 s so that endTime falls on a record; at least 0.005 s)."""
    if end_time >= 1:
        return RECORD
    fits = [w for w in (0.025, 0.01, 0.005) if w <= end_time / 40 * (1 + 1e-9)]
    return fits[0] if fits else 0.005


def settings(name, end_cap=None):
    n, d10, k = parse(name)
    hc = wetting_front_head(n, d10)
    t_half = green_ampt_time(HALF_COLUMN, k, n, hc)
    end = min(MAX_END_TIME, math.ceil(t_half / RECORD - 1e-9) * RECORD)
    if end_cap is not None:
        if not end_cap > 0:
            raise ValueError(f"--endTime {end_cap:g}: expected a positive time")
        end = min(end, end_cap)
    # Weakly compressible: c0 >= 10x the largest velocity, here the pore velocity q/n with Green-Ampt's
    # Darcy flux q = K (H + h_c + z)/z at z = 5 dp (the flux is unbounded at z -> 0).
    u = k * (POND + hc + C0_Z) / C0_Z / n
    return dict(n=n, D10=d10, K=k, hc=hc, thetaS=n * THETA_S_PER_N, tHalf=t_half, endTime=end,
                interval=record_interval(end), u=u, c0=max(C0_MIN, 10 * u))


def main(argv):
    if argv[:1] == ["--names"]:
        print("\n".join(names()))
    elif argv[:1] == ["--list"]:
        print(f"{'case':20s} {'h_c[m]':>7s} {'thetaS':>8s} {'t(40mm)[s]':>10s} {'endTime[s]':>10s} "
              f"{'record[s]':>9s} {'zGA(end)[mm]':>12s} {'u(5mm)[m/s]':>11s} {'c0[m/s]':>7s}")
        for c in argv[1:] or names():
            s = settings(c)
            print(f"{c:20s} {s['hc']:7.4g} {s['thetaS']:8.6g} {s['tHalf']:10.4g} {s['endTime']:10.4g} "
                  f"{s['interval']:9.4g} {1e3 * green_ampt_depth(s['endTime'], s['K'], s['n'], s['hc']):12.3g} {s['u']:11.3g} {s['c0']:7.4g}")
    elif argv[:1] == ["--params"] and len(argv) in (2, 4) and (len(argv) == 2 or argv[2] == "--endTime"):
        s = settings(argv[1], float(argv[3]) if len(argv) == 4 else None)
        print(f"n={s['n']:g} D10={s['D10']:g} K={s['K']:g} hc={s['hc']:.6g} thetaS={s['thetaS']:.6g} "
              f"endTime={s['endTime']:.6g} interval={s['interval']:g} c0={s['c0']:.4g}")
    else:
        sys.exit(__doc__)


if __name__ == "__main__":
    try:
        main(sys.argv[1:])
    except ValueError as e:
        sys.exit(f"sweepCases.py: {e}")
