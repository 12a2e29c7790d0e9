#!/usr/bin/python3
"""Study of the spruce wood model in the RT plane (docs/models/wood.md).

Runs the wood scenes on the Python module (fracdem.study: worker processes, one kernel
thread each), then draws the figures of docs/models/wood.md and writes summary.json /
summary.md next to them:

  ring_profile.png     one radial file of cells across a year ring (wood_ring_profile):
                       (a) density rho* of seed Eq. 13, rho_min (1 + 2 a x^b e^(c x)), with
                       a = 1.85, b = 0.2, c = -6, rho_min = 370 kg/m^3, and the cells' densities;
                       (b) radial cell size l_R and the scene's input table; (c) double-wall
                       width t of the cells (theta = 8 deg, the scene's; 4 and 16 deg for scale)
  moduli_vs_angle.png  E_R and E_T of scenes/wood_constitutive.yaml against the cell angle
                       theta (radial_angle 0 loads along R, 90 along T; one load step of
                       strain 1e-4, modulus = stress/strain of its row), and E_T/E_R with the
                       paper's 0.65 +- 10 %
  stress_strain.png    stress against strain of the notched specimens RT, TR and RT45
                       (scenes/wood_rt.yaml, wood_tr.yaml, wood_rt45.yaml)
  mechanisms.png       broken bonds per mechanism (peeling, wall tension, wall bending): at
                       the end of each specimen's run, and against the strain
  cracks.png           the specimens at the end of their runs: intact bonds thin grey, broken
                       bonds thick, coloured by their break cause; axes in mm

Run it from the repository: /usr/bin/python3 scripts/study_wood.py [--quick] [--out OUT].
If `import fracdem` fails, the module is taken from <repo>/build/release/python (built by
scripts/build); the ring profile comes from build/release/bin/wood_ring_profile.

Runs: OUT/runs/<key>/ (default OUT = build/study-wood), each with the run's files
(observables.csv, breaks.csv, run.json, scene.pvd and the VTK frames) and run.log. Runs
whose folder holds a completed run.json of the same resolved scene are not run again; any
other folder (an interrupted run) is cleared and run again. --jobs of them run at a time
(default 2). The moduli runs take 3-5 s each, the fracture runs minutes each (until the
specimen is broken in two or the scene's max_strain). --fracdem RUNNER runs the runner's
command line instead of the module.

The crack figure reads the last bonds frame of scene.pvd. The VTK output writes every 10th
load step, so the breaks after that frame are taken from breaks.csv (table by its family,
bond index within the table; the mapping is checked on the breaks the frame holds) and
drawn on the frame's positions.

The checks of the summary list unrelaxed load steps, fracture runs not broken in two, and
specimens whose broken bonds lie mostly within 0.06 mm of a loaded edge (failure at the
rigid links instead of at the notch). OUT/history.json records every call's run phase.

--quick: only theta in {6, 8, 10} and the fracture runs with
--set quasi_static.max_strain=0.004 (their own folders, *_quick). Its figures and summary
go to OUT/quick unless --figures is given, so the documented figures are not replaced.
--skip-fracture: the fracture scenes are not run; fracture runs already completed in OUT
are still analysed and drawn (without them the fracture figures are left as they are).
"""

import os
import subprocess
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
from fracdem.run_reader import read_table
from fracdem.study import plt
from matplotlib.collections import LineCollection
from matplotlib.lines import Line2D

CONSTITUTIVE = "scenes/wood_constitutive.yaml"
SPECIMENS = [("RT", "scenes/wood_rt.yaml"), ("TR", "scenes/wood_tr.yaml"), ("RT45", "scenes/wood_rt45.yaml")]
THETAS = [4, 6, 7, 8, 9, 10, 12, 16, 20]
QUICK_THETAS = [6, 8, 10]
SCENE_THETA = 8.0          # model.cell_angle of the scenes
MODULI_STRAIN = 1.0e-4     # quasi_static.max_strain of the moduli runs: one load step
QUICK_MAX_STRAIN = 0.004
PAPER_RATIO, RATIO_BAND = 0.65, 0.10
EDGE_BAND = 60.0e-6        # breaks within two tangential cell sizes of a loaded edge are counted in the checks
# seed Eq. 13 (the generator's defaults) and the scenes' l_R table
RHO_MIN, EQ13_A, EQ13_B, EQ13_C = 370.0, 1.85, 0.2, -6.0
LR_TABLE_X = [0.0, 0.03, 0.15, 0.3, 0.5, 1.0]
LR_TABLE_UM = [20.0, 12.0, 15.0, 28.0, 35.0, 38.0]
MECHANISMS = [("broken_peeling", "peeling", 5, "tab:blue"),
              ("broken_wall_tension", "wall tension", 6, "tab:red"),
              ("broken_wall_bending", "wall bending", 7, "tab:orange")]
CAUSE_NAMES = {"strain": 1, "rotation": 2, "both": 3, "other": 4, "peeling": 5, "wall_tension": 6, "wall_bending": 7}
SPEC_COLORS = {"RT": "tab:blue", "TR": "tab:green", "RT45": "tab:purple"}
DPI = 150


def rel(p):
    """A path relative to the repository root where possible (for the summary)."""
    return study.rel(p, ROOT)


def rho_eq13(x):
    """The density of seed Eq. 13 at the normalised ring positions x (kg/m^3)."""
    x = np.asarray(x, float)
    return RHO_MIN * (1.0 + 2.0 * EQ13_A * x ** EQ13_B * np.exp(EQ13_C * x))


# ---------------------------------------------------------------------- runs and analysis

def moduli_run(theta, angle):
    """The constitutive run of cell angle theta loaded along R (angle 0) or T (90)."""
    d = "R" if angle == 0 else "T"
    return study.Run(f"moduli_theta{theta:g}_{d}", CONSTITUTIVE,
                     [f"model.cell_angle={theta:g}", f"quasi_static.max_strain={MODULI_STRAIN:g}", f"model.radial_angle={angle:g}"],
                     cost=4.0, label=f"E_{d}, θ = {theta:g}°")


def fracture_run(name, scene, quick):
    """The fracture run of one specimen (quick: to QUICK_MAX_STRAIN, in its own folder)."""
    sets = [f"quasi_static.max_strain={QUICK_MAX_STRAIN:g}"] if quick else []
    return study.Run(f"fracture_{name.lower()}" + ("_quick" if quick else ""), scene, sets,
                     cost=120.0 if quick else 900.0, label=name)


def load(run):
    """A completed run's observables as columns, with run.json under "run" and the fracdem.Run under "result"."""
    d = dict(run.observables)
    d["run"], d["result"] = run.info, run
    return d


def wall_seconds(d):
    """The run's own wall time (run.json)."""
    w = d["run"].get("wall_seconds")
    return float(w) if w is not None else float("nan")


def modulus(d):
    """stress/strain of the last row (Pa); with the row's relaxed flag."""
    e, s = d["strain"][-1], d["stress"][-1]
    return (float(s / e) if e != 0 else float("nan")), bool(d["relaxed"][-1]) if "relaxed" in d else True


def fracture_metrics(d):
    """The numbers of one fracture run for the summary."""
    eps, sig = d["strain"], d["stress"]
    k = int(np.argmax(sig))
    info = d["run"]
    m = {"scene": info.get("scene_file"), "stop_reason": info.get("stop_reason", ""), "wall_seconds": wall_seconds(d),
         "particles": info.get("particles"), "steps": info.get("steps"), "load_steps": int(d["load_step"][-1]),
         "unrelaxed_load_steps": int(np.sum(d["relaxed"] == 0)), "peak_stress_MPa": float(sig[k] / 1e6),
         "strain_at_peak": float(eps[k]), "strain_end": float(eps[-1]), "stress_end_MPa": float(sig[-1] / 1e6),
         "broken_bonds_end": int(d["broken_bonds"][-1]), "intact_bonds_end": int(d["intact_bonds"][-1]),
         "broken_other_end": int(d["broken_other"][-1]) if "broken_other" in d else 0}
    for col, _, _, _ in MECHANISMS:
        m[col + "_end"] = int(d[col][-1])
    # the secant modulus of the first load step: the specimen's stiffness before damage
    j = np.nonzero(eps > 0)[0]
    m["initial_secant_modulus_GPa"] = float(sig[j[0]] / eps[j[0]] / 1e9) if len(j) else float("nan")
    return m


def ring_profile(tool, theta, csv_path):
    """wood_ring_profile's table for cell angle theta, written to csv_path and read back as columns."""
    out = subprocess.run([str(tool), f"{theta:g}"], cwd=ROOT, check=True, capture_output=True, text=True).stdout
    Path(csv_path).write_text(out)
    return read_table(csv_path)


def crack_state(d):
    """Bonds of the last frame with every break of the run: points, bonds, cause per bond (0 intact)."""
    run = d["result"]
    frame = run.frame(-1, "bonds")
    step = int(os.path.basename(frame.file).rsplit("_", 1)[1].split(".")[0])  # bonds_NNNNNN.vtp: the frame's step
    pts, conn = frame.points[:, :2], frame.lines
    cause = frame.cell_data["break_cause"].astype(int)
    families = [b.get("family") for b in d["run"]["scene"]["bonds"]]
    types = frame.cell_data["type"].astype(int)
    offset = {t: int(np.argmax(types == t)) for t in np.unique(types)}
    count = {t: int(np.sum(types == t)) for t in np.unique(types)}

    def index(fam, b):  # the frame's cell of bond b of the table of family fam (tables in scene order)
        t = families.index(fam) if fam in families else None
        return offset[t] + b if t in offset and b < count[t] else None

    br = run.breaks
    rows = [(int(s), str(f), int(b), str(c), float(x), float(y))
            for s, f, b, c, x, y in zip(*(br.get(k, []) for k in ("step", "family", "bond", "cause", "x", "y")))]
    earlier = [r for r in rows if r[0] <= step]
    later = [r for r in rows if r[0] > step]
    # the mapping breaks.csv -> frame cells, checked on the breaks the frame holds
    bad = sum(1 for _, f, b, c, _, _ in earlier if (i := index(f, b)) is None or cause[i] != CAUSE_NAMES.get(c, -1))
    mapping_ok = bad == 0 and len(earlier) == int(np.count_nonzero(cause))
    markers, added = [], 0  # markers: breaks drawn as points when the mapping does not hold
    for _, f, b, c, x, y in later:
        i = index(f, b) if mapping_ok else None
        if i is not None:
            if cause[i] == 0:
                cause[i] = CAUSE_NAMES.get(c, 4)
                added += 1
        else:
            markers.append((x, y, CAUSE_NAMES.get(c, 4)))
    info = {"frame": rel(frame.file), "frame_step": step, "run_steps": d["run"].get("steps"),
            "breaks_in_frame": int(np.count_nonzero(frame.cell_data["break_cause"])), "breaks_after_frame": len(later),
            "added_from_breaks_csv": added, "drawn_as_points": len(markers), "mapping_checked": mapping_ok,
            "breaks_csv_rows": len(rows)}
    return pts, conn, cause, markers, info


# ------------------------------------------------------------------------ figures

def fig_ring_profile(profiles, path):
    """ring_profile.png: density, radial cell size and double-wall width across one ring."""
    p = profiles[SCENE_THETA]
    x = p["x"]
    xf = np.linspace(0.0, 1.0, 2001)
    fig, (a1, a2, a3) = plt.subplots(3, 1, figsize=(7.0, 8.4), sharex=True)
    a1.plot(xf, rho_eq13(xf), "-", color="tab:brown", lw=1.4,
            label=r"Eq. 13: $\rho_{min}(1 + 2a\,x^b e^{cx})$, $a$ = 1.85, $b$ = 0.2, $c$ = −6")
    a1.plot(x, p["density"], "o", ms=4.5, mfc="none", color="k", label=f"cells of one radial file ({len(x)})")
    xp = -EQ13_B / EQ13_C
    rp = float(rho_eq13(xp))
    a1.plot([xp], [rp], "*", ms=12, color="tab:red", zorder=5, label=f"peak {rp:.1f} kg/m³ at x = 1/30")
    a1.annotate(f"{rp:.1f} kg/m³\nx = 1/30", (xp, rp), xytext=(0.12, rp - 40), fontsize=8,
                arrowprops=dict(arrowstyle="->", lw=0.7))
    a1.axhline(RHO_MIN, color="0.5", lw=0.7, ls=":")
    a1.text(0.5, RHO_MIN - 8, r"$\rho_{min}$ = 370 kg/m³", ha="center", va="top", fontsize=8, color="0.4")
    a1.set(ylabel="density ρ* (kg/m³)", ylim=(300, 1000))
    a1.legend(fontsize=8, loc="upper right")
    a1.set_title("(a) density across the year ring (latewood at x ≈ 0, earlywood towards x = 1)", fontsize=9, loc="left")
    ax = a1.twinx()
    ax.set_ylim(np.array(a1.get_ylim()) / 1500.0)
    ax.set_ylabel("solid fraction ρ*/ρ_c (ρ_c = 1500 kg/m³)", fontsize=8)

    a2.plot(LR_TABLE_X, LR_TABLE_UM, "-", color="tab:blue", lw=1.2, label="input table (linear between the points)")
    a2.plot(LR_TABLE_X, LR_TABLE_UM, "s", color="tab:blue", ms=4)
    a2.plot(x, p["l_R"] * 1e6, "o", ms=4.5, mfc="none", color="k", label="cells (the generator's layout)")
    a2.set(ylabel="radial cell size l_R (µm)", ylim=(0, 42))
    a2.legend(fontsize=8, loc="lower right")
    a2.set_title(f"(b) radial cell size; l_T = 30 µm, {len(x)} cells per ring, ring width "
                 f"{p['ring_width'][0] * 1e3:.4g} mm", fontsize=9, loc="left")

    for th, q in sorted(profiles.items()):
        if th != SCENE_THETA:
            a3.plot(q["x"], q["wall_width"] * 1e6, "-", lw=0.8, color="0.6" if th < SCENE_THETA else "0.35", label=f"θ = {th:g}°")
    a3.plot(x, p["wall_width"] * 1e6, "o-", ms=4.5, mfc="none", lw=0.8, color="k", label=f"θ = {SCENE_THETA:g}° (scenes)")
    a3.set(ylabel="double-wall width t (µm)", xlabel="normalised radial position x in the ring", ylim=(0, None))
    a3.legend(fontsize=8, loc="upper right")
    a3.set_title("(c) double-wall width: the root that gives each cell its Eq. 13 density", fontsize=9, loc="left")
    for a in study.grid(a1, a2, a3):
        a.set_xlim(0, 1)
    study.save(fig, path, DPI)


def fig_moduli(table, path):
    """moduli_vs_angle.png: E_R, E_T and their ratio against the cell angle."""
    th, er, et, ra = (np.array([r[k] for r in table]) for k in ("theta_deg", "E_R_GPa", "E_T_GPa", "ratio"))
    fig, (a1, a2) = plt.subplots(2, 1, figsize=(7.0, 7.0), sharex=True)
    a1.plot(th, er, "o-", color="tab:blue", label="E_R (radial_angle 0)")
    a1.plot(th, et, "s-", color="tab:red", label="E_T (radial_angle 90)")
    a1.set(ylabel="modulus (GPa)", ylim=(0, None))
    a1.legend(fontsize=8)
    a1.set_title("(a) moduli of scenes/wood_constitutive.yaml (one ring square, ε = 1e-4)", fontsize=9, loc="left")
    lo, hi = PAPER_RATIO * (1 - RATIO_BAND), PAPER_RATIO * (1 + RATIO_BAND)
    a2.axhspan(lo, hi, color="0.85", lw=0, label=f"paper ± {RATIO_BAND:.0%} ({lo:.3f}–{hi:.3f})")
    a2.axhline(PAPER_RATIO, color="k", lw=1.0, ls="--", label=f"paper: E_T/E_R = {PAPER_RATIO}")
    a2.plot(th, ra, "o-", color="tab:purple", label="model")
    a2.set(ylabel="E_T / E_R", xlabel="cell angle θ (degrees)")
    a2.legend(fontsize=8, loc="best")
    a2.set_title("(b) anisotropy ratio", fontsize=9, loc="left")
    for a in study.grid(a1, a2):
        a.axvline(SCENE_THETA, color="tab:green", lw=0.9, ls=":")
    k = np.nonzero(th == SCENE_THETA)[0]
    if len(k):
        k = k[0]
        a2.plot([th[k]], [ra[k]], "o", ms=11, mfc="none", mec="tab:green", mew=1.5, zorder=5,
                label=f"scenes: θ = {SCENE_THETA:g}°, E_T/E_R = {ra[k]:.3f}")
        a2.legend(fontsize=8, loc="upper left")
        a1.text(th[k] + 0.2, a1.get_ylim()[1] * 0.95, f"θ = {SCENE_THETA:g}° (scenes)", fontsize=8, color="tab:green", va="top")
    a2.set_xticks(th)
    study.save(fig, path, DPI)


def fig_stress_strain(frac, path):
    """stress_strain.png: the specimens' stress against strain, with their peaks."""
    fig, ax = plt.subplots(figsize=(7.0, 4.5))
    for name, (d, m) in frac.items():
        c = SPEC_COLORS.get(name)
        ax.plot(d["strain"], d["stress"] / 1e6, "-", lw=1.3, color=c,
                label=f"{name}: peak {m['peak_stress_MPa']:.3g} MPa at ε = {m['strain_at_peak']:.3g}")
        ax.plot([m["strain_at_peak"]], [m["peak_stress_MPa"]], "o", color=c, ms=5)
    ax.set(xlabel="strain ε", ylabel="stress σ (MPa)", xlim=(0, None), ylim=(0, None))
    study.grid(ax)
    ax.legend(fontsize=8)
    ax.set_title("notched specimens (one ring square, pin loading)", fontsize=9)
    study.save(fig, path, DPI)


def fig_mechanisms(frac, path):
    """mechanisms.png: broken bonds per mechanism at the end and against the strain."""
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(11.0, 4.3), gridspec_kw={"width_ratios": [1, 1.3]})
    names = list(frac)
    w = 0.8 / len(MECHANISMS)
    x = np.arange(len(names))
    for i, (col, lab, _, c) in enumerate(MECHANISMS):
        b = a1.bar(x + (i - (len(MECHANISMS) - 1) / 2) * w, [frac[n][1][col + "_end"] for n in names], w, color=c, label=lab)
        a1.bar_label(b, fontsize=7, padding=1)
    a1.set_xticks(x, names)
    a1.set(ylabel="broken bonds at the end of the run", xlabel="specimen")
    a1.legend(fontsize=8)
    a1.set_title("(a) breaks per mechanism at the end", fontsize=9, loc="left")
    styles = {"broken_peeling": "-", "broken_wall_tension": "--", "broken_wall_bending": ":"}
    for n in names:
        for col, lab, _, _ in MECHANISMS:
            a2.plot(frac[n][0]["strain"], frac[n][0][col], styles[col], color=SPEC_COLORS.get(n), lw=1.3)
    h = [Line2D([], [], color=SPEC_COLORS.get(n), lw=1.5, label=n) for n in names]
    h += [Line2D([], [], color="k", ls=styles[col], lw=1.3, label=lab) for col, lab, _, _ in MECHANISMS]
    a2.legend(handles=h, fontsize=8, ncol=2)
    a2.set(xlabel="strain ε", ylabel="broken bonds", xlim=(0, None))
    a2.set_title("(b) breaks per mechanism against the strain", fontsize=9, loc="left")
    study.grid(a1, a2)
    study.save(fig, path, DPI)


def fig_cracks(states, path):
    """cracks.png: each specimen's bonds at the end, the broken ones coloured by mechanism."""
    n = len(states)
    fig, axs = plt.subplots(1, n, figsize=(4.6 * n, 5.0), squeeze=False)
    colors = {c: col for _, _, c, col in MECHANISMS}
    for ax, (name, (pts, conn, cause, markers, info, m)) in zip(axs[0], states.items()):
        P = pts * 1e3
        segs = np.stack([P[conn[:, 0]], P[conn[:, 1]]], axis=1)
        intact = cause == 0
        ax.add_collection(LineCollection(segs[intact], colors="0.78", linewidths=0.35, zorder=1))
        for c in sorted(set(cause[~intact].tolist())):
            ax.add_collection(LineCollection(segs[cause == c], colors=colors.get(c, "k"), linewidths=1.8, zorder=3))
        for x, y, c in markers:
            ax.plot(x * 1e3, y * 1e3, "o", ms=2.5, color=colors.get(c, "k"), zorder=4)
        ax.set_xlim(P[:, 0].min() - 0.02, P[:, 0].max() + 0.02)
        ax.set_ylim(P[:, 1].min() - 0.02, P[:, 1].max() + 0.02)
        ax.set(aspect="equal", xlabel="x (mm)", ylabel="y (mm)")
        nb = int(np.count_nonzero(cause)) + len(markers)
        ax.set_title(f"{name}: ε = {m['strain_end']:.4f}, {nb} broken bonds\n"
                     f"peeling {m['broken_peeling_end']}, wall tension {m['broken_wall_tension_end']}, "
                     f"wall bending {m['broken_wall_bending_end']}", fontsize=8.5)
    h = [Line2D([], [], color="0.7", lw=0.8, label="intact bond")]
    h += [Line2D([], [], color=col, lw=2.0, label=lab) for _, lab, _, col in MECHANISMS]
    fig.legend(handles=h, loc="lower center", ncol=len(h) if n > 1 else 2, fontsize=9, frameon=False)
    study.save(fig, path, DPI, rect=(0, 0.07 if n > 1 else 0.12, 1, 1))


# ------------------------------------------------------------------------ summary

def write_summary(fig_dir, summ):
    """summary.json and summary.md in fig_dir."""
    study.write_json(fig_dir / "summary.json", summ)
    L = ["# Wood study (scripts/study_wood.py)", "",
         f"Mode: {summ['mode']}. Command: `{summ['command']}`. Runs in `{summ['runs_dir']}`. "
         f"Wall time of this call: {summ['wall_seconds']:.0f} s ({summ['jobs']} runs at a time); sum of the runs' "
         f"own wall times (run.json): {summ['run_seconds_total']:.0f} s.", ""]
    L += [f"- {h['started']}: `{h['command']}`: run phase {h['run_phase_seconds']:.0f} s, ran {h['ran']}, "
          f"skipped {h['skipped']}, failed {h['failed']}" for h in summ.get("history", [])]
    L += [""] if summ.get("history") else []
    rp = summ["ring_profile"]
    L += ["## Ring profile (wood_ring_profile, θ = 8°)", "",
          f"Eq. 13: ρ* = ρ_min (1 + 2 a x^b e^(c x)), a = {EQ13_A}, b = {EQ13_B}, c = {EQ13_C:g}, ρ_min = {RHO_MIN:g} kg/m³; "
          f"peak {rp['eq13_peak_kg_m3']:.1f} kg/m³ at x = 1/30. Cells per file: {rp['cells']}; ring width "
          f"{rp['ring_width_mm']:.5g} mm.", ""]
    L += study.md_table(["quantity", "min", "max", "mean"],
                        [[lab] + [f"{rp[k][s]:.4g}" for s in ("min", "max", "mean")] for k, lab in
                         (("density_kg_m3", "cell density ρ* (kg/m³)"), ("l_R_um", "l_R (µm)"), ("wall_width_um", "double-wall width t (µm)"))])
    L += [f"| ring mean density Σρ l_R / Σl_R (kg/m³) | | | {rp['mean_density_kg_m3']:.4g} |", ""]
    if summ.get("moduli"):
        L += ["## Moduli against the cell angle (scenes/wood_constitutive.yaml, strain 1e-4)", "",
              f"Paper: E_T/E_R = {PAPER_RATIO} (band ± {RATIO_BAND:.0%}: {PAPER_RATIO * (1 - RATIO_BAND):.3f}–"
              f"{PAPER_RATIO * (1 + RATIO_BAND):.3f}). The scenes use θ = {SCENE_THETA:g}°.", ""]
        L += study.md_table(["θ (°)", "E_R (GPa)", "E_T (GPa)", "E_T/E_R", "in band", "run s (R, T)"],
                            [[f"{r['theta_deg']:g}", f"{r['E_R_GPa']:.4g}", f"{r['E_T_GPa']:.4g}", f"{r['ratio']:.4g}",
                              "yes" if r["in_band"] else "no", f"{r['wall_seconds_R']:.1f}, {r['wall_seconds_T']:.1f}"]
                             for r in summ["moduli"]]) + [""]
        if summ.get("ratio_band_theta"):
            L += [f"θ range with E_T/E_R in the band (linear between the computed angles): {summ['ratio_band_theta']}.", ""]
    if summ.get("fracture"):
        cols = [("peak_stress_MPa", "peak σ (MPa)"), ("strain_at_peak", "ε at peak"), ("strain_end", "ε end"),
                ("broken_peeling_end", "peeling"), ("broken_wall_tension_end", "wall tension"),
                ("broken_wall_bending_end", "wall bending"), ("broken_other_end", "other"), ("broken_bonds_end", "broken total"),
                ("broken_near_loaded_edges", "broken at loaded edges"), ("initial_secant_modulus_GPa", "E first step (GPa)"),
                ("particles", "particles"), ("load_steps", "load steps"), ("unrelaxed_load_steps", "unrelaxed steps"),
                ("wall_seconds", "run s")]
        L += ["## Fracture specimens", ""]
        L += study.md_table(["specimen"] + [t for _, t in cols] + ["stop"],
                            [[name] + [study.fmt(m.get(k)) for k, _ in cols] + [m["stop_reason"]]
                             for name, m in summ["fracture"].items()])
        L += ["", "Breaks per mechanism: the broken_* columns of the last row of observables.csv. Broken at loaded edges: "
              f"broken bonds whose midpoint lies within {EDGE_BAND * 1e3:g} mm of the leftmost or rightmost node (the "
              "edges held by the rigid links to the pins). E first step: stress/strain of the first load step.", ""]
    L += ["## Checks", ""] + [f"- {s}" for s in summ["checks"]] + ["", "## Figures", ""] + [f"- {f}" for f in summ["figures"]] + [""]
    study.write_markdown(fig_dir / "summary.md", L)


def band_range(th, ra, lo, hi):
    """The θ intervals where the piecewise linear ratio lies in [lo, hi]."""
    f = np.linspace(th[0], th[-1], 2001)
    r = np.interp(f, th, ra)
    ok = (r >= lo) & (r <= hi)
    out, start = [], None
    for i, v in enumerate(ok):
        if v and start is None:
            start = f[i]
        if (not v or i == len(ok) - 1) and start is not None:
            out.append(f"{start:.2f}°–{(f[i] if v else f[i - 1]):.2f}°")
            start = None
    return ", ".join(out) if out else "none"




# --------------------------------------------------------------------------- main

def analyse_moduli(mod_runs, runs_dir, report):
    """The moduli table (one row per theta with both runs completed)."""
    table = []
    lo, hi = PAPER_RATIO * (1 - RATIO_BAND), PAPER_RATIO * (1 + RATIO_BAND)
    for th, (rr, rt) in mod_runs.items():
        res_r, res_t = study.result(rr, runs_dir), study.result(rt, runs_dir)
        if res_r is None or res_t is None:
            continue
        dr, dt = load(res_r), load(res_t)
        (er, okr), (et, okt) = modulus(dr), modulus(dt)
        for key, ok in ((rr.key, okr), (rt.key, okt)):
            if not ok:
                report.check(f"{key}: the load step did not relax (relaxed = 0)")
        ratio = et / er
        table.append({"theta_deg": float(th), "E_R_GPa": er / 1e9, "E_T_GPa": et / 1e9, "ratio": ratio,
                      "in_band": bool(lo <= ratio <= hi), "strain_R": float(dr["strain"][-1]), "strain_T": float(dt["strain"][-1]),
                      "particles": dr["run"].get("particles"),
                      "wall_seconds_R": wall_seconds(dr), "wall_seconds_T": wall_seconds(dt)})
    return table


def analyse_fracture(frac_runs, runs_dir, report):
    """({name: (columns, metrics)}, {name: crack state}) of the completed fracture runs."""
    frac, cracks = {}, {}
    for name, r in frac_runs.items():
        res = study.result(r, runs_dir)
        if res is None:
            continue
        d = load(res)
        m = fracture_metrics(d)
        m["run_folder"] = rel(runs_dir / r.key)
        m["sets"] = r.sets
        frac[name] = (d, m)
        if m["unrelaxed_load_steps"]:
            report.check(f"{name}: {m['unrelaxed_load_steps']} of {m['load_steps']} load steps not relaxed within max_relax_steps")
        if "broken in two" not in m["stop_reason"]:
            report.check(f"{name}: stopped by '{m['stop_reason']}' (not broken in two)")
        try:
            pts, conn, cause, markers, info = crack_state(d)
            m["crack_frame"] = info
            cracks[name] = (pts, conn, cause, markers, info, m)
            # breaks next to the loaded (vertical) edges, where the rigid links hold the specimen
            mid = 0.5 * (pts[conn[:, 0]] + pts[conn[:, 1]])[cause != 0]
            near = int(np.sum((mid[:, 0] - pts[:, 0].min() < EDGE_BAND) | (pts[:, 0].max() - mid[:, 0] < EDGE_BAND)))
            m["broken_near_loaded_edges"] = near
            if near > 0.5 * max(1, len(mid)):
                report.check(f"{name}: {near} of {len(mid)} broken bonds lie within {EDGE_BAND * 1e3:g} mm of a loaded "
                             f"edge (the rigid links), not at the notch")
            if not info["mapping_checked"]:
                report.check(f"{name}: breaks.csv did not match the frame's broken bonds; "
                             f"{info['drawn_as_points']} later breaks drawn as points")
        except Exception as e:  # noqa: BLE001
            report.check(f"{name}: crack frame not read: {type(e).__name__}: {e}")
    return frac, cracks


def ring_summary(out, tool, fig_dir, report):
    """The ring profiles of theta 4, 8 and 16 (figure and summary numbers)."""
    profiles = {th: ring_profile(tool, th, out / ("ring_profile.csv" if th == SCENE_THETA else f"ring_profile_theta{th:g}.csv"))
                for th in (4.0, SCENE_THETA, 16.0)}
    report.draw(["ring_profile.png"], fig_ring_profile, profiles, fig_dir / "ring_profile.png")
    p = profiles[SCENE_THETA]
    st = lambda v: {"min": float(v.min()), "max": float(v.max()), "mean": float(v.mean())}  # noqa: E731
    ring = {
        "theta_deg": SCENE_THETA, "cells": int(len(p["x"])), "ring_width_mm": float(p["ring_width"][0] * 1e3),
        "eq13_peak_kg_m3": float(rho_eq13(-EQ13_B / EQ13_C)), "eq13_peak_x": -EQ13_B / EQ13_C,
        "density_kg_m3": st(p["density"]), "l_R_um": st(p["l_R"] * 1e6), "wall_width_um": st(p["wall_width"] * 1e6),
        "wall_width_um_theta4": st(profiles[4.0]["wall_width"] * 1e6),
        "wall_width_um_theta16": st(profiles[16.0]["wall_width"] * 1e6),
        "mean_density_kg_m3": float(np.sum(p["density"] * p["l_R"]) / np.sum(p["l_R"])),
        "max_density_deviation_from_eq13_kg_m3": float(np.max(np.abs(p["density"] - rho_eq13(p["x"])))),
        "cells_table": [{"x": float(a), "l_R_um": float(b * 1e6), "density_kg_m3": float(c), "wall_width_um": float(w)}
                        for a, b, c, w in zip(p["x"], p["l_R"], p["density"], p["wall_width"])],
    }
    if ring["max_density_deviation_from_eq13_kg_m3"] > 1.0:
        report.check(f"cell densities differ from Eq. 13 by up to {ring['max_density_deviation_from_eq13_kg_m3']:.3g} kg/m³")
    return ring


def main():
    """The command line: runs, figures, summary; exit status 1 if a run failed."""
    ap = study.parser(__doc__, "build/study-wood",
                      f"θ in {{6, 8, 10}} only, fracture runs to max_strain {QUICK_MAX_STRAIN:g}; figures to OUT/quick",
                      "folder of the figures and summary (default docs/models/wood; quick: OUT/quick)")
    ap.add_argument("--skip-fracture", action="store_true", help="do not run the fracture scenes (completed ones in OUT are still drawn)")
    ap.add_argument("--ring-profile", default="build/release/bin/wood_ring_profile",
                    help="the profile tool (default build/release/bin/wood_ring_profile)")
    args = ap.parse_args()
    out = Path.cwd() / args.out  # (an absolute path stays as it is)
    fig_dir = Path.cwd() / args.figures if args.figures else (out / "quick" if args.quick else ROOT / "docs/models/wood")
    fig_dir.mkdir(parents=True, exist_ok=True)
    runner, tool = (study.resolve(args.fracdem, ROOT) if args.fracdem else None), study.resolve(args.ring_profile, ROOT)
    if runner is not None and not args.no_run and not runner.exists():
        sys.exit(f"study_wood.py: no runner at {args.fracdem}")
    if not tool.exists():
        sys.exit(f"study_wood.py: no {args.ring_profile} (build it: cmake --build build/release --target wood_ring_profile)")
    runs_dir = out / "runs"
    runs_dir.mkdir(parents=True, exist_ok=True)
    t0 = time.time()
    jobs = max(1, args.jobs)

    thetas = QUICK_THETAS if args.quick else THETAS
    mod_runs = {th: (moduli_run(th, 0), moduli_run(th, 90)) for th in thetas}
    frac_runs = {n: fracture_run(n, s, args.quick) for n, s in SPECIMENS}
    runs = [r for pair in mod_runs.values() for r in pair] + ([] if args.skip_fracture else list(frac_runs.values()))
    states = {}
    history = study.read_history(out / "history.json")
    if not args.no_run:
        states, elapsed = study.run_all(runs, runs_dir, jobs, cwd=ROOT, runner=runner, say=lambda s: print(s, flush=True))
        history = study.record_history(out / "history.json", study.command_line(), t0, elapsed, jobs, states)

    report = study.Report()
    failed = [f"{r.key}: {states.get(r.key, 'missing (not run here, or not completed)')}" for r in runs
              if study.result(r, runs_dir) is None]
    ring = ring_summary(out, tool, fig_dir, report)
    lo, hi = PAPER_RATIO * (1 - RATIO_BAND), PAPER_RATIO * (1 + RATIO_BAND)
    table = analyse_moduli(mod_runs, runs_dir, report)
    band = None
    if table:
        report.draw(["moduli_vs_angle.png"], fig_moduli, table, fig_dir / "moduli_vs_angle.png")
        if len(table) > 1:
            band = band_range(np.array([r["theta_deg"] for r in table]), np.array([r["ratio"] for r in table]), lo, hi)
    frac, cracks = analyse_fracture(frac_runs, runs_dir, report)
    if frac:
        report.draw(["stress_strain.png"], fig_stress_strain, frac, fig_dir / "stress_strain.png")
        report.draw(["mechanisms.png"], fig_mechanisms, frac, fig_dir / "mechanisms.png")
    if cracks:
        report.draw(["cracks.png"], fig_cracks, cracks, fig_dir / "cracks.png")

    checks = report.checks + [f"failed: {f}" for f in failed]
    if not checks:
        checks.append("every run completed, every load step relaxed" + (", every specimen broken in two" if frac else ""))
    summ = {"mode": ("quick" if args.quick else "default") + (", fracture skipped" if args.skip_fracture else ""),
            "command": study.command_line(), "runs_dir": rel(runs_dir), "jobs": jobs, "wall_seconds": time.time() - t0,
            "run_commands": {r.key: " ".join(r.command(rel(runner) if runner else "fracdem", rel(runs_dir / r.key))) for r in runs},
            "ring_profile": ring, "moduli": table, "paper_ratio": PAPER_RATIO, "ratio_band": [lo, hi], "ratio_band_theta": band,
            "fracture": {n: m for n, (_, m) in frac.items()}, "checks": checks, "figures": report.figures, "states": states,
            "run_seconds_total": float(sum(r_["wall_seconds_R"] + r_["wall_seconds_T"] for r_ in table)
                                       + sum(m_["wall_seconds"] for _, m_ in frac.values())),
            "history": history}
    write_summary(fig_dir, summ)
    print(f"figures and summary in {rel(fig_dir)} ({time.time() - t0:.0f} s)")
    for s in checks:
        print("check:", s)
    return 0 if not failed else 1


if __name__ == "__main__":
    sys.exit(main())
