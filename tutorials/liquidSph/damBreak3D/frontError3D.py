#!/usr/bin/python3
"""3D dam-break front (a = 0.2 m, a/dp = 20) against Martin & Moyce (1952)."""
import math
import os
import sys

import numpy as np

A, DP, G = 0.2, 0.01, 9.81
HERE = os.path.dirname(os.path.abspath(__file__))
DATA = os.path.normpath(os.path.join(HERE, "../../../data/validation/martin_moyce_1952.csv"))  # ships with the toolkit
if not os.path.isfile(DATA):
    sys.exit(f"frontError3D.py: the Martin & Moyce data {DATA} is missing (it is part of the repository: restore data/validation/)")
exp = np.array([[float(v) for v in l.split(",")] for l in open(DATA) if l[:1].isdigit()])
d = np.loadtxt(os.path.join(HERE, "postProcessing/front/0/front.dat"), comments="#")
T, Z = d[:, 0] * math.sqrt(2 * G / A), (d[:, 1] + DP / 2) / A
zs = np.interp(exp[:, 0], T, Z)
m, me = (T >= 1.5) & (T <= 3), (exp[:, 0] >= 1.5) & (exp[:, 0] <= 3)
v, ve = np.polyfit(T[m], Z[m], 1)[0], np.polyfit(exp[me, 0], exp[me, 1], 1)[0]
print(f"# 3D dam break a/dp = {A / DP:.0f}: mean relative error in Z {np.mean(np.abs(zs - exp[:, 1]) / exp[:, 1]):.4f}, "
      f"front speed {v:.4f} vs experiment {ve:.4f} ({v / ve - 1:+.4f})")
import re
log = open(os.path.join(HERE, "log.liquidSph")).read()
print(f"# run time (liquidSph wall clock): {float(re.findall(r'ClockTime = ([0-9.]+) s', log)[-1]):.1f} s")
