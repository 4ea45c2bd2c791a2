#!/usr/bin/python3
"""compareFronts.py [TUTORIAL]: a parallel tutorial's serial and parallel surge
fronts (serial/ and parallel/, postProcessing/front), sample by sample, and
their run times; TUTORIAL is the tutorial's folder (default: the current one),
the solver the one whose log the parallel run wrote. Exits 1 when the fronts
differ by more than 0.5 % anywhere or the parallel run lost a particle.
Used by liquidSph/damBreakParallel, soilWaterSph/porousBedParallel and
soilWaterSph/columnCollapseParallel."""
import glob
import os
import re
import sys

HERE = os.path.abspath(sys.argv[1] if len(sys.argv) > 1 else os.getcwd())


def fronts(case):
    path = os.path.join(HERE, case, "postProcessing", "front", "0", "front.dat")
    if not os.path.isfile(path):
        sys.exit(f"compareFronts.py: {path} is missing (run ./Allrun)")
    return [tuple(map(float, l.split()[:2])) for l in open(path) if l.strip() and not l.startswith("#")]


def solver_log(case):
    logs = [p for p in glob.glob(os.path.join(HERE, case, "log.*")) if os.path.basename(p).split(".")[1] in ("liquidSph", "soilWaterSph")]
    if len(logs) != 1:
        sys.exit(f"compareFronts.py: expected one solver log in {os.path.join(HERE, case)}, found {len(logs)} (run ./Allrun)")
    return logs[0]


def log_value(case, pattern):
    text = open(solver_log(case)).read()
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
