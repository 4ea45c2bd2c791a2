#!/usr/bin/env python3
"""Checks the example plugin's run: its function object wrote the liquid's mass
and centroid in both cases, the mass is conserved, the water sank into the
sand, and the plugin's law (k_r = Theta^3, slower seepage in partly saturated
sand) held the water back against the built-in absolute law. Exit 1 on a miss."""
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))


def centroid(case):
    f = os.path.join(HERE, case, "postProcessing", "centroid", "0", "centroid.dat")
    if not os.path.exists(f):
        sys.exit(f"checkPlugin.py: {f} is missing: the plugin's function object did not run")
    rows = [[float(v) for v in l.split()] for l in open(f) if l.strip() and not l.startswith("#")]
    return rows


def logText(case):
    return open(os.path.join(HERE, case, "log.soilWaterSph")).read()


failures = []
res = {}
for case in ("powerLaw", "absolute"):
    rows = centroid(case)
    t = [r[0] for r in rows]
    m = [r[1] for r in rows]
    y = [r[3] for r in rows]
    drift = max(abs(v - m[0]) for v in m) / m[0]
    res[case] = (y[0], y[-1])
    print(f"{case:9s} records {len(rows):3d} (t {t[0]:g} .. {t[-1]:g} s)  mass drift {drift:.1e}  "
          f"centroid y {1e3 * y[0]:.3f} -> {1e3 * y[-1]:.3f} mm (drop {1e3 * (y[0] - y[-1]):.3f} mm)")
    if len(rows) < 30 or t[-1] < 1.45:
        failures.append(f"{case}: {len(rows)} records to t = {t[-1]:g} s (expected every 0.05 s to 1.5 s)")
    if drift > 1e-12:
        failures.append(f"{case}: the liquid mass drifted by {drift:.1e} (a closed slice conserves it)")
    if not y[-1] < y[0]:
        failures.append(f"{case}: the centroid did not sink (no absorption)")
    if "Loaded library" not in logText(case) or "libexampleModels.so" not in logText(case):
        failures.append(f"{case}: log.soilWaterSph does not report loading libexampleModels.so")
if "power law k_r = Theta^3" not in logText("powerLaw"):
    failures.append("powerLaw: log.soilWaterSph does not name the plugin's law")

# k_r = Theta^3 < 1 where the sand is partly saturated: the water sinks more
# slowly. Measured: 0.94 at t = 1.5 s (the van Genuchten-Mualem law of the
# paper's sand, k_r(0.5) = 0.035 against 0.125 here, gives 0.86). The runs are
# deterministic, so 0.97 separates the law from no law.
dropLaw = res["powerLaw"][0] - res["powerLaw"][1]
dropAbs = res["absolute"][0] - res["absolute"][1]
print(f"centroid drop, plugin law / absolute: {dropLaw / dropAbs:.3f}")
if not dropLaw < 0.97 * dropAbs:
    failures.append(f"the plugin's law did not slow the absorption (drop ratio {dropLaw / dropAbs:.3f}, expected < 0.97)")

for f in failures:
    print("FAIL:", f)
sys.exit(1 if failures else 0)
