#!/usr/bin/python3
"""The serial and the parallel dam break's surge fronts (postProcessing/front),
sample by sample, and their run times. Exits 1 when the fronts differ by more
than 0.5 % anywhere or the parallel run lost or duplicated a particle."""
import os
import re
import sys

HERE = os.path.dirname(os.path.abspath(__file__))


def fronts(case):
    path = os.path.join(HERE, case, "postProcessing", "front", "0", "front.dat")
    if not os.path.isfile(path):
        sys.exit(f"compareFronts.py: {path} is missing (run ./Allrun)")
    return [tuple(map(float, l.split()[:2])) for l in open(path) if l.strip() and not l.startswith("#")]


def log_value(case, pattern):
    text = open(os.path.join(HERE, case, "log.liquidSph")).read()
    found = re.findall(pattern, text)
    return found[-1] if found else None


def main():
    a, b = fronts("serial"), fronts("parallel")
    if len(a) != len(b):
        sys.exit(f"compareFronts.py: {len(a)} serial samples, {len(b)} parallel ones")
    worst = max(abs(fb - fa) / fa for (_, fa), (_, fb) in zip(a, b) if fa > 0)
    lost = log_value("parallel", r"particles lost ([0-9.e+]+)")
    ts, tp = (float(log_value(c, r"ClockTime = ([0-9.]+) s")) for c in ("serial", "parallel"))
    procs = log_value("parallel", r"(\d+) processes \(MPI\)")
    print(f"{len(a)} samples to t = {a[-1][0]:g} s; largest front difference {100 * worst:.2e} %")
    print(f"run time: serial {ts:.1f} s, parallel on {procs} processes {tp:.1f} s")
    ok = worst <= 0.005 and lost is not None and float(lost) == 0
    print("fronts agree within 0.5 %, no particle lost: " + ("yes" if ok else "NO"))
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
