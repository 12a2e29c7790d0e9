#!/usr/bin/python3
"""Study of the HPFRCC model: fibre pull-out, tension and bending (docs/physics.md
"Fibre pull-out", docs/models/hpfrcc.md).

Runs the HPFRCC scenes on the Python module (fracdem.study: worker processes), then draws the figures of
docs/models/hpfrcc.md (after seed Figs. 17-22) and writes summary.json / summary.md next to
them:

  pullout.png          one fibre pulled out of a block (scenes/fiber_pullout.yaml) at the
                       inclinations 0, 30 and 60 degrees: (a) in-plane force `load` against the
                       opening 0.1 m/s x time, with the analytic three-phase curve of
                       docs/physics.md "Fibre pull-out" (F1 = E_f h_f eps1, w1 = eps1 l0,
                       phase B to F2 = r F1 over d_f, phase C linear to zero at
                       L_e = l0 / (2 cos theta); in-plane F = cos theta F'(opening cos theta))
                       as thin dashed lines; (b) the same
                       in fibre coordinates, F / cos theta against opening x cos theta: one curve
  stress_strain.png    stress against strain of the tension bar (scenes/hpfrcc_tension.yaml)
                       for v_f in {0.001, 0.2, 0.4, 0.81}: the realisations thin, their mean
                       thick (seed Fig. 20)
  load_deflection.png  pin load wall2_fy against the deflection -wall2_uy of the notched beam
                       in three-point bending (scenes/hpfrcc_bending.yaml), per v_f (seed Fig. 22)
  cracks_tension.png   the tension bars at the end of their runs (seed realisation 1 per v_f,
                       stacked): polygons as light outlines, broken matrix bonds thick red,
                       intact fibres thin blue, pulled-out fibres grey (seed Fig. 19)
  cracks_bending.png   the same for the beams (seed Fig. 21)

Run it from the repository: /usr/bin/python3 scripts/study_hpfrcc.py [--quick]. If `import
fracdem` fails, the module is taken from <repo>/build/release/python (built by scripts/build).
--fracdem RUNNER runs the runner's command line instead of the module.

Runs: OUT/runs/<key>/ (default OUT = build/study-hpfrcc), each with the run's files
(observables.csv, breaks.csv, run.json, scene.pvd and the VTK frames) and run.log. A folder
that holds a completed run.json of the same resolved scene is not run again; any other is
cleared and run again. Every run has one kernel thread; --jobs of them run at a time (default 2). The pull-out runs take seconds, the tension and
bending runs minutes each. The realisations are the runner's --seed 1 and --seed 2; the
tension runs use --set quasi_static.strain_step (default 5e-4, twice the scene's 2.5e-4,
so that the study fits in about 45 minutes with two jobs; --strain-step 2.5e-4 for the
scene's). The inclined pull-out runs get stop.max_time 1.1 L_e / (v cos theta), past their
full pull-out (the scene's 0.05 s covers theta = 0 only).

The crack figures read the last polygons and bonds frames of scene.pvd (fracdem.read_run). The
VTK output writes only every few load steps (tension) or every 5000 steps (bending), so the
breaks after that frame are taken from breaks.csv (table by its family, bond index within
the table; the mapping is checked on the breaks the frame holds) and drawn on the frame's
positions.

Summary, per v_f (mean +- half the range of the realisations): initial modulus (slope
through the origin of stress against strain for strain <= 1e-3), peak stress and strain at
the peak, dissipated energy density to the end of the run (the integral of stress over
strain), the final cracks, crack_zone_width and fibres pulled out, the stress drops of
more than 10 % of the peak between two load steps; for bending the initial stiffness (line
fit of load against deflection up to the first row at 40 % of the peak load), peak load, deflection at the
peak, the load at twice that deflection (residual strength) and the work of the pin. The
checks compare with the seed's findings: stiffening and strengthening with v_f, wider crack
zones, failure in several steps and more (parallel) cracks at high v_f; and list unrelaxed
load steps and tension runs not broken in two. OUT/history.json records every call's run
phase.

--quick: a 30 x 10 tension bar to strain 0.01, the bending runs to max_time 0.02 s, seed 1
only (their own folders, *_quick). Its figures and summary go to OUT/quick unless
--figures is given, so the documented figures are not replaced.
"""

import math
import re
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
try:
    from fracdem import study
except ImportError:  # not installed: the module of the build tree
    sys.path.insert(0, str(ROOT / "build/release/python"))
    from fracdem import study
from fracdem.study import plt  # noqa: E402
from matplotlib.collections import LineCollection, PolyCollection  # noqa: E402
from matplotlib.lines import Line2D  # noqa: E402

PULLOUT = "scenes/fiber_pullout.yaml"
TENSION = "scenes/hpfrcc_tension.yaml"
BENDING = "scenes/hpfrcc_bending.yaml"
INCLINATIONS = [0, 30, 60]
VFS = [0.001, 0.2, 0.4, 0.81]          # the seed's Fig. 19/21 contents
SEEDS = [1, 2]
STRAIN_STEP = 5.0e-4                   # the study's tension strain step (the scene: 2.5e-4)
# The quick bar is 30 mm long: its right grip moves in with it (the scene's starts at 56 mm).
QUICK_TENSION = ["model.nx=30", "model.ny=10", "loading[1].group.x_above=26.0e-3", "quasi_static.max_strain=0.01"]
QUICK_BENDING = ["stop.max_time=0.02"]
# scenes/fiber_pullout.yaml (fibre from x = 8.5 to 16.5 mm, the halves split at 12 mm, pulled at 0.1 m/s)
PO_V, PO_GAUGE, PO_L0 = 0.1, 12.0e-3, 8.0e-3
PO_EF, PO_HF, PO_EPS1, PO_R, PO_DF = 2.1e8, 1.0e-4, 0.02, 0.5, 0.1e-3   # E_f, h_f, d1/L_c, F2/F1, d_f = 0.1 L_c
PO_TIME = 0.05                         # the scene's stop.max_time
MODULUS_STRAIN = 1.0e-3                # initial modulus: the rows up to this strain
DROP = 0.10                            # stress drops counted: more than this share of the peak
STIFF_SHARE = 0.4                      # bending stiffness: the rows up to this share of the peak load
VF_COLORS = {0.001: "tab:gray", 0.2: "tab:blue", 0.4: "tab:green", 0.81: "tab:red"}
INC_COLORS = {0: "tab:blue", 30: "tab:orange", 60: "tab:green"}
CAUSE_NAMES = {"strain": 1, "rotation": 2, "both": 3, "other": 4, "peeling": 5, "wall_tension": 6, "wall_bending": 7,
               "pullout": 8, "pull_out": 8, "fiber_rupture": 9}
PULLED, RUPTURED = 8, 9
DPI = 120


def rel(p):
    """A path relative to the repository root where possible (for the summary)."""
    return study.rel(p, ROOT)


def vf_label(vf):
    return f"v_f = {vf:g}"


# ---------------------------------------------------------------------------- runs

def pullout_time(theta):
    """stop.max_time of a pull-out run: 1.1 times the in-plane opening of full pull-out, L_e / cos theta."""
    c = math.cos(math.radians(theta))
    return max(PO_TIME, 1.1 * PO_L0 / (2.0 * c * c) / PO_V)


def pullout_run(theta, quick):
    sets = [f"model.fibers[0].inclination={theta:g}"]
    t = pullout_time(theta)
    if t > PO_TIME:
        sets.append(f"stop.max_time={t:.4g}")
    return study.Run(f"pullout_theta{theta:g}" + ("_quick" if quick else ""), PULLOUT, sets, cost=1.0 + 20.0 * t,
               label=f"θ = {theta:g}°")


def tension_run(vf, seed, quick, strain_step):
    sets = [f"model.fiber_volume_fraction={vf:g}", f"quasi_static.strain_step={strain_step:g}"]
    sets += QUICK_TENSION if quick else []
    return study.Run(f"tension_vf{vf:g}_s{seed}" + ("_quick" if quick else ""), TENSION, sets, seed=seed,
               cost=(30.0 if quick else 300.0 * 2.5e-4 / strain_step) * (1.0 + vf), label=vf_label(vf))


def bending_run(vf, seed, quick):
    sets = [f"model.fiber_volume_fraction={vf:g}"] + (QUICK_BENDING if quick else [])
    return study.Run(f"bending_vf{vf:g}_s{seed}" + ("_quick" if quick else ""), BENDING, sets, seed=seed,
               cost=(30.0 if quick else 240.0) * (1.0 + 0.5 * vf), label=vf_label(vf))


# ---------------------------------------------------------------------- analysis

def wall_seconds(d):
    w = d["run"].get("wall_seconds")
    return float(w) if w is not None else float("nan")


def trapz(y, x):
    y, x = np.asarray(y, float), np.asarray(x, float)
    return float(np.sum(0.5 * (y[1:] + y[:-1]) * np.diff(x))) if len(x) > 1 else 0.0


def drops(sig, peak):
    """Stress drops between consecutive rows of more than DROP x peak: (count, their strain rows)."""
    d = sig[:-1] - sig[1:]
    k = np.nonzero(d > DROP * peak)[0] + 1
    return int(len(k)), k


def common_end(d):
    return {
        "stop_reason": d["run"].get("stop_reason", ""),
        "particles": d["run"].get("particles"),
        "steps": d["run"].get("steps"),
        "fibers": int(d["fibers_intact"][0] + d["fibers_pulled_out"][0] + d["fibers_ruptured"][0]),
        "fibers_intact_end": int(d["fibers_intact"][-1]),
        "fibers_pulled_out_end": int(d["fibers_pulled_out"][-1]),
        "fibers_ruptured_end": int(d["fibers_ruptured"][-1]),
        "matrix_broken_end": int(d["matrix_broken"][-1]),
        "cracks_end": int(d["cracks"][-1]),
        "max_cracks": int(np.max(d["cracks"])),
        "crack_zone_width_mm_end": float(d["crack_zone_width"][-1] * 1e3),
    }


def tension_metrics(d):
    eps, sig = d["strain"], d["stress"]
    k = int(np.argmax(sig))
    peak = float(sig[k])
    j = np.nonzero((eps > 0) & (eps <= MODULUS_STRAIN * (1 + 1e-9)))[0]
    if not len(j):
        j = np.nonzero(eps > 0)[0][:1]
    E0 = float(np.sum(sig[j] * eps[j]) / np.sum(eps[j] ** 2)) if len(j) else float("nan")
    nd, kd = drops(sig, peak)
    m = {
        "wall_seconds": wall_seconds(d),
        "load_steps": int(d["load_step"][-1]),
        "unrelaxed_load_steps": int(np.sum(d["relaxed"] == 0)),
        "initial_modulus_MPa": E0 / 1e6,
        "modulus_rows": int(len(j)),
        "matrix_broken_at_modulus_rows": int(d["matrix_broken"][j[-1]]) if len(j) else 0,
        "peak_stress_MPa": peak / 1e6,
        "strain_at_peak": float(eps[k]),
        "strain_end": float(eps[-1]),
        "stress_end_MPa": float(sig[-1] / 1e6),
        "energy_density_kJ_m3": trapz(sig, eps) / 1e3,
        "stress_drops": nd,
        "stress_drop_strains": [float(eps[i]) for i in kd],
        "broken_in_two": "broken in two" in d["run"].get("stop_reason", ""),
        **common_end(d),
    }
    # broken matrix bonds next to the grips (within half a fibre length of the bar's ends), from breaks.csv
    mod = d["run"].get("scene", {}).get("model", {})
    length = float(mod.get("nx", 60)) * float(mod.get("spacing", 1e-3))
    xb = np.array([float(r["x"]) for r in study.rows(d["result"].breaks) if r["family"] == "matrix"])
    band = 0.5 * float(mod.get("fiber_length", 8e-3))
    m["matrix_broken_near_grips"] = int(np.sum((xb < band) | (xb > length - band))) if len(xb) else 0
    m["grip_band_mm"] = band * 1e3
    return m


def bending_curve(d):
    """(deflection m, load N/m): the pin is wall 2; load = wall2_fy (the particles push it up), deflection = -wall2_uy."""
    return -d["wall2_uy"], d["wall2_fy"]


def bending_metrics(d):
    u, F = bending_curve(d)
    k = int(np.argmax(F))
    peak = float(F[k])
    k40 = int(np.argmax(F >= STIFF_SHARE * peak))   # the first row at STIFF_SHARE of the peak load
    j = np.arange(0, max(k40, 1) + 1)
    if len(j) >= 2:
        K = float(np.polyfit(u[j], F[j], 1)[0])
    else:
        K = float("nan")
    up = float(u[k])
    res = float(np.interp(2 * up, u, F)) if 2 * up <= u[-1] else float("nan")
    m = {
        "wall_seconds": wall_seconds(d),
        "initial_stiffness_N_per_mm_per_mm": K / 1e6,   # (N/m)/m -> (N/mm)/mm
        "stiffness_rows": int(len(j)),
        "peak_load_N_per_mm": peak / 1e3,
        "deflection_at_peak_mm": up * 1e3,
        "load_at_2x_peak_deflection_N_per_mm": res / 1e3,
        "residual_ratio": res / peak if peak > 0 else float("nan"),
        "deflection_end_mm": float(u[-1] * 1e3),
        "load_end_N_per_mm": float(F[-1] / 1e3),
        "work_mJ_per_mm": trapz(F, u),                  # J/m -> mJ/mm
        "min_wall2_fy_N_per_m": float(np.min(F)),
        "load_drops": drops(F, peak)[0],
        **common_end(d),
    }
    return m


def spread(vals):
    v = np.array([x for x in vals if x is not None and isinstance(x, (int, float)) and math.isfinite(x)], float)
    if not len(v):
        return {"mean": float("nan"), "pm": float("nan"), "n": 0, "values": list(vals)}
    return {"mean": float(v.mean()), "pm": float(0.5 * (v.max() - v.min())), "n": int(len(v)),
            "values": [float(x) if x is not None else float("nan") for x in vals]}


def aggregate(per_run):
    """per_run: {vf: [metrics...]} -> {vf: {key: spread}} for the numeric keys."""
    out = {}
    for vf, ms in per_run.items():
        keys = [k for k, v in ms[0].items() if isinstance(v, (int, float)) and not isinstance(v, bool)]
        out[vf] = {k: spread([m.get(k) for m in ms]) for k in keys}
        out[vf]["realisations"] = len(ms)
    return out


def monotone(vals, increasing=True):
    v = list(vals)
    if len(v) < 2 or not all(math.isfinite(x) for x in v):
        return None
    return all((b > a) if increasing else (b < a) for a, b in zip(v, v[1:]))


# ---------------------------------------------------------------------- pull-out

def pullout_analytic(opening, theta):
    """In-plane force F(opening) = cos theta F'(opening cos theta) of the three-phase law (N/m)."""
    c = math.cos(math.radians(theta))
    w = np.asarray(opening, float) * c
    kf = PO_EF * PO_HF / PO_L0
    w1 = PO_EPS1 * PO_L0
    F1 = kf * w1
    F2 = PO_R * F1
    Le = PO_L0 / (2.0 * c)
    F = np.zeros_like(w)
    a = w <= w1
    F[a] = kf * w[a]
    b = (w > w1) & (w <= w1 + PO_DF)
    F[b] = F1 * (1 - (1 - PO_R) * (w[b] - w1) / PO_DF)
    cc = (w > w1 + PO_DF) & (w < Le)
    s = (w[cc] * (Le - PO_DF) - w1 * Le) / (Le - PO_DF - w1)
    F[cc] = F2 * (1 - (s - PO_DF) / (Le - PO_DF))
    return c * F, {"F1": F1, "F2": F2, "w1": w1, "d_f": PO_DF, "L_e": Le, "k_f": kf}


def pullout_metrics(d, theta):
    t, F = d["time"], d["load"]
    op = PO_V * t
    op_gauge = d["strain"] * PO_GAUGE
    Fa, par = pullout_analytic(op, theta)
    crack = np.nonzero(d["matrix_broken"] >= d["matrix_broken"][-1])[0]   # rows with the crack complete
    k0 = int(crack[0]) + 1 if len(crack) else 0   # the row of the break still holds the matrix bonds' force
    dev = np.abs(F[k0:] - Fa[k0:])
    i = int(np.argmax(dev)) + k0
    c = math.cos(math.radians(theta))
    ko = np.nonzero(d["fibers_intact"] == 0)[0]
    return {
        "theta_deg": theta,
        "stop_reason": d["run"].get("stop_reason", ""),
        "max_time_s": float(t[-1]),
        "peak_force_N_per_m": float(F[k0:].max()),
        "analytic_peak_N_per_m": float(c * par["F1"]),
        "opening_at_peak_mm": float(op[k0 + int(np.argmax(F[k0:]))] * 1e3),
        "analytic_opening_at_peak_mm": float(par["w1"] / c * 1e3),
        "pulled_out_at_opening_mm": float(op[ko[0]] * 1e3) if len(ko) else float("nan"),
        "analytic_pullout_opening_mm": float(par["L_e"] / c * 1e3),
        "max_deviation_N_per_m": float(dev.max()),
        "max_deviation_rel_F1cos": float(dev.max() / (c * par["F1"])),
        "max_deviation_at_opening_mm": float(op[i] * 1e3),
        "crack_complete_at_opening_mm": float(op[k0 - 1] * 1e3) if k0 else 0.0,
        "matrix_peak_N_per_m": float(F[:k0].max()) if k0 else 0.0,
        "gauge_vs_time_opening_max_diff_mm": float(np.max(np.abs(op - op_gauge)) * 1e3),
        "law": {k: float(v) for k, v in par.items()},
    }


def fig_pullout(po, path):
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(12.5, 5.0), gridspec_kw={"width_ratios": [1.3, 1]})
    ins = a1.inset_axes([0.42, 0.40, 0.55, 0.55])
    par0 = pullout_analytic(np.zeros(1), 0)[1]
    w1, F1, F2, df = par0["w1"] * 1e3, par0["F1"] / 1e3, par0["F2"] / 1e3, par0["d_f"] * 1e3
    for theta, (d, m) in po.items():
        col = INC_COLORS.get(theta, "k")
        op = PO_V * d["time"]
        c = math.cos(math.radians(theta))
        x = np.linspace(0, op[-1], 8001)
        Fa, par = pullout_analytic(x, theta)
        for a in (a1, ins):
            a.plot(op * 1e3, d["load"] / 1e3, "-", lw=1.6, color=col,
                   label=f"θ = {theta:g}°: model, max deviation {m['max_deviation_N_per_m']:.2g} N/m")
            a.plot(x * 1e3, Fa / 1e3, "--", lw=0.8, color="k")
        a2.plot(op * c * 1e3, d["load"] / c / 1e3, "-", lw=1.6, color=col, label=f"θ = {theta:g}°: L_e = {par['L_e'] * 1e3:.3g} mm")
        a2.plot(x * c * 1e3, Fa / c / 1e3, "--", lw=0.8, color="k")
        ins.annotate("A", (0.5 * w1 / c, 0.5 * c * F1), xytext=(-10, 0), textcoords="offset points", fontsize=8, color=col)
    a1.plot([], [], "--", lw=0.8, color="k", label="analytic (docs/physics.md)")
    a2.plot([], [], "--", lw=0.8, color="k", label="analytic")
    ins.set_xlim(0, 0.7)
    ins.set_ylim(0, F1 * 1.12)
    ins.set_title("zoom: phases A and B (shading for θ = 0°)", fontsize=8)
    ins.tick_params(labelsize=7)
    ins.grid(True, lw=0.3, alpha=0.5)
    for a in (ins, a2):
        a.axvspan(0, w1, color="tab:blue", alpha=0.07, lw=0)
        a.axvspan(w1, w1 + df, color="tab:orange", alpha=0.12, lw=0)
    ins.text(0.6 * w1, F1 * 1.03, "A", ha="center", fontsize=9, weight="bold")
    ins.text(w1 + 0.5 * df, F1 * 1.03, "B", ha="center", fontsize=9, weight="bold")
    ins.text(w1 + df + 0.05, F2 * 1.08, "C", ha="left", fontsize=9, weight="bold")
    a2.text(0.5 * w1, F1 * 1.03, "A", ha="center", fontsize=9, weight="bold")
    a2.text(w1 + 0.5 * df, F1 * 1.03, "B", ha="center", fontsize=9, weight="bold")
    a2.text(w1 + df + 0.3, F2 * 1.02, "C: friction, linear to 0 at L_e", ha="left", fontsize=8.5, weight="bold")
    a1.text(0.02, 0.03, "A: debonding, elastic to F1 = E_f h_f ε1\nB: hook straightens, F1 → F2 = r F1 over d_f\n"
            "C: friction, linear to 0 at L_e = l0 / (2 cos θ)\ninclined: F = cos θ F'(Δ cos θ)", transform=a1.transAxes,
            fontsize=7.5, va="bottom", bbox=dict(fc="white", ec="0.8", lw=0.5))
    for a in (a1, a2):
        a.grid(True, lw=0.3, alpha=0.5)
        a.set_ylim(0, F1 * 1.15)
        a.set_xlim(left=0)
    km = max(m["crack_complete_at_opening_mm"] for _, m in po.values())
    a1.set_xlabel("opening Δ (mm)")
    a1.set_ylabel("fibre force F (N/mm per mm thickness)")
    a1.set_title(f"(a) in-plane force against the opening; the matrix cracks at Δ ≤ {km:.2g} mm (its force off scale)",
                 fontsize=9, loc="left")
    a1.legend(fontsize=7.5, loc="center right", bbox_to_anchor=(1.0, 0.25))
    a2.set_xlabel("opening along the fibre, Δ cos θ (mm)")
    a2.set_ylabel("F / cos θ (N/mm per mm thickness)")
    a2.set_title("(b) fibre coordinates: A and B coincide, C ends at L_e", fontsize=9, loc="left")
    a2.legend(fontsize=8, loc="upper right")
    study.save(fig, path, DPI)


# ----------------------------------------------------------------- tension, bending

def mean_curve(curves, broken):
    """Mean of (x, y) curves on a common x grid; a curve that ended broken in two counts as 0 after
    its end, one that ended otherwise is left out after its end."""
    xs = np.unique(np.concatenate([c[0] for c in curves]))
    ys = []
    for (x, y), b in zip(curves, broken):
        v = np.interp(xs, x, y)
        v[xs > x[-1]] = 0.0 if b else np.nan
        ys.append(v)
    return xs, np.nanmean(np.array(ys), axis=0)


def fig_stress_strain(ten, agg, path):
    fig, ax = plt.subplots(figsize=(7.5, 4.8))
    for vf, runs in ten.items():
        col = VF_COLORS.get(vf, "k")
        curves, broken = [], []
        for d, m in runs:
            ax.plot(d["strain"], d["stress"] / 1e6, "-", lw=0.6, color=col, alpha=0.55)
            curves.append((d["strain"], d["stress"] / 1e6))
            broken.append(m["broken_in_two"])
        x, y = mean_curve(curves, broken)
        a = agg[vf]
        ax.plot(x, y, "-", lw=1.8, color=col,
                label=f"{vf_label(vf)}: peak {a['peak_stress_MPa']['mean']:.3g} ± {a['peak_stress_MPa']['pm']:.2g} MPa "
                      f"({len(runs)} realisations)")
    ax.set_xlabel("strain ε")
    ax.set_ylabel("stress σ (MPa)")
    ax.set_xlim(left=0)
    ax.set_ylim(bottom=0)
    ax.grid(True, lw=0.3, alpha=0.5)
    ax.legend(fontsize=8)
    ax.set_title("uniaxial tension, 60 × 20 mm bar (scenes/hpfrcc_tension.yaml): mean thick, realisations thin",
                 fontsize=9)
    study.save(fig, path, DPI)


def fig_load_deflection(ben, agg, path):
    fig, ax = plt.subplots(figsize=(7.5, 4.8))
    for vf, runs in ben.items():
        col = VF_COLORS.get(vf, "k")
        curves = []
        for d, m in runs:
            u, F = bending_curve(d)
            ax.plot(u * 1e3, F / 1e3, "-", lw=0.6, color=col, alpha=0.55)
            curves.append((u * 1e3, F / 1e3))
        x, y = mean_curve(curves, [False] * len(curves))
        a = agg[vf]
        ax.plot(x, y, "-", lw=1.8, color=col,
                label=f"{vf_label(vf)}: peak {a['peak_load_N_per_mm']['mean']:.3g} ± {a['peak_load_N_per_mm']['pm']:.2g} N/mm "
                      f"({len(runs)} realisations)")
    ax.set_xlabel("pin deflection (mm)")
    ax.set_ylabel("pin load (N/mm per mm thickness)")
    ax.set_xlim(left=0)
    ax.set_ylim(bottom=0)
    ax.grid(True, lw=0.3, alpha=0.5)
    ax.legend(fontsize=8)
    ax.set_title("notched beam in three-point bending (scenes/hpfrcc_bending.yaml): mean thick, realisations thin",
                 fontsize=9)
    study.save(fig, path, DPI)


# ---------------------------------------------------------------------- VTK frames

def last_frame(run, part):
    """(step, Frame) of the last frame of part (bonds, polygons) in scene.pvd."""
    fr = study.frames_by_step(run, part)
    if not fr:
        raise RuntimeError(f"no {part} frame in {rel(Path(run.folder) / 'scene.pvd')}")
    return fr[-1][0], study.read_frame(fr[-1][1], part)


def crack_state(d):
    """Bonds and polygons of the last frame with every break of the run: points, bonds, type, cause (0 intact)."""
    step, bf = last_frame(d["result"], "bonds")
    pstep, pf = last_frame(d["result"], "polygons")
    pts, conn, arr = bf.points[:, :2], bf.lines, bf.cell_data
    polys = [pf.points[c, :2] for c in pf.polys]
    cause = arr["break_cause"].astype(int)
    families = [b.get("family") for b in d["run"]["scene"]["bonds"]]
    types = arr["type"].astype(int)
    offset = {t: int(np.argmax(types == t)) for t in np.unique(types)}
    count = {t: int(np.sum(types == t)) for t in np.unique(types)}

    def index(row):
        fam = row["family"]
        if fam not in families:
            return None
        t = families.index(fam)
        b = int(row["bond"])
        if t not in offset or b >= count[t]:
            return None
        return offset[t] + b

    rows = study.rows(d["result"].breaks)
    earlier = [r for r in rows if int(r["step"]) <= step]
    later = [r for r in rows if int(r["step"]) > step]
    bad = 0
    for r in earlier:
        i = index(r)
        if i is None or cause[i] != CAUSE_NAMES.get(r["cause"], -1):
            bad += 1
    mapping_ok = bad == 0 and len(earlier) == int(np.count_nonzero(cause))
    markers, added = [], 0
    for r in later:
        i = index(r) if mapping_ok else None
        if i is not None:
            if cause[i] == 0:
                cause[i] = CAUSE_NAMES.get(r["cause"], 4)
                added += 1
        else:
            markers.append((float(r["x"]), float(r["y"]), r["family"], CAUSE_NAMES.get(r["cause"], 4)))
    fiber_type = families.index("fiber") if "fiber" in families else -1
    info = {"frame": rel(bf.file), "frame_step": step, "polygons_frame_step": pstep, "run_steps": d["run"].get("steps"),
            "breaks_in_frame": int(np.count_nonzero(arr["break_cause"])), "breaks_after_frame": len(later),
            "added_from_breaks_csv": added, "drawn_as_points": len(markers), "mapping_checked": mapping_ok,
            "breaks_csv_rows": len(rows)}
    return {"pts": pts, "conn": conn, "types": types, "cause": cause, "fiber_type": fiber_type, "polys": polys,
            "markers": markers, "info": info}


def fig_cracks(states, path, title):
    n = len(states)
    xs = np.concatenate([s["pts"][:, 0] for s in states.values()]) * 1e3
    ys = [s["pts"][:, 1] * 1e3 for s in states.values()]
    w = float(xs.max() - xs.min()) + 4
    h = max(float(y.max() - y.min()) for y in ys) + 4
    fig, axs = plt.subplots(n, 1, figsize=(10.0, n * (10.0 * h / w + 0.55) + 0.5), squeeze=False)
    for ax, (vf, s) in zip(axs[:, 0], states.items()):
        P = s["pts"] * 1e3
        ax.add_collection(PolyCollection([p * 1e3 for p in s["polys"]], facecolors="none", edgecolors="0.72",
                                         linewidths=0.3, zorder=1))
        segs = np.stack([P[s["conn"][:, 0]], P[s["conn"][:, 1]]], axis=1)
        fib = s["types"] == s["fiber_type"]
        c = s["cause"]
        ax.add_collection(LineCollection(segs[fib & (c == PULLED)], colors="0.55", linewidths=0.7, zorder=2))
        ax.add_collection(LineCollection(segs[fib & (c == 0)], colors="tab:blue", linewidths=0.6, zorder=3))
        ax.add_collection(LineCollection(segs[fib & (c == RUPTURED)], colors="tab:purple", linewidths=0.9, zorder=3))
        ax.add_collection(LineCollection(segs[~fib & (c != 0)], colors="tab:red", linewidths=2.0, zorder=4))
        for x, y, fam, cz in s["markers"]:
            if fam != "fiber":
                ax.plot(x * 1e3, y * 1e3, "o", ms=2.5, color="tab:red", zorder=5)
        lo, hi = P.min(axis=0) - 2, P.max(axis=0) + 2
        for k, wl in enumerate(s.get("walls", [])):   # supports and pin: the rectangle around each segment, at the end
            if wl.get("type") != "segment" or not wl.get("thickness"):
                continue
            dx, dy = s["wall_shift"].get(k, (0.0, 0.0))
            a_, b_ = np.array(wl["a"], float) + (dx, dy), np.array(wl["b"], float) + (dx, dy)
            t_ = b_ - a_
            nrm = np.array([-t_[1], t_[0]]) / np.hypot(*t_) * 0.5 * wl["thickness"]
            q = np.array([a_ + nrm, b_ + nrm, b_ - nrm, a_ - nrm]) * 1e3
            ax.add_patch(plt.Polygon(q, closed=True, fc="0.35", ec="k", lw=0.5, zorder=6))
            lo, hi = np.minimum(lo, q.min(axis=0) - 0.5), np.maximum(hi, q.max(axis=0) + 0.5)
        ax.set_xlim(lo[0], hi[0])
        ax.set_ylim(lo[1], hi[1])
        ax.set_aspect("equal")
        ax.set_ylabel("y (mm)")
        m = s["metrics"]
        ax.set_title(f"{vf_label(vf)}: {s['end']}, {m['matrix_broken_end']} broken matrix bonds, "
                     f"{m['cracks_end']} cracks, crack zone {m['crack_zone_width_mm_end']:.3g} mm; fibres: "
                     f"{m['fibers_intact_end']} intact, {m['fibers_pulled_out_end']} pulled out", fontsize=8.5)
    axs[-1, 0].set_xlabel("x (mm)")
    hnd = [Line2D([], [], color="0.72", lw=0.8, label="polygons"),
           Line2D([], [], color="tab:red", lw=2.0, label="broken matrix bond"),
           Line2D([], [], color="tab:blue", lw=0.8, label="intact fibre"),
           Line2D([], [], color="0.55", lw=0.8, label="pulled-out fibre")]
    fig.legend(handles=hnd, loc="lower center", ncol=4, fontsize=9, frameon=False)
    fig.suptitle(title, fontsize=10)
    fig.tight_layout(rect=(0, 0.35 / fig.get_figheight(), 1, 1 - 0.25 / fig.get_figheight()))
    save_compact(fig, path)
    plt.close(fig)


def save_compact(fig, path):
    """savefig as a 128-colour PNG (median cut, no dithering): the crack figures hold thousands of
    antialiased lines, a quarter of the bytes of the full-colour file."""
    try:
        import io
        from PIL import Image
        buf = io.BytesIO()
        fig.savefig(buf, dpi=DPI, format="png")
        im = Image.open(io.BytesIO(buf.getvalue())).convert("RGB")
        im.quantize(colors=128, method=Image.Quantize.MEDIANCUT, dither=Image.Dither.NONE).save(path, optimize=True)
    except (ImportError, AttributeError):
        fig.savefig(path, dpi=DPI)


# ------------------------------------------------------------------------ summary

def g(v, nd=4):
    if v is None:
        return "–"
    if isinstance(v, bool):
        return "yes" if v else "no"
    if isinstance(v, float):
        return "–" if not math.isfinite(v) else f"{v:.{nd}g}"
    return str(v)


def pm(a, k, nd=3):
    s = a.get(k)
    if s is None or not math.isfinite(s["mean"]):
        return "–"
    n, tot = s.get("n", 0), len(s.get("values", []))
    return f"{s['mean']:.{nd}g} ± {s['pm']:.2g}" + (f" ({n} of {tot})" if n < tot else "")


TEN_COLS = [("initial_modulus_MPa", "E₀ (MPa)"), ("peak_stress_MPa", "peak σ (MPa)"), ("strain_at_peak", "ε at peak"),
            ("energy_density_kJ_m3", "∫σdε (kJ/m³)"), ("strain_end", "ε end"), ("cracks_end", "cracks end"),
            ("max_cracks", "cracks max"), ("crack_zone_width_mm_end", "crack zone (mm)"),
            ("matrix_broken_end", "broken matrix"), ("fibers", "fibres"), ("fibers_pulled_out_end", "pulled out"),
            ("stress_drops", "drops > 10 %"), ("matrix_broken_near_grips", "broken ≤ L_f/2 from grips"),
            ("unrelaxed_load_steps", "unrelaxed steps"), ("wall_seconds", "run s")]
BEN_COLS = [("initial_stiffness_N_per_mm_per_mm", "K₀ (N/mm per mm)"), ("peak_load_N_per_mm", "peak F (N/mm)"),
            ("deflection_at_peak_mm", "δ at peak (mm)"), ("load_at_2x_peak_deflection_N_per_mm", "F at 2δ_peak (N/mm)"),
            ("residual_ratio", "F(2δ)/F_peak"), ("load_end_N_per_mm", "F end (N/mm)"), ("deflection_end_mm", "δ end (mm)"),
            ("work_mJ_per_mm", "work (mJ/mm)"), ("load_drops", "drops > 10 %"), ("cracks_end", "cracks end"),
            ("crack_zone_width_mm_end", "crack zone (mm)"), ("matrix_broken_end", "broken matrix"), ("fibers", "fibres"),
            ("fibers_pulled_out_end", "pulled out"), ("wall_seconds", "run s")]


def write_summary(fig_dir, summ):
    study.write_json(fig_dir / "summary.json", summ)
    L = ["# HPFRCC study (scripts/study_hpfrcc.py)", ""]
    L.append(f"Mode: {summ['mode']}. Command: `{summ['command']}`. Runs in `{summ['runs_dir']}`. "
             f"Wall time of this call: {summ['wall_seconds']:.0f} s ({summ['jobs']} runs at a time); sum of the runs' "
             f"own wall times (run.json): {summ['run_seconds_total']:.0f} s. Tension strain step: "
             f"{summ['tension_strain_step']:g} (the scene's: 2.5e-4). "
             f"Realisations: --seed {', '.join(str(s) for s in summ['seeds'])}; ± is half the range over them.")
    L.append("")
    L += study.history_md(summ.get("history", []))
    if summ.get("history"):
        L.append("")
    if summ.get("pullout"):
        L.append("## Single-fibre pull-out (scenes/fiber_pullout.yaml)")
        L.append("")
        law = next(iter(summ["pullout"].values()))["law"]
        L.append(f"Law: F1 = E_f h_f ε1 = {law['F1']:.4g} N/m, w1 = ε1 l0 = {law['w1'] * 1e3:.4g} mm, F2 = {law['F2']:.4g} N/m, "
                 f"d_f = {law['d_f'] * 1e3:.4g} mm, l0 = {PO_L0 * 1e3:g} mm; L_e = l0/(2 cos θ). Opening = 0.1 m/s × time. "
                 "The deviation is taken over the rows after the matrix crack is complete.")
        L.append("")
        cols = [("peak_force_N_per_m", "peak F (N/m)"), ("analytic_peak_N_per_m", "analytic cos θ F1"),
                ("opening_at_peak_mm", "Δ at peak (mm)"), ("analytic_opening_at_peak_mm", "analytic w1/cos θ"),
                ("pulled_out_at_opening_mm", "pulled out at Δ (mm)"), ("analytic_pullout_opening_mm", "analytic L_e/cos θ"),
                ("max_deviation_N_per_m", "max dev. from analytic (N/m)"), ("max_deviation_rel_F1cos", "… / (cos θ F1)"),
                ("max_deviation_at_opening_mm", "at Δ (mm)"), ("crack_complete_at_opening_mm", "crack complete at Δ (mm)")]
        L += study.md_table(["θ (°)"] + [t for _, t in cols], [[th] + [g(m.get(k)) for k, _ in cols]
                                                               for th, m in summ["pullout"].items()])
        L.append("")
    if summ.get("tension"):
        L.append("## Uniaxial tension (scenes/hpfrcc_tension.yaml)")
        L.append("")
        L += study.md_table(["v_f"] + [t for _, t in TEN_COLS], [[vf] + [pm(a, k) for k, _ in TEN_COLS]
                                                               for vf, a in summ["tension"].items()])
        L.append("")
        L.append(f"E₀: slope through the origin of σ(ε) over the rows with ε ≤ {MODULUS_STRAIN:g}. ∫σdε: to the end of "
                 "the run. Drops: decreases of σ between two load steps of more than 10 % of the peak. Crack zone: "
                 "crack_zone_width, the 5–95 % range of all broken matrix bonds along x, so two cracks far apart (at both "
                 "grips, say) give a wide zone. Broken ≤ L_f/2 from grips: broken matrix bonds (breaks.csv) within half a "
                 "fibre length of the bar's ends, where fewer fibres cross a section.")
        L.append("")
        L.append("Per run:")
        L.append("")
        L += study.md_table(["run", "E₀ (MPa)", "peak σ (MPa)", "ε at peak", "ε end", "drops at ε", "cracks", "zone (mm)",
                             "pulled out", "stop"],
                            [[key, g(m["initial_modulus_MPa"]), g(m["peak_stress_MPa"]), g(m["strain_at_peak"]), g(m["strain_end"]),
                              ", ".join(f"{e:.4g}" for e in m["stress_drop_strains"]) or "–", m["cracks_end"],
                              g(m["crack_zone_width_mm_end"]), f"{m['fibers_pulled_out_end']}/{m['fibers']}", m["stop_reason"]]
                             for key, m in summ["tension_runs"].items()])
        L.append("")
    if summ.get("bending"):
        L.append("## Three-point bending (scenes/hpfrcc_bending.yaml)")
        L.append("")
        L.append("Load = wall2_fy (the force of the beam on the pin, positive upwards: the pin pushes down), "
                 "deflection = −wall2_uy; N/m per unit thickness shown as N/mm per mm thickness.")
        L.append("")
        L += study.md_table(["v_f"] + [t for _, t in BEN_COLS], [[vf] + [pm(a, k) for k, _ in BEN_COLS]
                                                               for vf, a in summ["bending"].items()])
        L.append("")
        L.append(f"K₀: line fit of load against deflection from the start to the first row at "
                 f"{STIFF_SHARE:.0%} of the peak load (N/mm of load per mm of deflection, per mm thickness). F at 2δ_peak: the "
                 "residual strength ('–' when the run ended before). Work: ∫F dδ to the end. Drops: decreases of the load "
                 "between two rows of observables.csv (every 200 steps) of more than 10 % of the peak.")
        L.append("")
    L += ["## Checks", ""] + [f"- {s}" for s in summ["checks"]] + ["", "## Figures", ""] + [f"- {f}" for f in summ["figures"]] + [""]
    study.write_markdown(fig_dir / "summary.md", L)


def paper_checks(tagg, bagg):
    """The seed's findings against the means: (list of lines)."""
    out = []
    vfs = list(tagg)

    def means(agg, k):
        return [agg[v][k]["mean"] for v in agg]

    def fmt(vals, nd=3):
        return ", ".join(f"{x:.{nd}g}" if math.isfinite(x) else "–" for x in vals)

    def verdict(flag):
        return "holds" if flag else ("does not hold" if flag is not None else "not decidable")

    if tagg:
        for k, name in (("initial_modulus_MPa", "stiffening (E₀ grows with v_f)"),
                        ("peak_stress_MPa", "strengthening (peak stress grows with v_f)"),
                        ("energy_density_kJ_m3", "additional energy dissipation (∫σdε grows with v_f)"),
                        ("crack_zone_width_mm_end", "wider crack zones at high v_f (crack_zone_width grows with v_f)"),
                        ("cracks_end", "more (parallel) cracks at high v_f (cracks at the end grow with v_f)")):
            v = means(tagg, k)
            mono = monotone(v)
            lo_hi = v[-1] > v[0] if len(v) > 1 and math.isfinite(v[-1]) and math.isfinite(v[0]) else None
            out.append(f"tension, {name}: means {fmt(v)} for v_f = {fmt(vfs)}: monotone {verdict(mono)}; "
                       f"highest v_f above lowest: {verdict(lo_hi)}")
        v = means(tagg, "strain_at_peak")
        out.append(f"tension, failure strain decreases with v_f (seed; strain at peak): means {fmt(v)}: monotone "
                   f"decrease {verdict(monotone(v, increasing=False))}")
        d = means(tagg, "stress_drops")
        hi = d[-1] > 1 if d else None
        out.append(f"tension, failure in several steps at high v_f (stress drops > 10 % of the peak): means {fmt(d)}; "
                   f"v_f = {vfs[-1]:g} fails in more than one drop: {verdict(hi)}; more drops than at v_f = {vfs[0]:g}: "
                   f"{verdict(d[-1] > d[0] if len(d) > 1 else None)}")
    if bagg:
        bv = list(bagg)
        for k, name in (("initial_stiffness_N_per_mm_per_mm", "stiffness increased by fibres (K₀ grows with v_f)"),
                        ("peak_load_N_per_mm", "strength increases strongly (peak load grows with v_f)"),
                        ("load_at_2x_peak_deflection_N_per_mm", "high v_f still takes strong loads past the peak "
                                                                "(load at 2δ_peak grows with v_f)"),
                        ("load_end_N_per_mm", "load carried at the end of the run grows with v_f"),
                        ("work_mJ_per_mm", "additional dissipation (work of the pin grows with v_f)"),
                        ("crack_zone_width_mm_end", "larger crack systems at high v_f (crack_zone_width grows)")):
            v = [bagg[x][k]["mean"] for x in bv]
            out.append(f"bending, {name}: means {fmt(v)} for v_f = {fmt(bv)}: monotone {verdict(monotone(v))}; "
                       f"highest v_f above lowest: "
                       f"{verdict(v[-1] > v[0] if len(v) > 1 and math.isfinite(v[-1]) and math.isfinite(v[0]) else None)}")
    return out


# --------------------------------------------------------------------------- main

def main():
    """The command line: runs, figures, summary; exit status 1 if a run failed."""
    ap = study.parser(__doc__, "build/study-hpfrcc",
                      "30 x 10 tension bar to strain 0.01, bending to 0.02 s, seed 1 only; figures to OUT/quick",
                      "folder of the figures and summary (default docs/models/hpfrcc; quick: OUT/quick)")
    ap.add_argument("--strain-step", type=float, default=STRAIN_STEP,
                    help=f"quasi_static.strain_step of the tension runs (default {STRAIN_STEP:g}; the scene's is 2.5e-4)")
    ap.add_argument("--skip", default="", help="comma-separated parts not to run: pullout, tension, bending "
                                               "(completed runs in OUT are still analysed and drawn)")
    args = ap.parse_args()
    out = Path.cwd() / args.out
    fig_dir = Path.cwd() / args.figures if args.figures else (out / "quick" if args.quick else ROOT / "docs/models/hpfrcc")
    fig_dir.mkdir(parents=True, exist_ok=True)
    runner = study.resolve(args.fracdem, ROOT) if args.fracdem else None
    if runner is not None and not args.no_run and not runner.exists():
        sys.exit(f"study_hpfrcc.py: no runner at {args.fracdem} (build it: scripts/build, or leave --fracdem out)")
    runs_dir = out / "runs"
    runs_dir.mkdir(parents=True, exist_ok=True)
    t0 = time.time()
    jobs = max(1, args.jobs)
    skip = {s.strip() for s in args.skip.split(",") if s.strip()}
    seeds = SEEDS[:1] if args.quick else SEEDS

    po_runs = {th: pullout_run(th, args.quick) for th in INCLINATIONS}
    ten_runs = {vf: [tension_run(vf, s, args.quick, args.strain_step) for s in seeds] for vf in VFS}
    ben_runs = {vf: [bending_run(vf, s, args.quick) for s in seeds] for vf in VFS}
    runs = (([] if "pullout" in skip else list(po_runs.values()))
            + ([] if "tension" in skip else [r for rs in ten_runs.values() for r in rs])
            + ([] if "bending" in skip else [r for rs in ben_runs.values() for r in rs]))
    states, history = {}, study.read_history(out / "history.json")
    if not args.no_run:
        states, elapsed = study.run_all(runs, runs_dir, jobs, cwd=ROOT, runner=runner, say=lambda s: print(s, flush=True))
        history = study.record_history(out / "history.json", study.command_line(), t0, elapsed, jobs, states)

    all_runs = list(po_runs.values()) + [r for rs in ten_runs.values() for r in rs] + [r for rs in ben_runs.values() for r in rs]
    results = {r.key: study.result(r, runs_dir) for r in all_runs}
    failed = [f"{r.key}: {states.get(r.key, 'missing (not run here, or not completed)')}" for r in all_runs
              if results[r.key] is None]
    report = study.Report()
    checks, draw = report.checks, report.draw

    run_seconds = 0.0

    # pull-out
    po = {}
    for th, r in po_runs.items():
        if results[r.key] is not None:
            d = study.columns(results[r.key])
            m = pullout_metrics(d, th)
            m["run_folder"], m["sets"], m["wall_seconds"] = rel(runs_dir / r.key), r.sets, wall_seconds(d)
            run_seconds += m["wall_seconds"]
            po[th] = (d, m)
            if math.isnan(m["pulled_out_at_opening_mm"]):
                checks.append(f"pull-out θ = {th}°: the fibre is not pulled out by the end of the run")
    if po:
        draw(["pullout.png"], fig_pullout, po, fig_dir / "pullout.png")
        worst = max(po.values(), key=lambda dm: dm[1]["max_deviation_N_per_m"])[1]
        checks.append(f"pull-out: largest deviation from the analytic three-phase curve {worst['max_deviation_N_per_m']:.3g} N/m "
                      f"({worst['max_deviation_rel_F1cos']:.2%} of cos θ F1) at θ = {worst['theta_deg']}°, opening "
                      f"{worst['max_deviation_at_opening_mm']:.3g} mm (after the matrix crack is complete)")

    # tension and bending
    def gather(group, metrics_fn):
        res, per_key = {}, {}
        for vf, rs in group.items():
            lst = []
            for r in rs:
                if results[r.key] is None:
                    continue
                d = study.columns(results[r.key])
                m = metrics_fn(d)
                m["run_folder"], m["seed"], m["sets"] = rel(runs_dir / r.key), r.seed, r.sets
                lst.append((d, m))
                per_key[r.key] = m
            if lst:
                res[vf] = lst
        return res, per_key

    ten, ten_keys = gather(ten_runs, tension_metrics)
    ben, ben_keys = gather(ben_runs, bending_metrics)
    run_seconds += sum(m["wall_seconds"] for m in list(ten_keys.values()) + list(ben_keys.values()))
    for key, m in ten_keys.items():
        if m["unrelaxed_load_steps"]:
            checks.append(f"{key}: {m['unrelaxed_load_steps']} of {m['load_steps']} load steps not relaxed within max_relax_steps")
        if not m["broken_in_two"]:
            checks.append(f"{key}: stopped by '{m['stop_reason']}' (not broken in two) at strain {m['strain_end']:.4g}")
        if m["matrix_broken_near_grips"] > 0.5 * max(1, m["matrix_broken_end"]):
            checks.append(f"{key}: {m['matrix_broken_near_grips']} of {m['matrix_broken_end']} broken matrix bonds lie within "
                          f"{m['grip_band_mm']:g} mm (L_f/2) of a gripped end, where fewer fibres cross a section")
        if m["matrix_broken_at_modulus_rows"]:
            checks.append(f"{key}: {m['matrix_broken_at_modulus_rows']} matrix bonds broken within the modulus rows (ε ≤ {MODULUS_STRAIN:g})")
    for key, m in ben_keys.items():
        if m["min_wall2_fy_N_per_m"] < -1e-9:
            checks.append(f"{key}: wall2_fy negative at times (min {m['min_wall2_fy_N_per_m']:.3g} N/m): the pin pulled on the beam")
        if not math.isfinite(m["load_at_2x_peak_deflection_N_per_mm"]):
            checks.append(f"{key}: the run ended at deflection {m['deflection_end_mm']:.3g} mm, before twice the peak "
                          f"deflection {2 * m['deflection_at_peak_mm']:.3g} mm")
    warned = {}   # the runner's warnings (run.log), one line per kind of warning with the runs that gave it
    for key in list(ten_keys) + list(ben_keys) + [r.key for r in po_runs.values()]:
        try:
            for line in (runs_dir / key / "run.log").read_text().splitlines():
                if "warning:" in line:
                    w = line.split("warning:", 1)[1].strip()
                    mt = re.match(r"(integrator\.dt = \S+) gives omega_max dt = ([0-9.eE+-]+)(, beyond the stability limit| > 1)", w)
                    if mt:
                        kind = ("beyond the measured stability limit of velocity_verlet (omega_max dt > 2)" if "beyond" in mt.group(3)
                                else "resolves the fastest mode by fewer than 6 steps (1 < omega_max dt ≤ 2)")
                        warned.setdefault(f"{mt.group(1)} {kind}", []).append((key, float(mt.group(2))))
                    else:
                        warned.setdefault(w[:200], []).append((key, None))
        except OSError:
            pass
    for w, hits in warned.items():
        keys = [k for k, _ in hits]
        od = [v for _, v in hits if v is not None]
        checks.append(f"runner warning in {len(keys)} runs ({', '.join(keys[:4])}{', …' if len(keys) > 4 else ''}): {w}"
                      + (f"; omega_max dt {min(od):.3g}–{max(od):.3g}" if od else "")
                      + f"; {sum(results[k] is not None for k in keys)} of them completed")
    tagg = aggregate({vf: [m for _, m in lst] for vf, lst in ten.items()})
    bagg = aggregate({vf: [m for _, m in lst] for vf, lst in ben.items()})
    if ten:
        draw(["stress_strain.png"], fig_stress_strain, ten, tagg, fig_dir / "stress_strain.png")
    if ben:
        draw(["load_deflection.png"], fig_load_deflection, ben, bagg, fig_dir / "load_deflection.png")
    for group, name, title, endfmt in (
            (ten, "cracks_tension.png", "uniaxial tension: the bars at the end of their runs (seed 1)",
             lambda m: f"ε = {m['strain_end']:.4g}"),
            (ben, "cracks_bending.png", "three-point bending: the beams at the end of their runs (seed 1)",
             lambda m: f"deflection {m['deflection_end_mm']:.3g} mm")):
        st = {}
        for vf, lst in group.items():
            d, m = lst[0]
            try:
                s = crack_state(d)
                s["metrics"], s["end"] = m, endfmt(m)
                s["walls"] = d["run"].get("scene", {}).get("walls", []) or []
                s["wall_shift"] = {k: (float(d.get(f"wall{k}_ux", [0.0])[-1]), float(d.get(f"wall{k}_uy", [0.0])[-1]))
                                   for k in range(len(s["walls"]))}
                m["crack_frame"] = s["info"]
                if not s["info"]["mapping_checked"]:
                    checks.append(f"{m['run_folder']}: breaks.csv did not match the frame's broken bonds; "
                                  f"{s['info']['drawn_as_points']} later breaks drawn as points")
                st[vf] = s
            except Exception as e:  # noqa: BLE001
                checks.append(f"{m['run_folder']}: crack frame not read: {type(e).__name__}: {e}")
        if st:
            draw([name], fig_cracks, st, fig_dir / name, title)

    checks += paper_checks(tagg, bagg) + [f"failed: {f}" for f in failed]
    summ = {
        "mode": "quick" if args.quick else "default",
        "command": study.command_line(),
        "runs_dir": rel(runs_dir),
        "jobs": jobs,
        "wall_seconds": time.time() - t0,
        "tension_strain_step": args.strain_step,
        "seeds": seeds,
        "run_commands": {r.key: " ".join(r.command(rel(runner) if runner else "fracdem", rel(runs_dir / r.key))) for r in runs},
        "pullout": {str(th): m for th, (_, m) in po.items()},
        "tension": {f"{vf:g}": a for vf, a in tagg.items()},
        "tension_runs": ten_keys,
        "bending": {f"{vf:g}": a for vf, a in bagg.items()},
        "bending_runs": ben_keys,
        "checks": checks,
        "figures": report.figures,
        "states": states,
        "run_seconds_total": run_seconds,
        "history": history,
    }
    write_summary(fig_dir, summ)
    print(f"figures and summary in {rel(fig_dir)} ({time.time() - t0:.0f} s)")
    for s in checks:
        print("check:", s)
    return 0 if not failed else 1


if __name__ == "__main__":
    sys.exit(main())
