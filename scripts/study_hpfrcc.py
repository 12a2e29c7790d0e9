#!/usr/bin/python3
"""Study of the HPFRCC model: fibre pull-out, tension and bending at four fibre contents (Wittel et al. Figs. 17-22).

docs/models/hpfrcc.md, "The study", says what it runs and draws. Run it from the repository:
/usr/bin/python3 scripts/study_hpfrcc.py [--quick]: the runs in OUT/runs/<key>/, the figures, summary.json and
summary.md (with the checks against Wittel et al.'s findings) in docs/models/hpfrcc/ (--quick: in OUT/quick).
"""

import math
import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
sys.path.append(str(ROOT / "build/release/python"))  # the build tree's module, where fracdem is not installed
from fracdem import study  # noqa: E402
from fracdem.study import plt
from matplotlib.collections import PolyCollection

PULLOUT, TENSION, BENDING = "scenes/fiber_pullout.yaml", "scenes/hpfrcc_tension.yaml", "scenes/hpfrcc_bending.yaml"
INCLINATIONS, VFS, SEEDS = [0, 30, 60], [0.001, 0.2, 0.4, 0.81], [1, 2]   # VFS: Wittel et al.'s Fig. 19/21 contents
STRAIN_STEP = 5.0e-4                   # the study's tension strain step (the scene: 2.5e-4)
# The quick bar is 30 mm long: its right grip moves in with it (the scene's starts at 56 mm).
QUICK_TENSION = ["model.nx=30", "model.ny=10", "loading[1].group.x_above=26.0e-3", "quasi_static.max_strain=0.01"]
QUICK_BENDING = ["stop.max_time=0.02"]
# scenes/fiber_pullout.yaml (fibre from x = 8.5 to 16.5 mm, the halves split at 12 mm, pulled at 0.1 m/s)
PO_V, PO_L0, PO_TIME = 0.1, 8.0e-3, 0.05   # m/s, fibre length l0, the scene's stop.max_time
PO_EF, PO_HF, PO_EPS1, PO_R, PO_DF = 2.1e8, 1.0e-4, 0.02, 0.5, 0.1e-3   # E_f, h_f, d1/L_c, F2/F1, d_f = 0.1 L_c
# the initial modulus from the rows up to MODULUS_STRAIN; stress drops counted: more than DROP times the peak;
# the bending stiffness from the rows up to STIFF_SHARE times the peak load
MODULUS_STRAIN, DROP, STIFF_SHARE = 1.0e-3, 0.10, 0.4
VF_COLORS = {0.001: "tab:gray", 0.2: "tab:blue", 0.4: "tab:green", 0.81: "tab:red"}
INC_COLORS = {0: "tab:blue", 30: "tab:orange", 60: "tab:green"}
PULLED, RUPTURED = study.CAUSES["pullout"], study.CAUSES["fiber_rupture"]
DPI = 120
PO_COLS = [("peak_force_N_per_m", "peak F (N/m)"), ("analytic_peak_N_per_m", "analytic cos θ F1"),
           ("opening_at_peak_mm", "Δ at peak (mm)"), ("analytic_opening_at_peak_mm", "analytic w1/cos θ"),
           ("pulled_out_at_opening_mm", "pulled out at Δ (mm)"), ("analytic_pullout_opening_mm", "analytic L_e/cos θ"),
           ("max_deviation_N_per_m", "max dev. (N/m)"), ("max_deviation_rel_F1cos", "… / (cos θ F1)"),
           ("max_deviation_at_opening_mm", "at Δ (mm)"), ("crack_complete_at_opening_mm", "crack complete at Δ (mm)")]
# the summary's columns per v_f, and Wittel et al.'s findings: {metric: (finding, whether its mean grows with v_f)}
COLS = {"tension": [("initial_modulus_MPa", "E₀ (MPa)"), ("peak_stress_MPa", "peak σ (MPa)"),
                    ("strain_at_peak", "ε at peak"), ("energy_density_kJ_m3", "∫σdε (kJ/m³)"),
                    ("cracks_end", "cracks end"), ("crack_zone_width_mm_end", "crack zone (mm)"), ("fibers", "fibres"),
                    ("fibers_pulled_out_end", "pulled out"), ("stress_drops", "drops > 10 %"),
                    ("matrix_broken_end", "broken matrix"), ("matrix_broken_near_grips", "broken ≤ L_f/2 from grips")],
        "bending": [("initial_stiffness_N_per_mm_per_mm", "K₀ (N/mm per mm)"), ("peak_load_N_per_mm", "peak F (N/mm)"),
                    ("deflection_at_peak_mm", "δ at peak (mm)"), ("load_at_2x_peak_deflection_N_per_mm", "F at 2δ"),
                    ("residual_ratio", "F(2δ)/F_peak"), ("load_end_N_per_mm", "F end (N/mm)"),
                    ("work_mJ_per_mm", "work (mJ/mm)"), ("cracks_end", "cracks end"),
                    ("crack_zone_width_mm_end", "crack zone (mm)")]}
TRENDS = {"tension": {"initial_modulus_MPa": ("stiffening", True), "peak_stress_MPa": ("strengthening", True),
                      "energy_density_kJ_m3": ("additional energy dissipation", True),
                      "crack_zone_width_mm_end": ("wider crack zones at high v_f", True),
                      "cracks_end": ("more (parallel) cracks at high v_f", True),
                      "strain_at_peak": ("the failure strain decreases with v_f", False),
                      "stress_drops": ("failure in several steps at high v_f, drops > 10 % of the peak", True)},
          "bending": {"initial_stiffness_N_per_mm_per_mm": ("stiffness increased by fibres", True),
                      "peak_load_N_per_mm": ("strength increases strongly", True),
                      "load_at_2x_peak_deflection_N_per_mm": ("high v_f still takes strong loads past the peak", True),
                      "load_end_N_per_mm": ("load carried at the end of the run", True),
                      "work_mJ_per_mm": ("additional dissipation by the pin's work", True),
                      "crack_zone_width_mm_end": ("larger crack systems at high v_f", True)}}


def plan(quick, strain_step, seeds):
    """The runs: {"pullout": {theta: [Run]}, "tension": {v_f: [Run per seed]}, "bending": {v_f: [Run per seed]}}; the
    pull-out runs to 1.1 times the in-plane opening of full pull-out, L_e / cos theta; cost: rough core-seconds."""
    q, parts = "_quick" if quick else "", {"pullout": {}, "tension": {}, "bending": {}}
    for th in INCLINATIONS:
        t = max(PO_TIME, 1.1 * PO_L0 / (2.0 * math.cos(math.radians(th)) ** 2) / PO_V)
        parts["pullout"][th] = [study.Run(f"pullout_theta{th:g}{q}", PULLOUT, [f"model.fibers[0].inclination={th:g}"]
                                          + ([f"stop.max_time={t:.4g}"] if t > PO_TIME else []), cost=1.0 + 20.0 * t)]
    for vf in VFS:
        sets = [f"model.fiber_volume_fraction={vf:g}"]
        parts["tension"][vf] = [study.Run(f"tension_vf{vf:g}_s{n}{q}", TENSION, sets + [
            f"quasi_static.strain_step={strain_step:g}"] + (QUICK_TENSION if quick else []), seed=n,
            cost=(30.0 if quick else 300.0 * 2.5e-4 / strain_step) * (1.0 + vf)) for n in seeds]
        parts["bending"][vf] = [study.Run(f"bending_vf{vf:g}_s{n}{q}", BENDING, sets + (QUICK_BENDING if quick else []),
                                          seed=n, cost=(30.0 if quick else 240.0) * (1.0 + 0.5 * vf)) for n in seeds]
    return parts


def end_state(d):
    """The stop, fibres, broken matrix bonds and cracks at the end of a tension or bending run."""
    return {"stop_reason": d["run"].get("stop_reason", ""), "wall_seconds": study.wall_seconds(d["run"]),
            "fibers": int(d["fibers_intact"][0] + d["fibers_pulled_out"][0] + d["fibers_ruptured"][0]),
            "fibers_intact_end": int(d["fibers_intact"][-1]), "fibers_pulled_out_end": int(d["fibers_pulled_out"][-1]),
            "matrix_broken_end": int(d["matrix_broken"][-1]), "cracks_end": int(d["cracks"][-1]),
            "crack_zone_width_mm_end": float(d["crack_zone_width"][-1] * 1e3)}


def tension_metrics(d, vf):
    """The numbers of one tension run at content vf: modulus, peak, energy, drops, breaks near the grips."""
    eps, sig = d["strain"], d["stress"]
    k = int(np.argmax(sig))
    j = np.nonzero((eps > 0) & (eps <= MODULUS_STRAIN * (1 + 1e-9)))[0]
    j = j if len(j) else np.nonzero(eps > 0)[0][:1]
    # broken matrix bonds next to the grips (within half a fibre length of the bar's ends), from breaks.csv
    mod = d["run"].get("scene", {}).get("model", {})
    length = float(mod.get("nx", 60)) * float(mod.get("spacing", 1e-3))
    band = 0.5 * float(mod.get("fiber_length", 8e-3))
    xb = np.array([float(r["x"]) for r in study.rows(d["result"].breaks) if r["family"] == "matrix"])
    return {"v_f": vf, **end_state(d), "broken_in_two": "broken in two" in d["run"].get("stop_reason", ""),
            "initial_modulus_MPa": float(np.sum(sig[j] * eps[j]) / np.sum(eps[j] ** 2)) / 1e6 if len(j) else math.nan,
            "matrix_broken_at_modulus_rows": int(d["matrix_broken"][j[-1]]) if len(j) else 0,
            "peak_stress_MPa": float(sig[k]) / 1e6, "strain_at_peak": float(eps[k]), "strain_end": float(eps[-1]),
            "energy_density_kJ_m3": np.trapz(sig, eps) / 1e3,
            "stress_drops": int(np.sum(sig[:-1] - sig[1:] > DROP * sig[k])),
            "matrix_broken_near_grips": int(np.sum((xb < band) | (xb > length - band))), "grip_band_mm": band * 1e3}


def bending_metrics(d, vf):
    """The numbers of one bending run at content vf: stiffness, peak, residual load, work of the pin (wall 2: its load
    wall2_fy, the particles push it up, against the deflection -wall2_uy)."""
    u, F = -d["wall2_uy"], d["wall2_fy"]
    k = int(np.argmax(F))
    peak, up = float(F[k]), float(u[k])
    j = np.arange(0, max(int(np.argmax(F >= STIFF_SHARE * peak)), 1) + 1)  # to the first row at STIFF_SHARE x peak
    res = float(np.interp(2 * up, u, F)) if 2 * up <= u[-1] else math.nan
    return {"v_f": vf, **end_state(d), "initial_stiffness_N_per_mm_per_mm": float(np.polyfit(u[j], F[j], 1)[0]) / 1e6,
            "peak_load_N_per_mm": peak / 1e3, "deflection_at_peak_mm": up * 1e3,
            "load_at_2x_peak_deflection_N_per_mm": res / 1e3, "residual_ratio": res / peak if peak > 0 else math.nan,
            "deflection_end_mm": float(u[-1] * 1e3), "load_end_N_per_mm": float(F[-1] / 1e3),
            "work_mJ_per_mm": np.trapz(F, u), "min_wall2_fy_N_per_m": float(np.min(F))}   # J/m = mJ/mm


def pullout_analytic(opening, theta):
    """In-plane force F(opening) = cos theta F'(opening cos theta) of the three-phase law (N/m), and its parameters."""
    c = math.cos(math.radians(theta))
    w = np.asarray(opening, float) * c
    kf, w1, Le = PO_EF * PO_HF / PO_L0, PO_EPS1 * PO_L0, PO_L0 / (2.0 * c)
    F1 = kf * w1
    F2, F = PO_R * F1, np.zeros_like(w)
    a, b, cc = w <= w1, (w > w1) & (w <= w1 + PO_DF), (w > w1 + PO_DF) & (w < Le)
    F[a] = kf * w[a]
    F[b] = F1 * (1 - (1 - PO_R) * (w[b] - w1) / PO_DF)
    s = (w[cc] * (Le - PO_DF) - w1 * Le) / (Le - PO_DF - w1)
    F[cc] = F2 * (1 - (s - PO_DF) / (Le - PO_DF))
    return c * F, {"F1": F1, "F2": F2, "w1": w1, "d_f": PO_DF, "L_e": Le, "k_f": kf}


def pullout_metrics(d, theta):
    """One pull-out run against the analytic curve, over the rows after the matrix crack is complete."""
    F, c, op = d["load"], math.cos(math.radians(theta)), PO_V * d["time"]
    Fa, par = pullout_analytic(op, theta)
    crack = np.nonzero(d["matrix_broken"] >= d["matrix_broken"][-1])[0]   # rows with the crack complete
    k0 = int(crack[0]) + 1 if len(crack) else 0   # the row of the break still holds the matrix bonds' force
    dev = np.abs(F[k0:] - Fa[k0:])
    ko = np.nonzero(d["fibers_intact"] == 0)[0]
    return {"theta_deg": theta, "stop_reason": d["run"].get("stop_reason", ""),
            "peak_force_N_per_m": float(F[k0:].max()), "analytic_peak_N_per_m": float(c * par["F1"]),
            "opening_at_peak_mm": float(op[k0 + int(np.argmax(F[k0:]))] * 1e3),
            "analytic_opening_at_peak_mm": float(par["w1"] / c * 1e3),
            "pulled_out_at_opening_mm": float(op[ko[0]] * 1e3) if len(ko) else math.nan,
            "analytic_pullout_opening_mm": float(par["L_e"] / c * 1e3), "max_deviation_N_per_m": float(dev.max()),
            "max_deviation_rel_F1cos": float(dev.max() / (c * par["F1"])),
            "max_deviation_at_opening_mm": float(op[int(np.argmax(dev)) + k0] * 1e3),
            "crack_complete_at_opening_mm": float(op[k0 - 1] * 1e3) if k0 else 0.0,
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


def fig_pullout(po, path):
    """pullout.png: (a) the in-plane force against the opening with the analytic curves, a zoom on phases A
    and B; (b) the same in fibre coordinates, F / cos theta against opening x cos theta: one curve."""
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(12.5, 5.0), gridspec_kw={"width_ratios": [1.3, 1]})
    ins = a1.inset_axes([0.42, 0.40, 0.55, 0.55])
    par0 = pullout_analytic(np.zeros(1), 0)[1]
    w1, F1, F2, df = par0["w1"] * 1e3, par0["F1"] / 1e3, par0["F2"] / 1e3, par0["d_f"] * 1e3
    for theta, (d, m) in po.items():
        op, c = PO_V * d["time"], math.cos(math.radians(theta))
        x = np.linspace(0, op[-1], 8001)
        Fa, par = pullout_analytic(x, theta)
        for a, k, label in ((a1, 1, f"model, max deviation {m['max_deviation_N_per_m']:.2g} N/m"), (ins, 1, None),
                            (a2, c, f"L_e = {par['L_e'] * 1e3:.3g} mm")):
            a.plot(op * k * 1e3, d["load"] / k / 1e3, "-", lw=1.6, color=INC_COLORS.get(theta, "k"),
                   label=label and f"θ = {theta:g}°: {label}")
            a.plot(x * k * 1e3, Fa / k / 1e3, "--", lw=0.8, color="k")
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
    study.style(a1, "center right", 7.5, xlabel="opening Δ (mm)", ylabel="fibre force F (N/mm per mm thickness)",
                title="(a) in-plane force against the opening; the matrix cracks at Δ ≤ "
                f"{max(m['crack_complete_at_opening_mm'] for _, m in po.values()):.2g} mm (its force off scale)",
                xlim=(0, None), ylim=(0, F1 * 1.15))
    study.style(a2, "upper right", xlabel="opening along the fibre, Δ cos θ (mm)", xlim=(0, None),
                ylim=(0, F1 * 1.15), ylabel="F / cos θ (N/mm per mm thickness)",
                title="(b) fibre coordinates: A and B coincide, C ends at L_e")
    study.style(ins, None, ylim=(0, F1 * 1.12), xlim=(0, 0.7))
    a1.get_legend().set_bbox_to_anchor((1.0, 0.25))
    study.save(fig, path, DPI)


def mean_curve(curves, broken):
    """Mean of (x, y) curves on a common x grid; a curve that ended broken in two counts as 0 after
    its end, one that ended otherwise is left out after its end."""
    xs = np.unique(np.concatenate([c[0] for c in curves]))
    ys = [np.where(xs > x[-1], 0.0 if b else np.nan, np.interp(xs, x, y)) for (x, y), b in zip(curves, broken)]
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
        p = agg[f"{vf:g}"][peak]
        ax.plot(x, y, "-", lw=1.8, color=col,
                label=f"v_f = {vf:g}: peak {p['mean']:.3g} ± {p['pm']:.2g} {unit} ({len(runs)} realisations)")
    study.style(ax, xlim=(0, None), ylim=(0, None), **axes)
    study.save(fig, path, DPI)


def add_walls(ax, d, lo, hi):
    """The segment walls (supports and pin) of a run (its columns d) as rectangles at their positions at the end of
    the run; returns the limits lo, hi widened to them."""
    for k, wl in enumerate(d["run"].get("scene", {}).get("walls", []) or []):
        if wl.get("type") != "segment" or not wl.get("thickness"):
            continue
        shift = (float(d.get(f"wall{k}_ux", [0.0])[-1]), float(d.get(f"wall{k}_uy", [0.0])[-1]))
        a, b = np.array(wl["a"], float) + shift, np.array(wl["b"], float) + shift
        nrm = np.array([a[1] - b[1], b[0] - a[0]]) / np.hypot(*(b - a)) * 0.5 * wl["thickness"]
        q = np.array([a + nrm, b + nrm, b - nrm, a - nrm]) * 1e3
        ax.add_patch(plt.Polygon(q, closed=True, fc="0.35", ec="k", lw=0.5, zorder=6))
        lo, hi = np.minimum(lo, q.min(axis=0) - 0.5), np.maximum(hi, q.max(axis=0) + 0.5)
    return lo, hi


def fig_cracks(states, title, path):
    """cracks_tension.png, cracks_bending.png: one specimen per v_f at the end of its run: polygons as light
    outlines, broken matrix bonds thick red, intact fibres thin blue, pulled-out fibres grey."""
    w = float(np.ptp(np.concatenate([c["pts"][:, 0] for c in states.values()]) * 1e3)) + 4   # mm, and 2 mm on each side
    h = max(float(np.ptp(c["pts"][:, 1])) * 1e3 for c in states.values()) + 4
    fig, axs = plt.subplots(len(states), 1, figsize=(10.0, len(states) * (10.0 * h / w + 0.55) + 0.5), squeeze=False)
    for ax, (vf, c) in zip(axs[:, 0], states.items()):
        cause, m, d = c["cause"], c["metrics"], c["columns"]
        pf = d["result"].frame(-1, "polygons")
        ax.add_collection(PolyCollection([pf.points[k, :2] * 1e3 for k in pf.polys], facecolors="none",
                                         edgecolors="0.72", linewidths=0.3, zorder=1))
        fib = c["types"] == (c["families"].index("fiber") if "fiber" in c["families"] else -1)
        layers = [(fib & (cause == PULLED), "0.55", 0.7, 2), (fib & (cause == 0), "tab:blue", 0.6, 3),
                  (fib & (cause == RUPTURED), "tab:purple", 0.9, 3), (~fib & (cause != 0), "tab:red", 2.0, 4)]
        P = study.crack_panel(ax, c, layers, lambda family, _: family != "fiber" and "tab:red")
        lo, hi = add_walls(ax, d, P.min(axis=0) - 2, P.max(axis=0) + 2)
        ax.set(xlim=(lo[0], hi[0]), ylim=(lo[1], hi[1]), ylabel="y (mm)")
        end = f"ε = {m['strain_end']:.4g}" if "strain_end" in m else f"deflection {m['deflection_end_mm']:.3g} mm"
        ax.set_title(f"v_f = {vf:g}: {end}, {m['matrix_broken_end']} broken matrix bonds, "
                     f"{m['cracks_end']} cracks, crack zone {m['crack_zone_width_mm_end']:.3g} mm; fibres: "
                     f"{m['fibers_intact_end']} intact, {m['fibers_pulled_out_end']} pulled out", fontsize=8.5,
                     loc="center")
    axs[-1, 0].set_xlabel("x (mm)")
    hnd = [plt.Line2D([], [], color=col, lw=lw, label=lab) for col, lw, lab in
           (("0.72", 0.8, "polygons"), ("tab:red", 2.0, "broken matrix bond"), ("tab:blue", 0.8, "intact fibre"),
            ("0.55", 0.8, "pulled-out fibre"))]
    fig.legend(handles=hnd, loc="lower center", ncol=4, fontsize=9, frameon=False)
    fig.suptitle(title, fontsize=10)
    study.save(fig, path, DPI, rect=(0, 0.35 / fig.get_figheight(), 1, 1 - 0.25 / fig.get_figheight()), colors=128)


def main():
    """The command line: runs, figures, summary; exit status 1 if a run failed."""
    ap = study.parser(__doc__, "build/study-hpfrcc", "30 x 10 tension bar to strain 0.01, bending to 0.02 s, seed 1")
    ap.add_argument("--strain-step", type=float, default=STRAIN_STEP,
                    help=f"quasi_static.strain_step of the tension runs (default {STRAIN_STEP:g}; the scene's 2.5e-4)")
    args = ap.parse_args()
    s, seeds = study.Study(args, ROOT, "docs/models/hpfrcc"), SEEDS[:1] if args.quick else SEEDS
    parts = plan(args.quick, args.strain_step, seeds)
    s.run([r for group in parts.values() for rs in group.values() for r in rs])
    po = {th: dm for th, (r,) in parts["pullout"].items() if (dm := s.analyse(r, pullout_metrics, th))}
    for th, (_, m) in po.items():
        if math.isnan(m["pulled_out_at_opening_mm"]):
            s.check(f"pull-out θ = {th}°: the fibre is not pulled out by the end of the run")
    if po:
        s.draw("pullout.png", fig_pullout, po)
        w = max((m for _, m in po.values()), key=lambda m: m["max_deviation_N_per_m"])
        s.check(f"pull-out: largest deviation from the analytic three-phase curve {w['max_deviation_N_per_m']:.3g} N/m "
                f"({w['max_deviation_rel_F1cos']:.2%} of cos θ F1) at θ = {w['theta_deg']}°, opening "
                f"{w['max_deviation_at_opening_mm']:.3g} mm (after the matrix crack is complete)")
    summ, res = {"tension_strain_step": args.strain_step, "seeds": seeds,
                 "pullout": {str(th): m for th, (_, m) in po.items()}}, {}
    for part, metrics in (("tension", tension_metrics), ("bending", bending_metrics)):   # the completed runs
        done = {r.key: (vf, dm) for vf, rs in parts[part].items() for r in rs if (dm := s.analyse(r, metrics, vf))}
        res[part] = {vf: dms for vf in parts[part] if (dms := [dm for x, dm in done.values() if x == vf])}
        summ[part + "_runs"] = {key: dm[1] for key, (_, dm) in done.items()}
        summ[part] = {f"{vf:g}": study.aggregate([m for _, m in dms]) for vf, dms in res[part].items()}
    run_checks(s, summ["tension_runs"], summ["bending_runs"])
    for part, name, curve, peak, unit, axes, what in (
            ("tension", "stress_strain.png", lambda d: (d["strain"], d["stress"] / 1e6), "peak_stress_MPa", "MPa",
             {"xlabel": "strain ε", "ylabel": "stress σ (MPa)", "title": "uniaxial tension, 60 × 20 mm bar "
              "(scenes/hpfrcc_tension.yaml): mean thick, realisations thin"}, "uniaxial tension: the bars"),
            ("bending", "load_deflection.png", lambda d: (-d["wall2_uy"] * 1e3, d["wall2_fy"] / 1e3),
             "peak_load_N_per_mm", "N/mm", {"xlabel": "pin deflection (mm)", "ylabel": "pin load (N/mm per mm "
                                            "thickness)", "title": "notched beam in three-point bending "
                                            "(scenes/hpfrcc_bending.yaml): mean thick, realisations thin"},
             "three-point bending: the beams")):
        if not res[part]:
            continue
        s.draw(name, fig_curves, res[part], summ[part], curve, peak, unit, axes)
        states = {}   # the first realisation per v_f at the end of its run
        for vf, ((d, m), *_) in res[part].items():
            if (c := s.cracks(d["result"], m["run_folder"])) is not None:
                m["crack_frame"], states[vf] = c["info"], {**c, "columns": d, "metrics": m}
        if states:
            s.draw(f"cracks_{part}.png", fig_cracks, states, f"{what} at the end of their runs (seed 1)")
        for key, (finding, up) in TRENDS[part].items():
            s.check(study.trend(f"{part}, {finding} ({key} {'grows' if up else 'falls'} with v_f)",
                                [float(v) for v in summ[part]],
                                [a[key]["mean"] for a in summ[part].values()], increasing=up))
    law, pm = next(iter(summ["pullout"].values()), {}).get("law"), lambda v: study.fmt_stats(v, 3, "pm")
    note = (f"Tension strain step: {args.strain_step:g} (the scene's: 2.5e-4). Realisations: --seed "
            f"{', '.join(map(str, seeds))}; ± is half the range over them.")
    return s.finish("HPFRCC study", summ, ([
        f"Pull-out law: F1 = E_f h_f ε1 = {law['F1']:.4g} N/m, w1 = ε1 l0 = {law['w1'] * 1e3:.4g} mm, F2 = "
        f"{law['F2']:.4g} N/m, d_f = {law['d_f'] * 1e3:.4g} mm, l0 = {PO_L0 * 1e3:g} mm, L_e = l0/(2 cos θ); "
        "opening = 0.1 m/s × time; the deviation taken after the matrix crack is complete."] if law else []) + [
        ("Single-fibre pull-out", "θ (°)", summ["pullout"].items(), PO_COLS),
        ("Uniaxial tension (per v_f)", "v_f", summ["tension"].items(), COLS["tension"], pm),
        ("Three-point bending (per v_f)", "v_f", summ["bending"].items(), COLS["bending"], pm)], note)


if __name__ == "__main__":
    sys.exit(main())
