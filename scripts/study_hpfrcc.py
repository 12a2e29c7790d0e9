#!/usr/bin/python3
"""Study of the HPFRCC model: fibre pull-out, tension and bending (docs/models/hpfrcc.md, "The study").

Runs scenes/fiber_pullout.yaml at the inclinations 0, 30 and 60 degrees, and scenes/hpfrcc_tension.yaml and
hpfrcc_bending.yaml at v_f = 0.001, 0.2, 0.4 and 0.81 (seeds 1 and 2) on the Python module (fracdem.study),
then draws pullout.png, stress_strain.png, load_deflection.png, cracks_tension.png and cracks_bending.png
(after seed Figs. 17-22) and writes summary.json / summary.md with the checks against the seed's findings.

Run it from the repository: /usr/bin/python3 scripts/study_hpfrcc.py [--quick]. The runs go to
OUT/runs/<key>/ (OUT = build/study-hpfrcc; a completed run of the same scene is not run again), the figures
and summary to docs/models/hpfrcc/ (--quick: OUT/quick). --quick: a 30 x 10 tension bar to strain 0.01, the
bending runs to 0.02 s, seed 1 only, in their own folders (*_quick).
"""

import math
import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
sys.path.append(str(ROOT / "build/release/python"))  # the build tree's module, where fracdem is not installed
from fracdem import study  # noqa: E402
from fracdem.study import plt
from matplotlib.collections import LineCollection, PolyCollection
from matplotlib.lines import Line2D

PULLOUT, TENSION, BENDING = "scenes/fiber_pullout.yaml", "scenes/hpfrcc_tension.yaml", "scenes/hpfrcc_bending.yaml"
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
PULLED, RUPTURED = study.CAUSES["pullout"], study.CAUSES["fiber_rupture"]
DPI = 120
PO_COLS = [("peak_force_N_per_m", "peak F (N/m)"), ("analytic_peak_N_per_m", "analytic cos θ F1"),
           ("opening_at_peak_mm", "Δ at peak (mm)"), ("analytic_opening_at_peak_mm", "analytic w1/cos θ"),
           ("pulled_out_at_opening_mm", "pulled out at Δ (mm)"),
           ("analytic_pullout_opening_mm", "analytic L_e/cos θ"), ("max_deviation_N_per_m", "max dev. (N/m)"),
           ("max_deviation_rel_F1cos", "… / (cos θ F1)"), ("max_deviation_at_opening_mm", "at Δ (mm)"),
           ("crack_complete_at_opening_mm", "crack complete at Δ (mm)")]
TEN_COLS = [("initial_modulus_MPa", "E₀ (MPa)"), ("peak_stress_MPa", "peak σ (MPa)"),
            ("strain_at_peak", "ε at peak"), ("energy_density_kJ_m3", "∫σdε (kJ/m³)"), ("strain_end", "ε end"),
            ("cracks_end", "cracks end"), ("max_cracks", "cracks max"), ("crack_zone_width_mm_end", "crack zone (mm)"),
            ("matrix_broken_end", "broken matrix"), ("fibers", "fibres"), ("fibers_pulled_out_end", "pulled out"),
            ("stress_drops", "drops > 10 %"), ("matrix_broken_near_grips", "broken ≤ L_f/2 from grips"),
            ("unrelaxed_load_steps", "unrelaxed steps"), ("wall_seconds", "run s")]
BEN_COLS = [("initial_stiffness_N_per_mm_per_mm", "K₀ (N/mm per mm)"), ("peak_load_N_per_mm", "peak F (N/mm)"),
            ("deflection_at_peak_mm", "δ at peak (mm)"), ("load_at_2x_peak_deflection_N_per_mm", "F at 2δ_peak"),
            ("residual_ratio", "F(2δ)/F_peak"), ("load_end_N_per_mm", "F end (N/mm)"),
            ("deflection_end_mm", "δ end (mm)"), ("work_mJ_per_mm", "work (mJ/mm)"), ("load_drops", "drops > 10 %"),
            ("cracks_end", "cracks end"), ("crack_zone_width_mm_end", "crack zone (mm)"),
            ("matrix_broken_end", "broken matrix"), ("fibers", "fibres"), ("fibers_pulled_out_end", "pulled out"),
            ("wall_seconds", "run s")]
# the seed's findings: (part, metric whose mean over the realisations should grow with v_f (fall: False), finding)
TRENDS = [("tension", "initial_modulus_MPa", True, "stiffening (E₀ grows with v_f)"),
          ("tension", "peak_stress_MPa", True, "strengthening (peak stress grows with v_f)"),
          ("tension", "energy_density_kJ_m3", True, "additional energy dissipation (∫σdε grows with v_f)"),
          ("tension", "crack_zone_width_mm_end", True,
           "wider crack zones at high v_f (crack_zone_width grows with v_f)"),
          ("tension", "cracks_end", True, "more (parallel) cracks at high v_f (cracks at the end grow with v_f)"),
          ("tension", "strain_at_peak", False, "the failure strain decreases with v_f (strain at peak)"),
          ("tension", "stress_drops", True, "failure in several steps at high v_f (stress drops > 10 % of the peak)"),
          ("bending", "initial_stiffness_N_per_mm_per_mm", True, "stiffness increased by fibres (K₀ grows with v_f)"),
          ("bending", "peak_load_N_per_mm", True, "strength increases strongly (peak load grows with v_f)"),
          ("bending", "load_at_2x_peak_deflection_N_per_mm", True,
           "high v_f still takes strong loads past the peak (load at 2δ_peak grows with v_f)"),
          ("bending", "load_end_N_per_mm", True, "load carried at the end of the run grows with v_f"),
          ("bending", "work_mJ_per_mm", True, "additional dissipation (work of the pin grows with v_f)"),
          ("bending", "crack_zone_width_mm_end", True, "larger crack systems at high v_f (crack_zone_width grows)")]


# ---------------------------------------------------------------------------- runs

def pullout_run(theta, quick):
    """The pull-out run at one inclination, to 1.1 times the in-plane opening of full pull-out, L_e / cos theta."""
    t = max(PO_TIME, 1.1 * PO_L0 / (2.0 * math.cos(math.radians(theta)) ** 2) / PO_V)
    sets = [f"model.fibers[0].inclination={theta:g}"] + ([f"stop.max_time={t:.4g}"] if t > PO_TIME else [])
    return study.Run(f"pullout_theta{theta:g}" + ("_quick" if quick else ""), PULLOUT, sets, cost=1.0 + 20.0 * t)


def tension_run(vf, seed, quick, strain_step):
    """The tension run of one content and seed (quick: the small bar)."""
    sets = [f"model.fiber_volume_fraction={vf:g}", f"quasi_static.strain_step={strain_step:g}"]
    return study.Run(f"tension_vf{vf:g}_s{seed}" + ("_quick" if quick else ""), TENSION,
                     sets + (QUICK_TENSION if quick else []), seed=seed,
                     cost=(30.0 if quick else 300.0 * 2.5e-4 / strain_step) * (1.0 + vf))


def bending_run(vf, seed, quick):
    """The bending run of one content and seed (quick: to 0.02 s)."""
    sets = [f"model.fiber_volume_fraction={vf:g}"] + (QUICK_BENDING if quick else [])
    return study.Run(f"bending_vf{vf:g}_s{seed}" + ("_quick" if quick else ""), BENDING, sets, seed=seed,
                     cost=(30.0 if quick else 240.0) * (1.0 + 0.5 * vf))


# ---------------------------------------------------------------------- analysis

def trapz(y, x):
    """The trapezoidal integral of y over x (0 for fewer than two points)."""
    y, x = np.asarray(y, float), np.asarray(x, float)
    return float(np.sum(0.5 * (y[1:] + y[:-1]) * np.diff(x))) if len(x) > 1 else 0.0


def drops(sig, peak):
    """Drops between consecutive rows of more than DROP x peak: (count, their rows)."""
    k = np.nonzero(sig[:-1] - sig[1:] > DROP * peak)[0] + 1
    return int(len(k)), k


def common_end(d):
    """The fibres, broken matrix bonds and cracks at the end of a tension or bending run."""
    return {"stop_reason": d["run"].get("stop_reason", ""), "particles": d["run"].get("particles"),
            "steps": d["run"].get("steps"), "wall_seconds": study.wall_seconds(d["run"]),
            "fibers": int(d["fibers_intact"][0] + d["fibers_pulled_out"][0] + d["fibers_ruptured"][0]),
            "fibers_intact_end": int(d["fibers_intact"][-1]), "fibers_pulled_out_end": int(d["fibers_pulled_out"][-1]),
            "fibers_ruptured_end": int(d["fibers_ruptured"][-1]), "matrix_broken_end": int(d["matrix_broken"][-1]),
            "cracks_end": int(d["cracks"][-1]), "max_cracks": int(np.max(d["cracks"])),
            "crack_zone_width_mm_end": float(d["crack_zone_width"][-1] * 1e3)}


def tension_metrics(d, vf):
    """The numbers of one tension run at content vf: modulus, peak, energy, drops, breaks near the grips."""
    eps, sig = d["strain"], d["stress"]
    k = int(np.argmax(sig))
    peak = float(sig[k])
    j = np.nonzero((eps > 0) & (eps <= MODULUS_STRAIN * (1 + 1e-9)))[0]
    j = j if len(j) else np.nonzero(eps > 0)[0][:1]
    nd, kd = drops(sig, peak)
    # broken matrix bonds next to the grips (within half a fibre length of the bar's ends), from breaks.csv
    mod = d["run"].get("scene", {}).get("model", {})
    length = float(mod.get("nx", 60)) * float(mod.get("spacing", 1e-3))
    band = 0.5 * float(mod.get("fiber_length", 8e-3))
    xb = np.array([float(r["x"]) for r in study.rows(d["result"].breaks) if r["family"] == "matrix"])
    return {"v_f": vf, "load_steps": int(d["load_step"][-1]), "unrelaxed_load_steps": int(np.sum(d["relaxed"] == 0)),
            "initial_modulus_MPa": float(np.sum(sig[j] * eps[j]) / np.sum(eps[j] ** 2)) / 1e6 if len(j) else math.nan,
            "modulus_rows": int(len(j)),
            "matrix_broken_at_modulus_rows": int(d["matrix_broken"][j[-1]]) if len(j) else 0,
            "peak_stress_MPa": peak / 1e6, "strain_at_peak": float(eps[k]), "strain_end": float(eps[-1]),
            "stress_end_MPa": float(sig[-1] / 1e6), "energy_density_kJ_m3": trapz(sig, eps) / 1e3, "stress_drops": nd,
            "stress_drop_strains": [float(eps[i]) for i in kd],
            "broken_in_two": "broken in two" in d["run"].get("stop_reason", ""), **common_end(d),
            "matrix_broken_near_grips": int(np.sum((xb < band) | (xb > length - band))) if len(xb) else 0,
            "grip_band_mm": band * 1e3}


def bending_curve(d):
    """(deflection m, load N/m): the pin is wall 2; load = wall2_fy (the particles push it up), deflection -wall2_uy."""
    return -d["wall2_uy"], d["wall2_fy"]


def bending_metrics(d, vf):
    """The numbers of one bending run at content vf: stiffness, peak, residual load, work of the pin."""
    u, F = bending_curve(d)
    k = int(np.argmax(F))
    peak, up = float(F[k]), float(u[k])
    j = np.arange(0, max(int(np.argmax(F >= STIFF_SHARE * peak)), 1) + 1)  # to the first row at STIFF_SHARE x peak
    K = float(np.polyfit(u[j], F[j], 1)[0]) if len(j) >= 2 else math.nan
    res = float(np.interp(2 * up, u, F)) if 2 * up <= u[-1] else math.nan
    return {"v_f": vf, "initial_stiffness_N_per_mm_per_mm": K / 1e6, "stiffness_rows": int(len(j)),  # (N/mm)/mm
            "peak_load_N_per_mm": peak / 1e3, "deflection_at_peak_mm": up * 1e3,
            "load_at_2x_peak_deflection_N_per_mm": res / 1e3, "residual_ratio": res / peak if peak > 0 else math.nan,
            "deflection_end_mm": float(u[-1] * 1e3), "load_end_N_per_mm": float(F[-1] / 1e3),
            "work_mJ_per_mm": trapz(F, u), "min_wall2_fy_N_per_m": float(np.min(F)),   # J/m = mJ/mm
            "load_drops": drops(F, peak)[0], **common_end(d)}


def pullout_analytic(opening, theta):
    """In-plane force F(opening) = cos theta F'(opening cos theta) of the three-phase law (N/m), and its parameters."""
    c = math.cos(math.radians(theta))
    w = np.asarray(opening, float) * c
    kf, w1, Le = PO_EF * PO_HF / PO_L0, PO_EPS1 * PO_L0, PO_L0 / (2.0 * c)
    F1 = kf * w1
    F2 = PO_R * F1
    F = np.zeros_like(w)
    a, b, cc = w <= w1, (w > w1) & (w <= w1 + PO_DF), (w > w1 + PO_DF) & (w < Le)
    F[a] = kf * w[a]
    F[b] = F1 * (1 - (1 - PO_R) * (w[b] - w1) / PO_DF)
    s = (w[cc] * (Le - PO_DF) - w1 * Le) / (Le - PO_DF - w1)
    F[cc] = F2 * (1 - (s - PO_DF) / (Le - PO_DF))
    return c * F, {"F1": F1, "F2": F2, "w1": w1, "d_f": PO_DF, "L_e": Le, "k_f": kf}


def pullout_metrics(d, theta):
    """One pull-out run against the analytic curve, over the rows after the matrix crack is complete."""
    t, F, c = d["time"], d["load"], math.cos(math.radians(theta))
    op = PO_V * t
    Fa, par = pullout_analytic(op, theta)
    crack = np.nonzero(d["matrix_broken"] >= d["matrix_broken"][-1])[0]   # rows with the crack complete
    k0 = int(crack[0]) + 1 if len(crack) else 0   # the row of the break still holds the matrix bonds' force
    dev = np.abs(F[k0:] - Fa[k0:])
    i = int(np.argmax(dev)) + k0
    ko = np.nonzero(d["fibers_intact"] == 0)[0]
    return {"theta_deg": theta, "stop_reason": d["run"].get("stop_reason", ""), "max_time_s": float(t[-1]),
            "peak_force_N_per_m": float(F[k0:].max()), "analytic_peak_N_per_m": float(c * par["F1"]),
            "opening_at_peak_mm": float(op[k0 + int(np.argmax(F[k0:]))] * 1e3),
            "analytic_opening_at_peak_mm": float(par["w1"] / c * 1e3),
            "pulled_out_at_opening_mm": float(op[ko[0]] * 1e3) if len(ko) else math.nan,
            "analytic_pullout_opening_mm": float(par["L_e"] / c * 1e3), "max_deviation_N_per_m": float(dev.max()),
            "max_deviation_rel_F1cos": float(dev.max() / (c * par["F1"])),
            "max_deviation_at_opening_mm": float(op[i] * 1e3),
            "crack_complete_at_opening_mm": float(op[k0 - 1] * 1e3) if k0 else 0.0,
            "matrix_peak_N_per_m": float(F[:k0].max()) if k0 else 0.0,
            "gauge_vs_time_opening_max_diff_mm": float(np.max(np.abs(op - d["strain"] * PO_GAUGE)) * 1e3),
            "law": {k: float(v) for k, v in par.items()}, "wall_seconds": study.wall_seconds(d["run"])}


def run_checks(s, ten, ben):
    """The checks of the single tension and bending runs."""
    for key, m in ten.items():
        if not m["broken_in_two"]:
            s.check(f"{key}: stopped by '{m['stop_reason']}' (not broken in two) at strain {m['strain_end']:.4g}")
        if m["matrix_broken_near_grips"] > 0.5 * max(1, m["matrix_broken_end"]):
            s.check(f"{key}: {m['matrix_broken_near_grips']} of {m['matrix_broken_end']} broken matrix bonds lie "
                    f"within {m['grip_band_mm']:g} mm (L_f/2) of a gripped end, where fewer fibres cross a section")
        if m["matrix_broken_at_modulus_rows"]:
            s.check(f"{key}: {m['matrix_broken_at_modulus_rows']} matrix bonds broken within the modulus rows "
                    f"(ε ≤ {MODULUS_STRAIN:g})")
    for key, m in ben.items():
        if m["min_wall2_fy_N_per_m"] < -1e-9:
            s.check(f"{key}: wall2_fy negative at times (min {m['min_wall2_fy_N_per_m']:.3g} N/m): "
                    "the pin pulled on the beam")
        if not math.isfinite(m["load_at_2x_peak_deflection_N_per_mm"]):
            s.check(f"{key}: the run ended at deflection {m['deflection_end_mm']:.3g} mm, before twice the peak "
                    f"deflection {2 * m['deflection_at_peak_mm']:.3g} mm")


# ------------------------------------------------------------------------ figures

def fig_pullout(po, path):
    """pullout.png: (a) the in-plane force against the opening with the analytic curves, a zoom on phases A
    and B; (b) the same in fibre coordinates, F / cos theta against opening x cos theta: one curve."""
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(12.5, 5.0), gridspec_kw={"width_ratios": [1.3, 1]})
    ins = a1.inset_axes([0.42, 0.40, 0.55, 0.55])
    par0 = pullout_analytic(np.zeros(1), 0)[1]
    w1, F1, F2, df = par0["w1"] * 1e3, par0["F1"] / 1e3, par0["F2"] / 1e3, par0["d_f"] * 1e3
    for theta, (d, m) in po.items():
        col, op, c = INC_COLORS.get(theta, "k"), PO_V * d["time"], math.cos(math.radians(theta))
        x = np.linspace(0, op[-1], 8001)
        Fa, par = pullout_analytic(x, theta)
        for a in (a1, ins):
            a.plot(op * 1e3, d["load"] / 1e3, "-", lw=1.6, color=col,
                   label=f"θ = {theta:g}°: model, max deviation {m['max_deviation_N_per_m']:.2g} N/m")
            a.plot(x * 1e3, Fa / 1e3, "--", lw=0.8, color="k")
        a2.plot(op * c * 1e3, d["load"] / c / 1e3, "-", lw=1.6, color=col,
                label=f"θ = {theta:g}°: L_e = {par['L_e'] * 1e3:.3g} mm")
        a2.plot(x * c * 1e3, Fa / c / 1e3, "--", lw=0.8, color="k")
    a1.plot([], [], "--", lw=0.8, color="k", label="analytic (docs/physics.md)")
    a2.plot([], [], "--", lw=0.8, color="k", label="analytic")
    ins.set_title("zoom: phases A and B (shading for θ = 0°)", fontsize=8, loc="center")
    ins.tick_params(labelsize=7)
    for a in (ins, a2):
        a.axvspan(0, w1, color="tab:blue", alpha=0.07, lw=0)
        a.axvspan(w1, w1 + df, color="tab:orange", alpha=0.12, lw=0)
    for x, y, text in ((0.6 * w1, F1 * 1.03, "A"), (w1 + 0.5 * df, F1 * 1.03, "B"), (w1 + df + 0.05, F2 * 1.08, "C")):
        ins.text(x, y, text, ha="center", fontsize=9, weight="bold")
    a2.text(w1 + df + 0.3, F2 * 1.02, "C: friction, linear to 0 at L_e", fontsize=8.5, weight="bold")
    a1.text(0.02, 0.03, "A: debonding, elastic to F1 = E_f h_f ε1\nB: hook straightens, F1 → F2 = r F1 over d_f\n"
            "C: friction, linear to 0 at L_e = l0 / (2 cos θ)\ninclined: F = cos θ F'(Δ cos θ)",
            transform=a1.transAxes, fontsize=7.5, va="bottom", bbox=dict(fc="white", ec="0.8", lw=0.5))
    km = max(m["crack_complete_at_opening_mm"] for _, m in po.values())
    a1.set(xlabel="opening Δ (mm)", ylabel="fibre force F (N/mm per mm thickness)", title="(a) in-plane force "
           f"against the opening; the matrix cracks at Δ ≤ {km:.2g} mm (its force off scale)")
    a2.set(xlabel="opening along the fibre, Δ cos θ (mm)", ylabel="F / cos θ (N/mm per mm thickness)",
           title="(b) fibre coordinates: A and B coincide, C ends at L_e")
    for a in study.grid(a1, a2, ins):
        a.set(ylim=(0, F1 * (1.12 if a is ins else 1.15)), xlim=(0, 0.7 if a is ins else None))
    a1.legend(fontsize=7.5, loc="center right", bbox_to_anchor=(1.0, 0.25))
    a2.legend(loc="upper right")
    study.save(fig, path, DPI)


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


def fig_curves(groups, agg, curve, peak, unit, axes, path):
    """stress_strain.png, load_deflection.png: per v_f the realisations' curves (curve(columns): x, y) thin, their
    mean thick, labelled with the mean peak (the metric peak, in unit) ± half the range."""
    fig, ax = plt.subplots(figsize=(7.5, 4.8))
    for vf, runs in groups.items():
        col, curves = VF_COLORS.get(vf, "k"), [curve(d) for d, _ in runs]
        for x, y in curves:
            ax.plot(x, y, "-", lw=0.6, color=col, alpha=0.55)
        x, y = mean_curve(curves, [m.get("broken_in_two", False) for _, m in runs])
        p = agg[vf][peak]
        ax.plot(x, y, "-", lw=1.8, color=col,
                label=f"v_f = {vf:g}: peak {p['mean']:.3g} ± {p['pm']:.2g} {unit} ({len(runs)} realisations)")
    ax.set(xlim=(0, None), ylim=(0, None), **axes)
    study.grid(ax)
    ax.legend()
    study.save(fig, path, DPI)


def add_walls(ax, walls, shift, lo, hi):
    """The segment walls (supports and pin) as rectangles at their end positions; returns the widened limits."""
    for k, wl in enumerate(walls):
        if wl.get("type") != "segment" or not wl.get("thickness"):
            continue
        a, b = np.array(wl["a"], float) + shift[k], np.array(wl["b"], float) + shift[k]
        nrm = np.array([a[1] - b[1], b[0] - a[0]]) / np.hypot(*(b - a)) * 0.5 * wl["thickness"]
        q = np.array([a + nrm, b + nrm, b - nrm, a - nrm]) * 1e3
        ax.add_patch(plt.Polygon(q, closed=True, fc="0.35", ec="k", lw=0.5, zorder=6))
        lo, hi = np.minimum(lo, q.min(axis=0) - 0.5), np.maximum(hi, q.max(axis=0) + 0.5)
    return lo, hi


def fig_cracks(states, title, path):
    """cracks_tension.png, cracks_bending.png: one specimen per v_f at the end of its run: polygons as light
    outlines, broken matrix bonds thick red, intact fibres thin blue, pulled-out fibres grey."""
    xs = np.concatenate([c["pts"][:, 0] for c in states.values()]) * 1e3
    w = float(xs.max() - xs.min()) + 4
    h = max(float(np.ptp(c["pts"][:, 1])) * 1e3 for c in states.values()) + 4
    fig, axs = plt.subplots(len(states), 1, figsize=(10.0, len(states) * (10.0 * h / w + 0.55) + 0.5), squeeze=False)
    for ax, (vf, c) in zip(axs[:, 0], states.items()):
        P, cause, m = c["pts"] * 1e3, c["cause"], c["metrics"]
        ax.add_collection(PolyCollection([p * 1e3 for p in c["polys"]], facecolors="none", edgecolors="0.72",
                                         linewidths=0.3, zorder=1))
        segs = np.stack([P[c["conn"][:, 0]], P[c["conn"][:, 1]]], axis=1)
        fib = c["types"] == (c["families"].index("fiber") if "fiber" in c["families"] else -1)
        for sel, color, lw, z in ((fib & (cause == PULLED), "0.55", 0.7, 2), (fib & (cause == 0), "tab:blue", 0.6, 3),
                                  (fib & (cause == RUPTURED), "tab:purple", 0.9, 3),
                                  (~fib & (cause != 0), "tab:red", 2.0, 4)):
            ax.add_collection(LineCollection(segs[sel], colors=color, linewidths=lw, zorder=z))
        for x, y, fam, _ in c["markers"]:
            if fam != "fiber":
                ax.plot(x * 1e3, y * 1e3, "o", ms=2.5, color="tab:red", zorder=5)
        lo, hi = add_walls(ax, c["walls"], c["wall_shift"], P.min(axis=0) - 2, P.max(axis=0) + 2)
        ax.set(xlim=(lo[0], hi[0]), ylim=(lo[1], hi[1]), aspect="equal", ylabel="y (mm)")
        ax.set_title(f"v_f = {vf:g}: {c['end']}, {m['matrix_broken_end']} broken matrix bonds, "
                     f"{m['cracks_end']} cracks, crack zone {m['crack_zone_width_mm_end']:.3g} mm; fibres: "
                     f"{m['fibers_intact_end']} intact, {m['fibers_pulled_out_end']} pulled out", fontsize=8.5,
                     loc="center")
    axs[-1, 0].set_xlabel("x (mm)")
    hnd = [Line2D([], [], color=col, lw=lw, label=lab) for col, lw, lab in
           (("0.72", 0.8, "polygons"), ("tab:red", 2.0, "broken matrix bond"), ("tab:blue", 0.8, "intact fibre"),
            ("0.55", 0.8, "pulled-out fibre"))]
    fig.legend(handles=hnd, loc="lower center", ncol=4, fontsize=9, frameon=False)
    fig.suptitle(title, fontsize=10)
    study.save(fig, path, DPI, rect=(0, 0.35 / fig.get_figheight(), 1, 1 - 0.25 / fig.get_figheight()), colors=128)


def crack_states(s, group, end):
    """The crack states of the first realisation per v_f (study.crack_state with the polygons and walls)."""
    states = {}
    for vf, dms in group.items():
        d, m = dms[0]
        try:
            c = study.crack_state(d["result"], ROOT)
            pf = d["result"].frame(-1, "polygons")
        except Exception as e:  # noqa: BLE001
            s.check(f"{m['run_folder']}: crack frame not read: {type(e).__name__}: {e}")
            continue
        walls = d["run"].get("scene", {}).get("walls", []) or []
        c.update(polys=[pf.points[k, :2] for k in pf.polys], metrics=m, end=end(m), walls=walls,
                 wall_shift=[(float(d.get(f"wall{k}_ux", [0.0])[-1]), float(d.get(f"wall{k}_uy", [0.0])[-1]))
                             for k in range(len(walls))])
        c["info"]["polygons_frame_step"] = study.frame_step(pf.file)
        m["crack_frame"], states[vf] = c["info"], c
        if not c["info"]["mapping_checked"]:
            s.check(f"{m['run_folder']}: breaks.csv did not match the frame's broken bonds; "
                    f"{c['info']['drawn_as_points']} later breaks drawn as points")
    return states


def analyse(s, group, metrics):
    """The completed runs of a group {x: [Run]}: ({x: [(columns, metrics)]}, {key: metrics}); metrics(columns, x)."""
    by_x, by_key = {}, {}
    for x, rs in group.items():
        for r in rs:
            dm = s.analyse(r, metrics, x)
            if dm is not None:
                by_x.setdefault(x, []).append(dm)
                by_key[r.key] = dm[1]
    return by_x, by_key


# ------------------------------------------------------------------------ summary

def markdown(summ):
    """The study's sections of summary.md: tables of the pull-out runs, of tension and bending per v_f, of the runs."""
    law, pm = next(iter(summ["pullout"].values()), {}).get("law"), lambda v: study.fmt_stats(v, 3, "pm")
    L = [f"Pull-out law: F1 = E_f h_f ε1 = {law['F1']:.4g} N/m, w1 = ε1 l0 = {law['w1'] * 1e3:.4g} mm, F2 = "
         f"{law['F2']:.4g} N/m, d_f = {law['d_f'] * 1e3:.4g} mm, l0 = {PO_L0 * 1e3:g} mm, L_e = l0/(2 cos θ); "
         "opening = 0.1 m/s × time; the deviation taken after the matrix crack is complete.", ""] if law else []
    L += study.metric_table("θ (°)", summ["pullout"].items(), PO_COLS, title="Single-fibre pull-out")
    L += study.metric_table("v_f", summ["tension"].items(), TEN_COLS, pm, title="Uniaxial tension (per v_f)")
    L += study.metric_table("run", summ["tension_runs"].items(), TEN_COLS[:8], title="Uniaxial tension (per run)",
                            last=("stop", lambda m: m["stop_reason"]))
    return L + study.metric_table("v_f", summ["bending"].items(), BEN_COLS, pm, title="Three-point bending (per v_f)")


def main():
    """The command line: runs, figures, summary; exit status 1 if a run failed."""
    ap = study.parser(__doc__, "build/study-hpfrcc", "30 x 10 tension bar to strain 0.01, bending to 0.02 s, seed 1")
    ap.add_argument("--strain-step", type=float, default=STRAIN_STEP,
                    help=f"quasi_static.strain_step of the tension runs (default {STRAIN_STEP:g}; the scene's 2.5e-4)")
    ap.add_argument("--skip", default="", help="comma-separated parts not to run: pullout, tension, bending "
                                               "(completed runs in OUT are still analysed and drawn)")
    args = ap.parse_args()
    s = study.Study(args, ROOT, "docs/models/hpfrcc")
    skip, seeds = {k.strip() for k in args.skip.split(",")}, SEEDS[:1] if args.quick else SEEDS
    parts = {"pullout": {th: [pullout_run(th, args.quick)] for th in INCLINATIONS},
             "tension": {vf: [tension_run(vf, n, args.quick, args.strain_step) for n in seeds] for vf in VFS},
             "bending": {vf: [bending_run(vf, n, args.quick) for n in seeds] for vf in VFS}}
    s.run([r for part, group in parts.items() if part not in skip for rs in group.values() for r in rs])

    po = {th: dms[0] for th, dms in analyse(s, parts["pullout"], pullout_metrics)[0].items()}
    for th, (_, m) in po.items():
        if math.isnan(m["pulled_out_at_opening_mm"]):
            s.check(f"pull-out θ = {th}°: the fibre is not pulled out by the end of the run")
    if po:
        s.draw("pullout.png", fig_pullout, po)
        w = max((m for _, m in po.values()), key=lambda m: m["max_deviation_N_per_m"])
        s.check(f"pull-out: largest deviation from the analytic three-phase curve {w['max_deviation_N_per_m']:.3g} N/m "
                f"({w['max_deviation_rel_F1cos']:.2%} of cos θ F1) at θ = {w['theta_deg']}°, opening "
                f"{w['max_deviation_at_opening_mm']:.3g} mm (after the matrix crack is complete)")
    (ten, ten_runs), (ben, ben_runs) = analyse(s, parts["tension"], tension_metrics), analyse(s, parts["bending"],
                                                                                           bending_metrics)
    run_checks(s, ten_runs, ben_runs)
    agg = {part: {vf: study.aggregate([m for _, m in dms]) for vf, dms in res.items()}
           for part, res in (("tension", ten), ("bending", ben))}
    if ten:
        s.draw("stress_strain.png", fig_curves, ten, agg["tension"], lambda d: (d["strain"], d["stress"] / 1e6),
               "peak_stress_MPa", "MPa", {"xlabel": "strain ε", "ylabel": "stress σ (MPa)", "title": "uniaxial "
                                          "tension, 60 × 20 mm bar (scenes/hpfrcc_tension.yaml): mean thick, "
                                          "realisations thin"})
    if ben:
        s.draw("load_deflection.png", fig_curves, ben, agg["bending"],
               lambda d: (-d["wall2_uy"] * 1e3, d["wall2_fy"] / 1e3), "peak_load_N_per_mm", "N/mm",
               {"xlabel": "pin deflection (mm)", "ylabel": "pin load (N/mm per mm thickness)", "title": "notched "
                "beam in three-point bending (scenes/hpfrcc_bending.yaml): mean thick, realisations thin"})
    for name, res, what, end in (
            ("tension", ten, "uniaxial tension: the bars", lambda m: f"ε = {m['strain_end']:.4g}"),
            ("bending", ben, "three-point bending: the beams", lambda m: f"deflection {m['deflection_end_mm']:.3g} mm"),
    ):
        states = crack_states(s, res, end)
        if states:
            s.draw(f"cracks_{name}.png", fig_cracks, states, f"{what} at the end of their runs (seed 1)")
    for part, key, up, finding in TRENDS:
        if agg[part]:
            s.check(study.trend(f"{part}, {finding}", list(agg[part]), [a[key]["mean"] for a in agg[part].values()],
                                increasing=up))
    summ = {"tension_strain_step": args.strain_step, "seeds": seeds,
            "pullout": {str(th): m for th, (_, m) in po.items()},
            "tension": {f"{vf:g}": a for vf, a in agg["tension"].items()}, "tension_runs": ten_runs,
            "bending": {f"{vf:g}": a for vf, a in agg["bending"].items()}, "bending_runs": ben_runs}
    note = (f"Tension strain step: {args.strain_step:g} (the scene's: 2.5e-4). Realisations: --seed "
            f"{', '.join(map(str, seeds))}; ± is half the range over them.")
    return s.finish("HPFRCC study", summ, markdown(summ), note)


if __name__ == "__main__":
    sys.exit(main())
