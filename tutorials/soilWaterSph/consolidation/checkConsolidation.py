#!/usr/bin/python3
"""One-dimensional consolidation of a saturated soil layer against Terzaghi.

The layer (H = 0.05 m, drained at its top into the still water above, an
impermeable floor) starts undrained (mobileSoil initialStress undrained): its
buoyant weight gamma' = (1 - n)(rho_s - rho_w) g is carried by the pore water,
an excess pore pressure u0(zeta) = B gamma' zeta at depth zeta below the soil
surface, and by the skeleton, (1 - B) gamma' zeta.
It then drains: du/dt = c_v d2u/dzeta2, u = 0 at zeta = 0, du/dzeta = 0 at
zeta = H, whose series solution for this (triangular) start is

    u(zeta, t) = sum_m 2 B gamma' H (-1)^m / M^2 sin(M zeta/H) exp(-M^2 T),
    M = (2m + 1) pi/2,  T = c_v t/H^2.

The water is compressible in the model (bulk modulus K_w = rho0 c0^2), so the
storage is m_v + n/K_w (m_v = 1/E_oed) and c_v = K/(gamma_w (m_v + n/K_w)),
B = m_v/(m_v + n/K_w) (Biot's one-dimensional form; 0.967 here).

The settlement s = m_v (gamma' H^2/2 - int u dzeta), so s/s_inf = 1 - int u
dzeta/(gamma' H^2/2) =: U, the degree of consolidation (1 - B at t = 0+, the
undrained start's, which the particles start from).

The surface load (cases load<N>, the issue's own case): the layer starts
drained for its own weight (initialStress geostatic) and a uniform load q
comes on over t_r (mobileSoil surcharge q; surchargeRamp t_r), as
q (1 - cos(pi t/t_r))/2. By Duhamel's integral over the same series,

    u(zeta, t) = sum_m 2 B q / M sin(M zeta/H) I_m(t),
    I_m(t) = int_0^min(t, t_r) f'(tau) exp(-a (t - tau)) dtau,  a = M^2 c_v/H^2,

with f the load's rise, and U = f(t) - int u dzeta/(q H) (s_inf = m_v q H).
Its error is over B q, the pore pressure the load would raise undrained.

For each resolution H/dp given on the command line (cases dp<N>, and load<N> where it was run), from the
probes' pressures (excess: minus rho_w g times the depth below the initial
water surface): the error at T = 0.05, 0.2, 0.5 and 1 (the largest over the
probes, over u0 at the floor), the largest over T >= 0.05 up to the run's
end (0.48 s, T = 1.02 in the tutorial) at each probe, c_v from the decay of
the deepest probe over the last 7/12 of the run (0.2-0.48 s; its first mode)
against the same fit of the series,
and the settlement of the soil surface (the top row's mean height in the
time folders) as U against the series'. The material, the layer, the probes
and the end time are read from the case dp<N> (sphDictionary), so a case
changed by hand is checked against its own series. Writes consolidation.png; exits 1
when a target is missed at the finest resolution: error within 5 % of u0(H)
(of B q under the load) for T >= 0.05, c_v within 10 %.
"""
import glob
import os
import re
import subprocess
import sys

import numpy as np

# The case's parameters, read from its dictionaries by configure(): the
# tutorial's values until then.
E, NU, N, K = 1e5, 0.3, 0.4, 4e-4
RHO_S, RHO_W, G, C0 = 2650.0, 1000.0, 9.81, 40.0
H, WATER_TOP = 0.05, 0.07
PROBE_Y = [0.0375, 0.025, 0.0125, 0.002]
END_TIME = 0.48
ERR_TARGET, CV_TARGET = 0.05, 0.10
T_FROM = 0.05  # the error is judged from this T on


def derived():
    """The quantities of the series from the case's parameters."""
    global E_OED, MV, STORAGE, B, CV, GAMMA_B, U0
    E_OED = E * (1 - NU) / ((1 + NU) * (1 - 2 * NU))
    MV = 1 / E_OED
    STORAGE = MV + N / (RHO_W * C0 ** 2)
    B = MV / STORAGE
    CV = K / (RHO_W * G * STORAGE)
    GAMMA_B = (1 - N) * (RHO_S - RHO_W) * G
    U0 = B * GAMMA_B * H  # at the floor


derived()


def entry(case, path, key):
    """One entry of a case's dictionary, through sphDictionary (on PATH from RunFunctions)."""
    r = subprocess.run(["sphDictionary", os.path.join(case, path), "-entry", key, "-value"], capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit(f"cannot read {key} from {case}/{path}: {r.stderr.strip() or r.stdout.strip()}")
    return r.stdout.strip()


def numbers(text):
    return [float(v) for v in re.findall(r"[-+]?[0-9.]+(?:[eE][-+]?[0-9]+)?", text)]


def configure(case):
    """The material, the layer, the probes and the run's end from the case, so
    that a case changed by hand (another E, K or depth) is checked against its
    own series, not the tutorial's."""
    global E, NU, N, K, RHO_S, RHO_W, G, C0, H, WATER_TOP, PROBE_Y, END_TIME
    E = float(entry(case, "constant/soilProperties", "constitutiveLaw/E"))
    NU = float(entry(case, "constant/soilProperties", "constitutiveLaw/nu"))
    N = float(entry(case, "system/fillDict", "regions/soil/porosity"))
    K = float(entry(case, "system/fillDict", "regions/soil/hydraulicConductivity"))
    RHO_S = float(entry(case, "system/fillDict", "regions/soil/soilDensity"))
    RHO_W = float(entry(case, "constant/liquidProperties", "rho0"))
    C0 = float(entry(case, "constant/liquidProperties", "c0"))
    G = float(np.linalg.norm(numbers(entry(case, "constant/g", "value"))))
    H = numbers(entry(case, "system/fillDict", "regions/soil/max"))[1]
    WATER_TOP = numbers(entry(case, "system/fillDict", "regions/water/max"))[1]
    dim = int(float(entry(case, "system/fillDict", "dimension")))
    pts = numbers(entry(case, "system/controlDict", "functions/porePressure/probeLocations"))
    PROBE_Y = pts[1::dim]
    END_TIME = float(entry(case, "system/controlDict", "endTime"))
    derived()


def terzaghi(zeta, t, modes=200):
    T = CV * np.asarray(t) / H ** 2
    u = 0.0
    for m in range(modes):
        M = (2 * m + 1) * np.pi / 2
        u = u + 2 * B * GAMMA_B * H * (-1) ** m / M ** 2 * np.sin(M * zeta / H) * np.exp(-M ** 2 * T)
    return u


def degree(t, modes=200):
    """U(T) = 1 - int_0^H u dzeta / (gamma' H^2/2)."""
    T = CV * np.asarray(t) / H ** 2
    integral = 0.0
    for m in range(modes):
        M = (2 * m + 1) * np.pi / 2
        integral = integral + 2 * B * GAMMA_B * H ** 2 * (-1) ** m / M ** 3 * np.exp(-M ** 2 * T)
    return 1 - integral / (GAMMA_B * H ** 2 / 2)


def load_of(case):
    """q and t_r of a surface-load case (its constant/soilProperties' mobileSoil)."""
    text = open(os.path.join(case, "constant", "soilProperties")).read()
    q = re.search(r"\bsurcharge\s+([0-9.eE+-]+)\s*;", text)
    if not q:
        sys.exit(f"{case}/constant/soilProperties has no 'surcharge q;': not a surface-load case")
    tr = re.search(r"\bsurchargeRamp\s+([0-9.eE+-]+)\s*;", text)
    return float(q.group(1)), float(tr.group(1)) if tr else 0.0


def rise(t, tr):
    """The share of the load on at t: (1 - cos(pi t/t_r))/2 over the ramp (Surcharge's)."""
    t = np.asarray(t, dtype=float)
    if tr <= 0:
        return np.ones_like(t)
    return 0.5 * (1 - np.cos(np.pi * np.clip(t / tr, 0, 1)))


def rise_response(t, tr, a):
    """int_0^min(t, t_r) f'(tau) exp(-a (t - tau)) dtau for that rise f (exp(-a t) when on at once)."""
    t = np.asarray(t, dtype=float)
    if tr <= 0:
        return np.exp(-a * t)
    w = np.pi / tr
    te = np.minimum(t, tr)
    return (w / 2) / (a * a + w * w) * (np.exp(-a * (t - te)) * (a * np.sin(w * te) - w * np.cos(w * te)) + w * np.exp(-a * t))


def terzaghi_load(zeta, t, q, tr, modes=200):
    u = 0.0
    for m in range(modes):
        M = (2 * m + 1) * np.pi / 2
        u = u + 2 * B * q / M * np.sin(M * zeta / H) * rise_response(t, tr, M ** 2 * CV / H ** 2)
    return u


def degree_load(t, q, tr, modes=200):
    """U(t) = f(t) - int_0^H u dzeta / (q H)."""
    integral = 0.0
    for m in range(modes):
        M = (2 * m + 1) * np.pi / 2
        integral = integral + 2 * B * q * H / M ** 2 * rise_response(t, tr, M ** 2 * CV / H ** 2)
    return rise(t, tr) - integral / (q * H)


def read_particles(path):
    text = open(path).read()
    header, data = text.split("\ndata\n", 1)
    if "format      binary" in header:
        sys.exit("set writeFormat ascii for this check")
    fields = re.search(r"fields\s*\(([^)]*)\)", header).group(1).split()
    dim = re.search(r"\bdimension\s+([23])\s*;", header)
    dim = int(dim.group(1)) if dim else 2  # a vector's components (DIMENSION=3 ./Allrun)
    table = np.loadtxt(data.splitlines())
    k = 0
    for f in fields:
        name, kind = f.split(":")
        if name == "position":
            return table[:, k:k + dim]
        k += dim if kind == "vector" else 1
    sys.exit(f"{path} has no positions")


def settlement(case, dp, s_inf, at_start):
    """U = s/s_inf from the soil surface's height (its top row's mean) in each time folder.
    The undrained start is the state just after the load: its skeleton carries
    (1 - B) gamma' zeta already, the settlement s(0+) = (1 - B) s_inf that goes
    with it is in U but not in the particles' start, so it is added (at_start);
    the surface load's start is drained and unloaded (at_start 0)."""
    times = sorted((d for d in os.listdir(case) if re.fullmatch(r"[0-9.e+-]+", d)), key=float)
    out = []
    for name in times:
        y = read_particles(os.path.join(case, name, "solid"))[:, 1]
        out.append((float(name), y[y > y.max() - dp / 2].mean()))
    t, top = np.array(out).T
    return t, at_start + (top[0] - top) / s_inf


def probes(case):
    files = sorted(glob.glob(os.path.join(case, "postProcessing", "porePressure", "*", "*.dat")))
    if not files:
        sys.exit(f"no probe data in {case}/postProcessing/porePressure: did soilWaterSph run?")
    d = np.loadtxt(files[-1])
    t = d[:, 0]
    u = np.column_stack([d[:, 1 + k] - RHO_W * G * (WATER_TOP - y) for k, y in enumerate(PROBE_Y)])
    return t, u


def decay_cv(t, u):
    """c_v from the first mode's decay, ln u = a - (pi^2 c_v/(4 H^2)) t."""
    m = (t >= END_TIME * 5 / 12) & (t <= END_TIME) & (u > 0)  # 0.2-0.48 s for the tutorial's T = 1.02
    rate = -np.polyfit(t[m], np.log(u[m]), 1)[0]
    return rate * 4 * H ** 2 / np.pi ** 2


def self_weight(n):
    """The undrained start under the layer's own buoyant weight (cases dp<N>)."""
    return dict(case=f"dp{n}", u=terzaghi, U=degree, scale=U0, s_inf=MV * GAMMA_B * H ** 2 / 2, at_start=1 - B)


def surface_load(n):
    """The drained start under a surface load q ramped over t_r (cases load<N>)."""
    q, tr = load_of(f"load{n}")
    return dict(case=f"load{n}", u=lambda z, t: terzaghi_load(z, t, q, tr), U=lambda t: degree_load(t, q, tr),
                scale=B * q, s_inf=MV * q * H, at_start=0.0, q=q, tr=tr)


def evaluate(n, p):
    """The errors of one case against its series: at the four T, the largest per probe, c_v, U."""
    t, u = probes(p["case"])
    at = []
    for T in (0.05, 0.2, 0.5, 1.0):
        i = int(np.argmin(np.abs(CV * t / H ** 2 - T)))
        at.append(max(abs(u[i, k] - p["u"](H - y, t[i])) for k, y in enumerate(PROBE_Y)) / p["scale"])
    w = (CV * t / H ** 2 >= T_FROM - 1e-9) & (t <= END_TIME)
    errs = [np.max(np.abs(u[w, k] - p["u"](H - y, t[w]))) / p["scale"] for k, y in enumerate(PROBE_Y)]
    cv_err = decay_cv(t, u[:, -1]) / decay_cv(t, p["u"](H - PROBE_Y[-1], t)) - 1
    ts, Us = settlement(p["case"], H / n, p["s_inf"], p["at_start"])
    late = CV * ts / H ** 2 >= T_FROM - 1e-9
    Uerr = np.max(np.abs(Us[late] - p["U"](ts[late])))
    print(f"{n:6d}  " + " / ".join(f"{e:.3f}" for e in at) + "  |  "
          + "  ".join(f"{H - y:.4f}: {e:.3f}" for y, e in zip(PROBE_Y, errs))
          + f"  |  c_v {cv_err:+.3f}  |  U {Uerr:.3f}")
    print("#       settlement U(T): " + "  ".join(f"{CV * a / H ** 2:.2f}: {b:.3f}/{p['U'](a):.3f}" for a, b in zip(ts[1::3], Us[1::3])))
    return dict(t=t, u=u, errs=errs, cv=cv_err, ts=ts, Us=Us)


HEADER = ("# H/dp  max over the probes of |u - u_Terzaghi|/{scale} at T = 0.05 / 0.2 / 0.5 / 1  |  max over {T_FROM} <= T, t <= {END_TIME:g} s "
          "at each probe depth [m]  |  c_v(sim)/c_v(series fit) - 1  |  max |U - U_Terzaghi| of the settlement")


def main(resolutions):
    configure(f"dp{resolutions[0]}")
    print(f"# One-dimensional consolidation (Terzaghi), H = {H:g} m, n {N:g}, K {K:g} m/s, E_oed {E_OED / 1e3:.1f} kPa")
    print(f"# B = {B:.4f}, c_v = {CV:.4e} m^2/s, H^2/c_v = {H * H / CV:.3f} s, u0 at the floor = {U0:.1f} Pa")
    print("# Under its own buoyant weight, started undrained (cases dp<N>)")
    print(HEADER.format(scale="u0(H)", T_FROM=T_FROM, END_TIME=END_TIME))
    problems = [("self-weight", self_weight, "u0(H)")]
    if all(os.path.isdir(f"load{n}") for n in resolutions):
        problems.append(("surface load", surface_load, "B q"))
    results, ok = {}, True
    for name, make, scale in problems:
        if name == "surface load":
            q, tr = load_of(f"load{resolutions[0]}")
            print(f"# Under a surface load q = {q:g} Pa raised over t_r = {tr:g} s (T = {CV * tr / H ** 2:.3f}), "
                  f"started drained for its own weight (cases load<N>); B q = {B * q:.1f} Pa")
            print(HEADER.format(scale="(B q)", T_FROM=T_FROM, END_TIME=END_TIME))
        results[name] = {n: evaluate(n, make(n)) for n in resolutions}
        finest = results[name][max(resolutions)]
        ok &= max(finest["errs"]) <= ERR_TARGET and abs(finest["cv"]) <= CV_TARGET
    plot(results, {name: make for name, make, _ in problems})
    print(f"# targets at H/dp {max(resolutions)} ({', '.join(results)}): error <= {ERR_TARGET} of the scale for T >= {T_FROM}, "
          f"|c_v error| <= {CV_TARGET}: {'MET' if ok else 'MISSED'}")
    return 0 if ok else 1


def plot(results, makers):
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("# matplotlib not found: no consolidation.png")
        return
    rows = len(results)
    fig, axes = plt.subplots(rows, 2, figsize=(11, 4.5 * rows), squeeze=False)
    tt = np.linspace(0.002, END_TIME, 240)
    colours = ["C0", "C1", "C2", "C3"]
    styles = {0: ":", 1: "--"}
    for row, (name, res) in enumerate(results.items()):
        ax, bx = axes[row]
        p = makers[name](max(res))
        label = "u0(H)" if name == "self-weight" else "B q"
        for k, y in enumerate(PROBE_Y):
            ax.plot(CV * tt / H ** 2, p["u"](H - y, tt) / p["scale"], "-", color=colours[k], lw=1.2,
                    label=f"Terzaghi, depth {H - y:.4f} m")
        for i, (n, r) in enumerate(sorted(res.items())):
            for k in range(len(PROBE_Y)):
                ax.plot(CV * r["t"] / H ** 2, r["u"][:, k] / p["scale"], styles.get(i, "-."), color=colours[k], lw=1,
                        label=f"SPH H/dp {n}" if k == 0 else None)
        ax.set_xlabel("T = c_v t / H^2")
        ax.set_ylabel(f"excess pore pressure u / {label}")
        ax.set_xlim(0, CV * END_TIME / H ** 2)
        ax.set_ylim(-0.2, 1.4)
        ax.legend(fontsize=7, ncol=2)
        ax.set_title(f"Excess pore pressure ({name})")
        bx.plot(CV * tt / H ** 2, p["U"](tt), "k-", lw=1.2, label="Terzaghi U(T)")
        for i, (n, r) in enumerate(sorted(res.items())):
            bx.plot(CV * r["ts"] / H ** 2, r["Us"], "o" if i else "s", ms=4, mfc="none", label=f"SPH H/dp {n}: settlement / s_inf")
        bx.set_xlabel("T = c_v t / H^2")
        bx.set_ylabel("degree of consolidation U")
        bx.set_xlim(0, CV * END_TIME / H ** 2)
        bx.set_ylim(0, 1.2)
        bx.legend(fontsize=8)
        bx.set_title(f"Settlement of the soil surface ({name})")
    fig.tight_layout()
    fig.savefig("consolidation.png", dpi=120)


if __name__ == "__main__":
    res = [int(a) for a in sys.argv[1:]] or [20, 40]
    sys.exit(main(res))
