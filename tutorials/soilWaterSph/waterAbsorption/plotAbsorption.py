#!/usr/bin/python3
"""Water absorption into dry sand: upper and lower end of the water against
time for the four variants (the paper's Figs. 5 and 6), with Green-Ampt.
Writes absorption.dat (front depth vs Green-Ampt) and upperEnd.png, lowerEnd.png."""
import math
import os
import re

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
VARIANTS = [("absolute", "none"), ("absolute", "Hazen"), ("vanGenuchtenMualem", "none"), ("vanGenuchtenMualem", "Hazen")]
LABEL = {"absolute": "absolute k", "vanGenuchtenMualem": "phase k", "none": "no suction", "Hazen": "suction"}


def entry(path, key):
    m = re.search(r"^\s*" + key + r"\s+([^;]+);", open(path).read(), re.M)
    return float(m.group(1))


def table(path):
    return np.atleast_2d(np.loadtxt(path, comments="#")) if os.path.exists(path) else None


def green_ampt_depth(t, K, dtheta, H0, hf):
    """Green-Ampt front depth for a falling pond (as sphGreenAmpt), by bisection on t(z)."""
    a, b = H0 + hf, 1 - dtheta
    def t_of(z):
        x = b * z / a
        g = 0.5 - x / 3 + x * x / 4 if x < 1e-4 else (x - math.log1p(x)) / (x * x)
        return dtheta * z * z / (K * a) * g
    lo, hi = 0.0, H0 / dtheta
    if t >= t_of(hi):
        return float("nan")
    for _ in range(100):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if t_of(mid) < t else (lo, mid)
    return 0.5 * (lo + hi)


def main():
    fill = os.path.join(HERE, "system", "fillDict")
    ga_dict = os.path.join(HERE, "system", "greenAmptDict")
    dp, y0 = entry(fill, "dp"), entry(ga_dict, "soilSurface")
    K, H0, n = entry(ga_dict, "hydraulicConductivity"), entry(ga_dict, "pondingDepth"), entry(fill, "porosity")
    sand_depth = y0  # the sand fills 0 .. soilSurface
    runs = {}
    for perm, suction in VARIANTS:
        case = os.path.join(HERE, f"{perm}_{suction}")
        tube = table(os.path.join(case, "postProcessing", "tube", "0", "tube.dat"))
        sand = table(os.path.join(case, "postProcessing", "sandWater", "0", "sandWater.dat"))
        ga = table(os.path.join(case, "postProcessing", "greenAmpt", "greenAmpt.dat"))
        log = os.path.join(case, "log.soilWaterSph")
        finished = os.path.exists(log) and "\nEnd\n" in open(log).read()
        hf = entry(os.path.join(case, "system", "greenAmptDict"), "wettingFrontHead") if os.path.exists(case) else 0
        runs[(perm, suction)] = dict(tube=tube, sand=sand, ga=ga, finished=finished, hf=hf)

    lines = [f"# water absorption into dry sand: K {K:g} m/s, n {n:g}, pond {H0:g} m, dp {dp:g} m",
             "# front depth z = soil surface - lower end of the water; Green-Ampt with dTheta = n and with",
             "# dTheta = theta behind the front (water in the sand / z, mean over the second half of the run)",
             "# target (absolute permeability): |z/z_GA - 1| <= 10 % once z > 5 dp"]
    worst = {}
    for (perm, suction), r in runs.items():
        if r["tube"] is None or not r["finished"]:
            lines.append(f"# {perm}_{suction}: did not finish (see its log.soilWaterSph)")
            continue
        t, lower = r["tube"][:, 0], r["tube"][:, 2]
        z = y0 - lower
        st, theta_box = r["sand"][:, 0], r["sand"][:, 1]
        late = (st > 0.5 * st[-1]) & (np.interp(st, t, z) > 5 * dp)
        theta_front = float(np.mean(theta_box[late] * sand_depth / np.interp(st[late], t, z))) if late.any() else float("nan")
        lines.append(f"\n## {perm}, suction {suction} (Green-Ampt wetting-front head {r['hf']:.4g} m); theta behind the front {theta_front:.3f}")
        lines.append("#  t[s]   z[mm]  z_GA(n)[mm]   err    z_GA(theta)[mm]  err")
        for tk in np.concatenate(([0.25, 0.5, 0.75], np.arange(1.0, t[-1] + 1e-9, 1.0))):
            zk = float(np.interp(tk, t, z))
            ga_n = green_ampt_depth(tk, K, n, H0, r["hf"])
            ga_t = green_ampt_depth(tk, K, theta_front, H0, r["hf"])
            lines.append(f"{tk:6.2f}  {1e3 * zk:6.2f}  {1e3 * ga_n:8.2f}  {100 * (zk / ga_n - 1):+6.1f} %  "
                         f"{1e3 * ga_t:8.2f}  {100 * (zk / ga_t - 1):+6.1f} %")
        # The target is judged on every record (writeInterval of the function object), not only the rows above.
        deep = (z > 5 * dp) & (t > 0)
        errs_n = [abs(zk / green_ampt_depth(tk, K, n, H0, r["hf"]) - 1) for tk, zk in zip(t[deep], z[deep])]
        errs_t = [abs(zk / green_ampt_depth(tk, K, theta_front, H0, r["hf"]) - 1) for tk, zk in zip(t[deep], z[deep])]
        t5 = float(t[deep][0]) if deep.any() else float("nan")
        lines.append(f"# z > 5 dp from t = {t5:.2f} s; {int(deep.sum())} records judged")
        worst[(perm, suction)] = (max(errs_n, default=float("nan")), max(errs_t, default=float("nan")), float(z[-1]))
    lines.append("\n# summary: max |z/z_GA - 1| over every record once z > 5 dp (dTheta = n; dTheta = theta behind the front), final depth")
    for (perm, suction), (en, et, zf) in worst.items():
        lines.append(f"# {perm:19s} {suction:6s}  {100 * en:5.1f} %  {100 * et:5.1f} %   z = {1e3 * zf:.1f} mm")
    if all(k in worst for k in VARIANTS):
        d = {k: v[2] for k, v in worst.items()}
        lines.append(f"# suction speeds absorption: {d[('absolute', 'Hazen')] > d[('absolute', 'none')]} (absolute), "
                     f"{d[('vanGenuchtenMualem', 'Hazen')] > d[('vanGenuchtenMualem', 'none')]} (phase)")
        lines.append(f"# phase permeability slows it: {d[('vanGenuchtenMualem', 'none')] < d[('absolute', 'none')]} (no suction), "
                     f"{d[('vanGenuchtenMualem', 'Hazen')] < d[('absolute', 'Hazen')]} (suction)")
    text = "\n".join(lines)
    open(os.path.join(HERE, "absorption.dat"), "w").write(text + "\n")
    print(text)

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    for col, name, title in ((1, "upperEnd", "upper end of the water (Fig. 5)"), (2, "lowerEnd", "lower end of the water (Fig. 6)")):
        fig, ax = plt.subplots(figsize=(6, 4.5))
        for (perm, suction), r in runs.items():
            if r["tube"] is None:
                continue
            style = "-" if perm == "absolute" else "--"
            color = "C0" if suction == "none" else "C3"
            ax.plot(r["tube"][:, 0], 1e3 * r["tube"][:, col], style, color=color, label=f"SPH, {LABEL[perm]}, {LABEL[suction]}")
        for suction, color in (("none", "C0"), ("Hazen", "C3")):
            ga = runs[("absolute", suction)]["ga"]
            if ga is not None:
                ax.plot(ga[:, 0], 1e3 * ga[:, 3 if col == 1 else 4], ":", color=color, lw=2,
                        label=f"Green-Ampt, {LABEL[suction]}")
        ax.axhline(1e3 * y0, color="0.6", lw=0.8)
        ax.set_xlabel("time [s]")
        ax.set_ylabel("height above the tube floor [mm]")
        ax.set_title(title)
        ax.legend(fontsize=7)
        fig.tight_layout()
        fig.savefig(os.path.join(HERE, f"{name}.png"), dpi=120)


if __name__ == "__main__":
    main()
