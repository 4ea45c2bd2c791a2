#!/usr/bin/env python3
"""Writes 0/liquid and 0/wall of the Couette cell on concentric rings.

usage: makeAnnulus.py N   (N particle rings across the gap R2 - R1)

A square lattice would give the cylinders staircase walls, an error of order
dp/(R2 - R1) in the wall radius; on rings of spacing dp both walls are round.
Ring k holds round(2 pi r_k / dp) particles, each carrying the ring's area
2 pi r_k dp / n_k; successive rings are offset by half a particle. The walls
are 3 rings each (the cubic spline's support at h = 1.5 dp is 3 dp), with the
body field 1 (inner, rotating) and 0 (outer, fixed) that constant/wallMotion names.
"""
import math
import os
import sys

R1, R2, RHO0, LAYERS = 0.5, 1.0, 1000.0, 3


def rings(radii, dp):
    out = []
    for k, r in enumerate(radii):
        n = max(3, round(2 * math.pi * r / dp))
        area = 2 * math.pi * r * dp / n
        for j in range(n):
            a = (j + 0.5 * (k % 2)) * 2 * math.pi / n
            out.append((r * math.cos(a), r * math.sin(a), RHO0 * area))
    return out


def write(path, phase, parts, dp, body=None):
    fields = "id:label position:vector velocity:vector acceleration:vector density:scalar mass:scalar pressure:scalar"
    if body is not None:
        fields += " body:scalar"
    with open(path, "w") as f:
        f.write("FoamFile\n{\n    version     2.0;\n    format      ascii;\n    class       particleSet;\n"
                f"    object      {phase};\n}}\ndimension   2;\ncount       {len(parts)};\nspacing     {dp!r};\n"
                f"fields      ( {fields} );\ndata\n")
        for i, (x, y, m, *b) in enumerate(parts):
            row = f"{write.next_id} {x!r} {y!r} 0 0 0 0 {RHO0!r} {m!r} 0"
            write.next_id += 1
            if body is not None:
                row += f" {b[0]}"
            f.write(row + "\n")


def main():
    n = int(sys.argv[1])
    dp = (R2 - R1) / n
    liquid = rings([R1 + (k + 0.5) * dp for k in range(n)], dp)
    inner = [p + (1,) for p in rings([R1 - (k + 0.5) * dp for k in range(LAYERS)], dp)]
    outer = [p + (0,) for p in rings([R2 + (k + 0.5) * dp for k in range(LAYERS)], dp)]
    os.makedirs("0", exist_ok=True)
    write.next_id = 0
    write("0/liquid", "liquid", liquid, dp)
    write("0/wall", "wall", inner + outer, dp, body=True)
    print(f"N = {n}, dp = {dp} m: {len(liquid)} liquid, {len(inner)} + {len(outer)} wall particles")


if __name__ == "__main__":
    main()
