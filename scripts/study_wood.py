#!/usr/bin/python3
"""Study of the spruce wood model in the RT plane: ring profile, moduli against the cell angle, fracture specimens.

docs/models/wood.md, "The study", says what it runs and draws (after Wittel et al. Figs. 11-14). Run it from the repository:
/usr/bin/python3 scripts/study_wood.py [--quick]: the runs in OUT/runs/<key>/, the figures, summary.json and
summary.md in docs/models/wood/ (--quick: in OUT/quick).
"""

import subprocess
import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
sys.path.append(str(ROOT / "build/release/python"))  # the build tree's module, where fracdem is not installed
from fracdem import study  # noqa: E402
from fracdem.run_reader import read_table
from fracdem.study import plt

CONSTITUTIVE = "scenes/wood_constitutive.yaml"
SPECIMENS = [("RT", "scenes/wood_rt.yaml"), ("TR", "scenes/wood_tr.yaml"), ("RT45", "scenes/wood_rt45.yaml")]
THETAS, QUICK_THETAS = [4, 6, 7, 8, 9, 10, 12, 16, 20], [6, 8, 10]
SCENE_THETA = 8.0          # model.cell_angle of the scenes
MODULI_STRAIN = 1.0e-4     # quasi_static.max_strain of the moduli runs: one load step
QUICK_MAX_STRAIN = 0.004
PAPER_RATIO, RATIO_BAND = 0.65, 0.10
RATIO_LO, RATIO_HI = PAPER_RATIO * (1 - RATIO_BAND), PAPER_RATIO * (1 + RATIO_BAND)
EDGE_BAND = 60.0e-6        # breaks within two tangential cell sizes of a loaded edge are counted in the checks
# Wittel et al. Eq. 13 (the generator's defaults) and the scenes' l_R table
RHO_MIN, EQ13_A, EQ13_B, EQ13_C = 370.0, 1.85, 0.2, -6.0
LR_TABLE_X, LR_TABLE_UM = [0.0, 0.03, 0.15, 0.3, 0.5, 1.0], [20.0, 12.0, 15.0, 28.0, 35.0, 38.0]
MECHANISMS = [("broken_peeling", "peeling", 5, "tab:blue"), ("broken_wall_tension", "wall tension", 6, "tab:red"),
              ("broken_wall_bending", "wall bending", 7, "tab:orange")]
SPEC_COLORS = {"RT": "tab:blue", "TR": "tab:green", "RT45": "tab:purple"}
FRACTURE_COLS = [("peak_stress_MPa", "peak σ (MPa)"), ("strain_at_peak", "ε at peak"), ("strain_end", "ε end"),
                 ("broken_peeling_end", "peeling"), ("broken_wall_tension_end", "wall tension"),
                 ("broken_wall_bending_end", "wall bending"), ("broken_bonds_end", "broken total"),
                 ("broken_near_loaded_edges", "broken at loaded edges"), ("particles", "particles"),
                 ("load_steps", "load steps"), ("unrelaxed_load_steps", "unrelaxed steps"), ("wall_seconds", "run s")]
DPI = 150
RING_PROFILE = ROOT / "build/release/bin/wood_ring_profile"   # models/wood/ring_profile.cpp


def rho_eq13(x):
    """The density of Wittel et al. Eq. 13 at the normalised ring positions x (kg/m^3)."""
    return RHO_MIN * (1.0 + 2.0 * EQ13_A * x ** EQ13_B * np.exp(EQ13_C * x))


def plan(quick):
    """The runs: {theta: (Run loaded along R, along T)} of the moduli, {specimen: Run} of the fracture specimens
    (quick: to QUICK_MAX_STRAIN, in their own folders)."""
    moduli = {th: tuple(study.Run(f"moduli_theta{th:g}_{d}", CONSTITUTIVE, [
        f"model.cell_angle={th:g}", f"quasi_static.max_strain={MODULI_STRAIN:g}", f"model.radial_angle={angle}"],
        cost=4.0) for d, angle in (("R", 0), ("T", 90))) for th in (QUICK_THETAS if quick else THETAS)}
    return moduli, {name: study.Run(f"fracture_{name.lower()}" + ("_quick" if quick else ""), scene,
                                    [f"quasi_static.max_strain={QUICK_MAX_STRAIN:g}"] if quick else [],
                                    cost=120.0 if quick else 900.0) for name, scene in SPECIMENS}


def fracture_metrics(d):
    """The numbers of one fracture run for the summary."""
    eps, sig, info = d["strain"], d["stress"], d["run"]
    k = int(np.argmax(sig))
    return {"stop_reason": info.get("stop_reason", ""), "wall_seconds": study.wall_seconds(info),
            "particles": info.get("particles"), "steps": info.get("steps"), "load_steps": int(d["load_step"][-1]),
            "unrelaxed_load_steps": int(np.sum(d["relaxed"] == 0)), "peak_stress_MPa": float(sig[k] / 1e6),
            "strain_at_peak": float(eps[k]), "strain_end": float(eps[-1]),
            **{col + "_end": int(d[col][-1]) for col in ["broken_bonds"] + [m[0] for m in MECHANISMS]}}


def ring_summary(s):
    """The ring profiles of theta 4, 8 and 16 (wood_ring_profile's tables in OUT): figure and summary numbers."""
    profiles = {}
    for th in (4.0, SCENE_THETA, 16.0):
        out = subprocess.run([str(RING_PROFILE), f"{th:g}"], cwd=ROOT, check=True, capture_output=True,
                             text=True).stdout
        path = s.out / ("ring_profile.csv" if th == SCENE_THETA else f"ring_profile_theta{th:g}.csv")
        path.write_text(out)
        profiles[th] = read_table(path)
    s.draw("ring_profile.png", fig_ring_profile, profiles)
    p = profiles[SCENE_THETA]
    st = lambda v: {"min": float(v.min()), "max": float(v.max()), "mean": float(v.mean())}  # noqa: E731
    ring = {
        "theta_deg": SCENE_THETA, "cells": int(len(p["x"])), "ring_width_mm": float(p["ring_width"][0] * 1e3),
        "eq13_peak_kg_m3": float(rho_eq13(-EQ13_B / EQ13_C)), "density_kg_m3": st(p["density"]),
        "l_R_um": st(p["l_R"] * 1e6), "wall_width_um": st(p["wall_width"] * 1e6),
        "mean_density_kg_m3": float(np.sum(p["density"] * p["l_R"]) / np.sum(p["l_R"])),
        "max_density_deviation_from_eq13_kg_m3": float(np.max(np.abs(p["density"] - rho_eq13(p["x"]))))}
    if ring["max_density_deviation_from_eq13_kg_m3"] > 1.0:
        s.check(f"cell densities differ from Eq. 13 by up to {ring['max_density_deviation_from_eq13_kg_m3']:.3g} kg/m³")
    return ring


def analyse_moduli(s, mod_runs):
    """The moduli table: one row per theta with both runs completed."""
    table = []
    for th, (rr, rt) in mod_runs.items():
        dr, dt = s.columns(rr), s.columns(rt)
        if dr is None or dt is None:
            continue
        er, et = (float(d["stress"][-1] / d["strain"][-1]) for d in (dr, dt))  # the secant modulus of the load step
        table.append({"theta_deg": float(th), "E_R_GPa": er / 1e9, "E_T_GPa": et / 1e9, "ratio": et / er,
                      "in_band": bool(RATIO_LO <= et / er <= RATIO_HI), "particles": dr["run"].get("particles"),
                      "wall_seconds_R": study.wall_seconds(dr["run"]), "wall_seconds_T": study.wall_seconds(dt["run"])})
    return table


def band_range(th, ra):
    """The θ intervals where the piecewise linear ratio lies in the paper's band, as text."""
    f = np.linspace(th[0], th[-1], 2001)
    r = np.interp(f, th, ra)
    ok = (r >= RATIO_LO) & (r <= RATIO_HI)
    edges = np.flatnonzero(np.diff(np.concatenate([[0], ok.astype(int), [0]])))  # starts and ends (exclusive)
    return ", ".join(f"{f[a]:.2f}°–{f[b - 1]:.2f}°" for a, b in zip(edges[::2], edges[1::2])) or "none"


def analyse_fracture(s, frac_runs):
    """({name: (columns, metrics)}, {name: crack state}) of the completed fracture runs, with their checks."""
    frac, cracks = {}, {}
    for name, r in frac_runs.items():
        if (d := s.columns(r)) is None:
            continue
        m = {**fracture_metrics(d), "run_folder": s.rel(s.runs_dir / r.key), "sets": r.sets}
        frac[name] = (d, m)
        if "broken in two" not in m["stop_reason"]:
            s.check(f"{name}: stopped by '{m['stop_reason']}' (not broken in two)")
        if (c := s.cracks(d["result"], name)) is None:
            continue
        m["crack_frame"], cracks[name] = c["info"], {**c, "metrics": m}
        # breaks next to the loaded (vertical) edges, where the rigid links hold the specimen
        pts, conn = c["pts"], c["conn"]
        mid = 0.5 * (pts[conn[:, 0]] + pts[conn[:, 1]])[c["cause"] != 0]
        near = m["broken_near_loaded_edges"] = int(np.sum((mid[:, 0] - pts[:, 0].min() < EDGE_BAND)
                                                          | (pts[:, 0].max() - mid[:, 0] < EDGE_BAND)))
        if near > 0.5 * max(1, len(mid)):
            s.check(f"{name}: {near} of {len(mid)} broken bonds lie within {EDGE_BAND * 1e3:g} mm of a loaded "
                    f"edge (the rigid links), not at the notch")
    return frac, cracks


def fig_ring_profile(profiles, path):
    """ring_profile.png: density (with Wittel et al. Eq. 13), radial cell size (with the input table) and double-wall width
    (theta 8, the scenes', and 4 and 16 degrees for scale) across one radial file of cells."""
    p, xf, xp = profiles[SCENE_THETA], np.linspace(0.0, 1.0, 2001), -EQ13_B / EQ13_C
    x, rp = p["x"], float(rho_eq13(xp))
    fig, (a1, a2, a3) = plt.subplots(3, 1, figsize=(7.0, 8.4), sharex=True)
    a1.plot(xf, rho_eq13(xf), "-", color="tab:brown", lw=1.4,
            label=r"Eq. 13: $\rho_{min}(1 + 2a\,x^b e^{cx})$, $a$ = 1.85, $b$ = 0.2, $c$ = −6")
    a1.plot(x, p["density"], "o", ms=4.5, mfc="none", color="k", label=f"cells of one radial file ({len(x)})")
    a1.plot([xp], [rp], "*", ms=12, color="tab:red", zorder=5, label=f"peak {rp:.1f} kg/m³ at x = 1/30")
    a1.axhline(RHO_MIN, color="0.5", lw=0.7, ls=":", label=r"$\rho_{min}$ = 370 kg/m³")
    study.style(a1, "upper right", ylabel="density ρ* (kg/m³)", ylim=(300, 1000), xlim=(0, 1),
                title="(a) density across the year ring (latewood at x ≈ 0, earlywood towards x = 1)")
    a1.twinx().set(ylim=np.array(a1.get_ylim()) / 1500.0, ylabel="solid fraction ρ*/ρ_c (ρ_c = 1500 kg/m³)")
    a2.plot(LR_TABLE_X, LR_TABLE_UM, "s-", color="tab:blue", lw=1.2, ms=4, label="input table (linear between points)")
    a2.plot(x, p["l_R"] * 1e6, "o", ms=4.5, mfc="none", color="k", label="cells (the generator's layout)")
    study.style(a2, "lower right", ylabel="radial cell size l_R (µm)", ylim=(0, 42), xlim=(0, 1),
                title=f"(b) radial cell size; l_T = 30 µm, {len(x)} cells per ring, ring width "
                f"{p['ring_width'][0] * 1e3:.4g} mm")
    for th, q in sorted(profiles.items()):
        scene = th == SCENE_THETA
        a3.plot(q["x"], q["wall_width"] * 1e6, "o-" if scene else "-", lw=0.8, ms=4.5, mfc="none",
                color={4.0: "0.6", 16.0: "0.35"}.get(th, "k"), label=f"θ = {th:g}°" + (" (scenes)" if scene else ""))
    study.style(a3, "upper right", ylabel="double-wall width t (µm)", xlabel="normalised radial position x in the ring",
                ylim=(0, None), xlim=(0, 1),
                title="(c) double-wall width: the root that gives each cell its Eq. 13 density")
    study.save(fig, path, DPI)


def fig_moduli(table, path):
    """moduli_vs_angle.png: E_R and E_T against the cell angle theta (radial_angle 0 loads along R, 90 along T), and
    E_T/E_R with the paper's 0.65 +- 10 %; the scenes' angle marked."""
    th, er, et, ra = (np.array([r[k] for r in table]) for k in ("theta_deg", "E_R_GPa", "E_T_GPa", "ratio"))
    fig, (a1, a2) = plt.subplots(2, 1, figsize=(7.0, 7.0), sharex=True)
    a1.plot(th, er, "o-", color="tab:blue", label="E_R (radial_angle 0)")
    a1.plot(th, et, "s-", color="tab:red", label="E_T (radial_angle 90)")
    a1.axvline(SCENE_THETA, color="tab:green", lw=0.9, ls=":")
    study.style(a1, ylabel="modulus (GPa)", ylim=(0, None), title="(a) moduli of scenes/wood_constitutive.yaml (one "
                "ring square, ε = 1e-4)")
    a2.axhspan(RATIO_LO, RATIO_HI, color="0.85", lw=0, label=f"paper ± 10 % ({RATIO_LO:.3f}–{RATIO_HI:.3f})")
    a2.axhline(PAPER_RATIO, color="k", lw=1.0, ls="--", label=f"paper: E_T/E_R = {PAPER_RATIO}")
    a2.plot(th, ra, "o-", color="tab:purple", label="model")
    k = th == SCENE_THETA
    a2.plot(th[k], ra[k], "o", ms=11, mfc="none", mec="tab:green", mew=1.5, zorder=5,
            label=f"scenes: θ = {SCENE_THETA:g}°" + (f", E_T/E_R = {ra[k][0]:.3f}" if k.any() else ""))
    a2.axvline(SCENE_THETA, color="tab:green", lw=0.9, ls=":")
    study.style(a2, "upper left", ylabel="E_T / E_R", xlabel="cell angle θ (degrees)", xticks=th,
                title="(b) anisotropy ratio")
    study.save(fig, path, DPI)


def fig_stress_strain(frac, path):
    """stress_strain.png: stress against strain of the notched specimens, with their peaks."""
    fig, ax = plt.subplots(figsize=(7.0, 4.5))
    for name, (d, m) in frac.items():
        ax.plot(d["strain"], d["stress"] / 1e6, "-", lw=1.3, color=SPEC_COLORS.get(name),
                label=f"{name}: peak {m['peak_stress_MPa']:.3g} MPa at ε = {m['strain_at_peak']:.3g}")
        ax.plot([m["strain_at_peak"]], [m["peak_stress_MPa"]], "o", color=SPEC_COLORS.get(name), ms=5)
    study.style(ax, xlabel="strain ε", ylabel="stress σ (MPa)", xlim=(0, None), ylim=(0, None),
                title="notched specimens (one ring square, pin loading)")
    study.save(fig, path, DPI)


def fig_mechanisms(frac, path):
    """mechanisms.png: broken bonds per mechanism (peeling, wall tension, wall bending) at the end of each
    specimen's run, and against the strain."""
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(11.0, 4.3), gridspec_kw={"width_ratios": [1, 1.3]})
    names, w, styles, x = list(frac), 0.8 / len(MECHANISMS), ["-", "--", ":"], np.arange(len(frac))
    for i, (col, lab, _, c) in enumerate(MECHANISMS):
        b = a1.bar(x + (i - 1) * w, [frac[n][1][col + "_end"] for n in names], w, color=c, label=lab)
        a1.bar_label(b, fontsize=7, padding=1)
        for n in names:
            a2.plot(frac[n][0]["strain"], frac[n][0][col], styles[i], color=SPEC_COLORS.get(n), lw=1.3)
    a1.set_xticks(x, names)
    study.style(a1, ylabel="broken bonds at the end of the run", xlabel="specimen",
                title="(a) breaks per mechanism at the end")
    study.style(a2, None, xlabel="strain ε", ylabel="broken bonds", xlim=(0, None),
                title="(b) breaks per mechanism against strain")
    a2.legend(handles=[plt.Line2D([], [], color=SPEC_COLORS.get(n), lw=1.5, label=n) for n in names]
              + [plt.Line2D([], [], color="k", ls=ls, lw=1.3, label=lab)
                 for (_, lab, _, _), ls in zip(MECHANISMS, styles)], ncol=2)
    study.save(fig, path, DPI)


def fig_cracks(cracks, path):
    """cracks.png: the specimens at the end of their runs: intact bonds thin grey, broken bonds thick, coloured by
    their break cause; axes in mm."""
    fig, axs = plt.subplots(1, len(cracks), figsize=(4.6 * len(cracks), 5.0), squeeze=False)
    colors = {c: col for _, _, c, col in MECHANISMS}
    for ax, (name, c) in zip(axs[0], cracks.items()):
        cause, m = c["cause"], c["metrics"]
        layers = [(cause == 0, "0.78", 0.35, 1)] + [(cause == k, colors.get(k, "k"), 1.8, 3)
                                                    for k in sorted(set(cause[cause != 0].tolist()))]
        study.crack_panel(ax, c, layers, lambda _, k: colors.get(k, "k"), pad=0.02)
        ax.set(xlabel="x (mm)", ylabel="y (mm)")
        ax.set_title(f"{name}: ε = {m['strain_end']:.4f}, {int(np.count_nonzero(cause)) + len(c['markers'])} broken "
                     f"bonds\npeeling {m['broken_peeling_end']}, wall tension {m['broken_wall_tension_end']}, "
                     f"wall bending {m['broken_wall_bending_end']}", fontsize=8.5, loc="center")
    h = [plt.Line2D([], [], color=col, lw=2.0, label=lab) for _, lab, _, col in MECHANISMS]
    fig.legend(handles=[plt.Line2D([], [], color="0.7", lw=0.8, label="intact bond")] + h, loc="lower center",
               ncol=4 if len(cracks) > 1 else 2, fontsize=9, frameon=False)
    study.save(fig, path, DPI, rect=(0, 0.07 if len(cracks) > 1 else 0.12, 1, 1))


def markdown(summ):
    """The study's sections of summary.md (a study.markdown() spec): the ring profile, the moduli, the specimens."""
    rp = summ["ring_profile"]
    return ["## Ring profile (wood_ring_profile, θ = 8°)", f"Eq. 13: ρ* = ρ_min (1 + 2 a x^b e^(c x)), a = {EQ13_A}, "
            f"b = {EQ13_B}, c = {EQ13_C:g}, ρ_min = {RHO_MIN:g} kg/m³; peak {rp['eq13_peak_kg_m3']:.1f} kg/m³ at "
            f"x = 1/30. Cells per file: {rp['cells']}; ring width {rp['ring_width_mm']:.5g} mm; ring mean density "
            f"Σρ l_R / Σl_R {rp['mean_density_kg_m3']:.4g} kg/m³.",
            (None, "quantity", [(lab, rp[k]) for k, lab in (("density_kg_m3", "cell density ρ* (kg/m³)"),
                                                           ("l_R_um", "l_R (µm)"),
                                                           ("wall_width_um", "double-wall width t (µm)"))],
             [(k, k) for k in ("min", "max", "mean")], lambda v: f"{v:.4g}"),
            (f"Moduli against the cell angle (paper: E_T/E_R = {PAPER_RATIO}, band {RATIO_LO:.3f}–{RATIO_HI:.3f}; "
             f"the scenes: θ = {SCENE_THETA:g}°)", "θ (°)", [(f"{r['theta_deg']:g}", r) for r in summ["moduli"]],
             [("E_R_GPa", "E_R (GPa)"), ("E_T_GPa", "E_T (GPa)"), ("ratio", "E_T/E_R"), ("in_band", "in band"),
              ("wall_seconds_R", "run s (R)"), ("wall_seconds_T", "run s (T)")])] + [
        f"θ range with E_T/E_R in the band (linear between the computed angles): {summ['ratio_band_theta']}."
    ] * bool(summ["ratio_band_theta"]) + [("Fracture specimens", "specimen", summ["fracture"].items(), FRACTURE_COLS,
                                          study.fmt, ("stop", lambda m: m["stop_reason"]))]


def main():
    """The command line: runs, figures, summary; exit status 1 if a run failed."""
    ap = study.parser(__doc__, "build/study-wood", f"θ in {{6, 8, 10}} only, fracture runs to max_strain "
                                                   f"{QUICK_MAX_STRAIN:g}")
    args = ap.parse_args()
    if not RING_PROFILE.exists():
        sys.exit(f"study_wood.py: no {study.rel(RING_PROFILE, ROOT)} (build it: cmake --build build/release --target "
                 "wood_ring_profile)")
    s = study.Study(args, ROOT, "docs/models/wood")
    mod_runs, frac_runs = plan(args.quick)
    s.run([r for pair in mod_runs.values() for r in pair] + list(frac_runs.values()))

    ring = ring_summary(s)
    table = analyse_moduli(s, mod_runs)
    if table:
        s.draw("moduli_vs_angle.png", fig_moduli, table)
    th, ra = np.array([r["theta_deg"] for r in table]), np.array([r["ratio"] for r in table])
    frac, cracks = analyse_fracture(s, frac_runs)
    if frac:
        s.draw("stress_strain.png", fig_stress_strain, frac)
        s.draw("mechanisms.png", fig_mechanisms, frac)
    if cracks:
        s.draw("cracks.png", fig_cracks, cracks)
    summ = {"ring_profile": ring, "moduli": table, "paper_ratio": PAPER_RATIO, "ratio_band": [RATIO_LO, RATIO_HI],
            "ratio_band_theta": band_range(th, ra) if len(table) > 1 else None,
            "fracture": {n: m for n, (_, m) in frac.items()}}
    return s.finish("Wood study", summ, markdown(summ), ok="every run completed, every load step relaxed"
                    + (", every specimen broken in two" if frac else ""))


if __name__ == "__main__":
    sys.exit(main())
