#!/usr/bin/python3
"""Parameter study of the transverse ply model (docs/models/transverse_ply.md, "The study"; seed Figs. 7-10).

Runs scenes/transverse_ply.yaml with several realisations (seeds) per parameter set on the Python module
(fracdem.study): the scaling of the segment length (fig7_scaling.png, power laws fitted in the sparse and dense
regimes), the sweeps over a_i, m and n_y (fig8_segments, fig8_parameters, fig8_delamination, fig10_damage .png),
the crack patterns (fig9_snapshots, fig9_stress, fig9_thick .png); summary.json / summary.md next to them.

Run it from the repository: /usr/bin/python3 scripts/study_transverse_ply.py [--quick]. The runs go to
OUT/runs/<key>/ (OUT = build/study-transverse_ply; a completed run of the same scene is not run again), the
figures and summary to docs/models/transverse_ply/ (--quick: OUT/quick). The default study takes about 35 min on
2 cores (49 runs); --quick uses n_x = 200 (Fig. 7) and 100 (sweeps) and 2 seeds: a few minutes.
"""

import math
import os
import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
sys.path.append(str(ROOT / "build/release/python"))  # the build tree's module, where fracdem is not installed
from fracdem import study  # noqa: E402
from fracdem.study import plt
from fracdem.run_reader import Frame
from matplotlib.collections import LineCollection
from matplotlib.colors import BoundaryNorm
from matplotlib.cm import ScalarMappable
from matplotlib.ticker import FixedLocator, FormatStrFormatter, NullFormatter

SCENE = "scenes/transverse_ply.yaml"
STRAIN_STEP = 5.0e-5  # quasi_static.strain_step of the scene
BASE_M, BASE_AI = 4.0, 3.0
NO_VTK = 10**9  # output[1].every for runs that need no VTK frames
COLORS = plt.rcParams["axes.prop_cycle"].by_key()["color"]
SWEEP_TITLES = {"ai": "interface strength a_i (m = 4, n_y = 10)", "m": "Weibull shape m (a_i = 3, n_y = 10)",
                "ny": "thickness n_y (m = 4, a_i = 3)"}
COLS = [("eps_first_break", "ε first break"), ("eps_first_segmentation", "ε first segm."),
        ("broken_bulk_before_first", "broken bulk before 1st segm."), ("eps_last_new_crack", "ε last new crack"),
        ("n_seg_end", "N_seg end"), ("spacing_end_over_t", "⟨L⟩/t end"), ("density_end", "N_seg t/L end"),
        ("spacing_at_eps002_over_t", "⟨L⟩/t at ε=0.02"), ("eps_delamination_5pc", "ε delam. 5 %"),
        ("delaminated_fraction_end", "delam. share end"), ("micro_delamination_end_over_t", "(d1+d2)/t end"),
        ("eps_d09", "ε(d=0.9)"), ("d_transition_width", "ε(d=0.5)−ε(d=0.9)"),
        ("max_damage_drop", "max Δd one step"),
        ("broken_bulk_per_crack_row", "broken bulk/(N_seg t)"), ("crack_tilt_over_t", "|x_top−x_bot|/t"),
        ("wall_seconds", "run s")]
REGIME_RULE = ("Events: the load steps where N_seg grows, ⟨L⟩ = L/(N_seg+1) after the step. Sparse regime: events "
               "with ⟨L⟩ ≥ c t; dense regime: events with ⟨L⟩ < c t up to the last new crack; fit of log ⟨L⟩ against "
               "log ε per realisation (at least 3 events), c = {c:g} in the figure, c = 2, 3, 4 in the table. 'best "
               "split': per realisation, the split of the events into two power laws (at least 3 events each) with "
               "the least summed squared residuals of log ⟨L⟩ (no c).")
KEYS = [k for k, _ in COLS] + ["clusters_before_first", "damage_end", "eps_d05", "unrelaxed_load_steps",
                               "max_relax_steps", "density_at_eps002"]   # the metrics the sweep table gives


class Ply(study.Run):
    """One realisation of the scene: ply size n_x x n_y, Weibull shape m, interface strength a_i, seed."""

    def __init__(self, nx, ny, m=BASE_M, ai=BASE_AI, seed=1, vtk_every=None):
        self.nx, self.ny, self.m, self.ai, self.vtk_every = nx, ny, m, ai, vtk_every
        key = f"nx{nx}_ny{ny}_m{m:g}_ai{ai:g}_s{seed}" + (f"_vtk{vtk_every}" if vtk_every else "")
        sets = [f"model.nx={nx}", f"model.ny={ny}", f"fracture[0].eps_max.weibull.shape={m:g}",
                f"fracture[1].eps_max.weibull.shape={m:g}", f"fracture[1].strength_factor={ai:g}",
                f"output[1].every={vtk_every or NO_VTK}"]
        # rough wall time on one core (measured: n_x 400: n_y 10 ~25 s, 20 ~180 s, 40 ~650 s)
        super().__init__(key, SCENE, sets, seed, cost=25.0 * (nx / 400.0) * (ny / 10.0) ** 2.4)


def plan(args):
    """Groups of runs: name -> list of (label, value, [Ply per seed]); the thick plies get fewer seeds."""
    q = args.quick
    nx_big, nx_sweep = (200, 100) if q else (800, 400)
    seeds = list(range(1, args.seeds + 1))

    def capped(cap):
        return seeds if args.full_seeds or q else seeds[:max(1, min(len(seeds), cap))]

    # Fig. 7: n_y = 10 and 20 at the paper's length; seed 1 of n_y = 10 writes the snapshot frames.
    g = {"fig7": [(f"n_y = {ny}", ny, [Ply(nx_big, ny, seed=s, vtk_every=5 if (ny == 10 and s == 1) else None)
                                       for s in (seeds if ny == 10 else capped(3))]) for ny in (10, 20)]}
    g["ai"] = [(f"a_i = {a:g}", a, [Ply(nx_sweep, 10, ai=a, seed=s) for s in seeds]) for a in (0.5, 1, 2, 3, 4, 8)]
    g["m"] = [(f"m = {m:g}", m, [Ply(nx_sweep, 10, m=m, seed=s) for s in seeds]) for m in (2, 4, 8, 16)]
    nys = (10, 20) if q else (10, 20, 40)
    g["ny"] = [(f"n_y = {ny}", ny, [Ply(nx_sweep, ny, seed=s, vtk_every=20 if (ny == nys[-1] and s == 1) else None)
                                    for s in (seeds if ny <= 20 else capped(2))]) for ny in nys]
    if args.ny50:
        g["ny50"] = [("n_y = 50", 50, [Ply(nx_sweep, 50, seed=1, vtk_every=20)])]
    return g


# ---------------------------------------------------------------------- analysis

def load(run):
    """A completed run's columns (study.columns) with L, t and the cracks of cracks.csv by load step."""
    d = study.columns(run)
    d["L"] = d["mean_segment_length"][0]  # <L> with no crack: the ply length
    d["t"] = d["mean_segment_length"][0] / d["segment_aspect"][0]  # ply thickness
    d["cracks"] = {}  # load step -> the cracks recorded there
    for r in study.rows(run.tables.get("cracks", {})):
        d["cracks"].setdefault(int(r["load_step"]), []).append(r)
    d["final_cracks"] = d["cracks"][max(d["cracks"])] if d["cracks"] else []
    return d


def events(d):
    """The rows where N_seg grows."""
    return np.nonzero(np.diff(d["segmentation_cracks"]) > 0)[0] + 1


def fit_regimes(d, c):
    """Power laws <L> ~ eps^-alpha (sparse: <L> >= c t) and eps^-beta (dense: <L> < c t) on the crack events."""
    eps, lm, t, ev = d["strain"], d["mean_segment_length"], d["t"], events(d)
    out = {}
    for name, sel in (("sparse", lm[ev] >= c * t), ("dense", lm[ev] < c * t)):
        idx = ev[sel]
        out[name] = None
        if len(idx) >= 3 and np.ptp(np.log(eps[idx])) > 0:
            slope, icpt = np.polyfit(np.log(eps[idx]), np.log(lm[idx]), 1)
            out[name] = {"exponent": -slope, "log_prefactor": icpt, "eps_range": [eps[idx[0]], eps[idx[-1]]],
                         "events": len(idx)}
    return out


def fit_breakpoint(d, least=3):
    """Two power laws on the crack events split where the summed squared log residuals are least."""
    eps, lm, t, ev = d["strain"], d["mean_segment_length"], d["t"], events(d)
    x, y = np.log(eps[ev]), np.log(lm[ev])
    best = None
    for k in range(least, len(ev) - least + 1):
        if np.ptp(x[:k]) == 0 or np.ptp(x[k:]) == 0:
            continue
        p1, r1 = np.polyfit(x[:k], y[:k], 1, full=True)[:2]
        p2, r2 = np.polyfit(x[k:], y[k:], 1, full=True)[:2]
        sse = float((r1[0] if len(r1) else 0.0) + (r2[0] if len(r2) else 0.0))
        if best is None or sse < best[0]:
            best = (sse, k, p1, p2)
    if best is None:
        return None
    _, k, p1, p2 = best
    return {"alpha": -p1[0], "beta": -p2[0], "break_eps": float(eps[ev[k]]), "break_L_over_t": float(lm[ev[k - 1]] / t),
            "events": [k, len(ev) - k], "log_prefactors": [p1[1], p2[1]]}


def run_metrics(d, c):
    """The numbers of one realisation for the summary (c: the regime boundary <L> = c t of the figure)."""
    eps, n, lm, t = d["strain"], d["segmentation_cracks"], d["mean_segment_length"], d["t"]
    bb, dmg, info = d["broken_bulk"], d["damage"], d["run"]
    first = np.nonzero(n >= 1)[0]
    i1 = first[0] if len(first) else None
    ev, fb = events(d), np.nonzero(bb > 0)[0]

    def first_eps(sel):
        k = np.nonzero(sel)[0]
        return float(eps[k[0]]) if len(k) else math.nan

    j = min(np.searchsorted(eps, 0.02 + 1e-12, side="right") - 1, len(eps) - 1)  # held after the end
    tilt = [abs(float(r["x_top"]) - float(r["x_bottom"])) / t for r in d["final_cracks"]]
    m = {"stop_reason": info.get("stop_reason", ""), "wall_seconds": info.get("wall_seconds", math.nan),
         "particles": info.get("particles"), "steps": info.get("steps"),
         "unrelaxed_load_steps": int(np.sum(d["relaxed"] == 0)), "max_relax_steps": int(np.max(d["relax_steps"])),
         "eps_end": float(eps[-1]), "eps_first_break": float(eps[fb[0]]) if len(fb) else math.nan,
         "eps_first_segmentation": float(eps[i1]) if i1 is not None else math.nan,
         # micro cracks just before the first segmentation crack
         "broken_bulk_before_first": float(bb[i1 - 1]) if i1 else math.nan,
         "clusters_before_first": float(d["crack_clusters"][i1 - 1]) if i1 else math.nan,
         "eps_last_new_crack": float(eps[ev[-1]]) if len(ev) else math.nan,
         "n_seg_end": float(n[-1]), "spacing_end_over_t": float(lm[-1] / t), "density_end": float(n[-1] * t / d["L"]),
         "delaminated_fraction_end": float(d["delaminated_fraction"][-1]),
         "micro_delamination_end_over_t": float((d["delamination_d1"][-1] + d["delamination_d2"][-1]) / t),
         "damage_end": float(dmg[-1]), "max_damage_drop": float(np.max(-np.diff(dmg))) if len(dmg) > 1 else math.nan,
         "eps_d09": first_eps(dmg <= 0.9), "eps_d05": first_eps(dmg <= 0.5),  # the window of the stiffness loss
         "eps_delamination_5pc": first_eps(d["delaminated_fraction"] >= 0.05),  # 5 % of an interface broken
         "spacing_at_eps002_over_t": float(lm[j] / t), "density_at_eps002": float(n[j] * t / d["L"]),
         # crack path proxies at the end: broken bulk bonds per crack and fibre row, tilt of the cracks
         "broken_bulk_per_crack_row": float(bb[-1] / (n[-1] * t)) if n[-1] > 0 else math.nan,
         "crack_tilt_over_t": float(np.mean(tilt)) if tilt else math.nan, "fit_breakpoint": fit_breakpoint(d)}
    m["d_transition_width"] = m["eps_d05"] - m["eps_d09"]
    m.update({f"fit_c{cc:g}": fit_regimes(d, cc) for cc in sorted({2.0, 3.0, 4.0, c})})
    return m


def fit_stats(metrics, c):
    """The exponents of one boundary c over the realisations."""
    fits = [mm[f"fit_c{c:g}"] for mm in metrics]
    a = [f["sparse"]["exponent"] if f["sparse"] else None for f in fits]
    b = [f["dense"]["exponent"] if f["dense"] else None for f in fits]
    return {"alpha": study.stats(a), "beta": study.stats(b),
            "alpha_over_alpha_plus_2": study.stats([x / (x + 2) if x is not None else None for x in a])}


def breakpoint_stats(metrics):
    """The best-split exponents over the realisations."""
    f = [mm["fit_breakpoint"] for mm in metrics if mm["fit_breakpoint"]]
    return {**{k: study.stats([x[k] for x in f]) for k in ("alpha", "beta", "break_L_over_t", "break_eps")},
            "alpha_over_alpha_plus_2": study.stats([x["alpha"] / (x["alpha"] + 2) for x in f])}


def sweep_table(groups, metrics):
    """Per group, one row per parameter value: the stats of each of KEYS over its realisations."""
    tab = {}
    for name in [k for k in ("ai", "m", "ny", "ny50", "fig7") if k in groups]:
        tab[name] = []
        for label, value, runs in groups[name]:
            ms = [metrics[r.key] for r in runs if r.key in metrics]
            reasons = [mm["stop_reason"].split(" at ")[0].split(" (")[0] for mm in ms]
            tab[name].append({"label": label, "value": value, "nx": runs[0].nx, "ny": runs[0].ny, "m": runs[0].m,
                              "ai": runs[0].ai, "seeds": [r.seed for r in runs], "runs_analysed": len(ms),
                              **{k: study.stats([mm[k] for mm in ms]) for k in KEYS},
                              "stop_reasons": {r: reasons.count(r) for r in dict.fromkeys(reasons)}})
    return tab


def run_checks(s, metrics):
    """The checks of the single runs: stopped otherwise than by saturation or delamination, no crack."""
    for key, mm in metrics.items():
        stop = mm["stop_reason"]
        if "max_strain" in stop or "saturated" not in stop and "delaminated" not in stop:
            s.check(f"{key}: stopped by '{mm['stop_reason']}'")
        if not math.isfinite(mm["eps_first_segmentation"]):
            s.check(f"{key}: no segmentation crack (stop: {mm['stop_reason']})")


# ------------------------------------------------------------------------ figures

def bands(ax, entries, data, col, scale=None, log=False, counts=True):
    """study.band of column col (times scale(columns), if given) over the realisations of each entry (label, value,
    runs) against the strain; log: without the first grid point (strain 0)."""
    for k, (label, _, runs) in enumerate(entries):
        ds = [data[r.key] for r in runs if r.key in data]
        if ds:
            g, y = study.step_curves(ds, col, STRAIN_STEP)
            y = y * np.array([[scale(d) if scale else 1.0] for d in ds])
            j = 1 if log else 0
            study.band(ax, g[j:], y[:, j:], f"{label} ({len(ds)} runs)" if counts else label, COLORS[k % len(COLORS)],
                       log=log)


def fig7(entries, data, metrics, c, path):
    """fig7_scaling.png: N_seg and <L> against strain (log-log) with the fits per regime, Eq. 12's prediction."""
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(10, 4.2))
    bands(a1, entries, data, "segmentation_cracks", log=True)
    bands(a2, entries, data, "mean_segment_length", log=True, counts=False)
    for k, (label, _, runs) in enumerate(entries):
        ms = [metrics[r.key] for r in runs if r.key in metrics]
        if not ms:
            continue
        fs = fit_stats(ms, c)
        for reg in ("sparse", "dense"):
            fits = [mm[f"fit_c{c:g}"][reg] for mm in ms if mm[f"fit_c{c:g}"][reg]]
            if not fits:
                continue
            e, a = np.mean([f["exponent"] for f in fits]), np.mean([f["log_prefactor"] for f in fits])
            e0, e1 = np.mean([f["eps_range"][0] for f in fits]), np.mean([f["eps_range"][1] for f in fits])
            xx = np.geomspace(e0, e1, 20)
            a2.plot(xx, np.exp(a) * xx ** (-e), "k-", lw=1.0)
            if reg == "dense" and fs["alpha"]["n"]:
                al = fs["alpha"]["mean"]
                a2.plot(xx, np.exp(a) * e0 ** (-e) * (xx / e0) ** (-al / (al + 2)), ":", color="k", lw=1.3)
        a2.axhline(c * data[next(r.key for r in runs if r.key in metrics)]["t"], color=COLORS[k], lw=0.6, ls="--")
        a1.text(0.98, 0.03 + 0.06 * k, f"{label}: " + ", ".join(
            f"{n} = {fs[key]['mean']:.2f} ± {fs[key]['std']:.2f}"
            for key, n in (("alpha", "α"), ("beta", "β"), ("alpha_over_alpha_plus_2", "α/(α+2)"))),
            transform=a1.transAxes, fontsize=7, color=COLORS[k], ha="right")
    for a in (a1, a2):
        a.set(xscale="log", yscale="log", xlabel="strain ε", xlim=(3e-3, None))
        a.xaxis.set_major_locator(FixedLocator([3e-3, 5e-3, 1e-2, 2e-2, 3e-2]))
        a.xaxis.set_major_formatter(FormatStrFormatter("%g"))
        a.xaxis.set_minor_formatter(NullFormatter())
        a.grid(True, which="both", lw=0.3, alpha=0.5)
    a1.set(ylabel="segmentation cracks N_seg", title=f"n_x = {entries[0][2][0].nx}, m = 4, a_i = 3, mean ± 1 std")
    a2.set(ylabel="mean segment length ⟨L⟩", title=f"fits (solid), Eq. 12 prediction (dotted); dashed: ⟨L⟩ = {c:g} t")
    a1.legend(loc="upper left")
    a2.legend(loc="upper right")
    study.save(fig, path, 100)


def fig8(groups, data, path):
    """fig8_segments.png: crack density N_seg t/L against strain for the a_i, m and n_y sweeps."""
    names = [k for k in ("ai", "m", "ny") if k in groups]
    fig, axs = plt.subplots(1, len(names), figsize=(4.2 * len(names), 3.8), squeeze=False)
    for ax, name in zip(axs[0], names):
        bands(ax, groups[name], data, "segmentation_cracks", scale=lambda d: d["t"] / d["L"])
        ax.set(title=SWEEP_TITLES[name], xlabel="strain ε", ylabel="N_seg t / L")
        study.grid(ax)
        ax.legend(fontsize=7)
    fig.suptitle(f"segmentation crack density, n_x = {groups['ai'][0][2][0].nx}, mean ± 1 std", fontsize=10)
    study.save(fig, path, 100)


def fig8_params(table, path):
    """fig8_parameters.png: first-segmentation strain and saturation spacing <L>_sat/t per parameter value."""
    names = [k for k in ("ai", "m", "ny") if k in table]
    fig, axs = plt.subplots(2, len(names), figsize=(4.0 * len(names), 6.0), squeeze=False)
    for j, name in enumerate(names):
        rows, logx, (a1, a2) = table[name], name in ("ai", "m"), axs[:, j]
        x = np.array([r["value"] for r in rows], float)

        def col(key, f="mean"):
            return np.array([r[key][f] for r in rows])

        a1.errorbar(x, col("eps_first_segmentation"), yerr=col("eps_first_segmentation", "std"), fmt="o-", capsize=3)
        a1.plot(x, col("eps_first_break"), "s--", ms=4, color="gray", label="first broken bond")
        a2.errorbar(x, col("spacing_end_over_t"), yerr=col("spacing_end_over_t", "std"), fmt="o-", capsize=3)
        a2.errorbar(x * 1.04 if logx else x + 0.6, col("spacing_at_eps002_over_t"), fmt="s--", ms=4, capsize=2,
                    yerr=col("spacing_at_eps002_over_t", "std"), color="gray", label="at ε = 0.02")
        for xv, mv, r in zip(x, col("spacing_end_over_t"), rows):
            if "delaminated_fraction" in r["stop_reasons"]:
                a2.annotate("delam.", (xv, mv), textcoords="offset points", xytext=(3, 3), fontsize=7)
        a1.set(ylabel="first segmentation strain", title=SWEEP_TITLES[name])
        a2.set(ylabel="⟨L⟩/t at the end (saturation)")
        for ax in study.grid(a1, a2):
            ax.set_xlabel({"ai": "a_i", "m": "m", "ny": "n_y"}[name])
            if logx:
                ax.set_xscale("log", base=2)
            ax.legend(fontsize=7)
    study.save(fig, path, 100)


def fig8_delam(groups, data, table, path):
    """fig8_delamination.png: delaminated interface share against strain, and delamination at the end, per a_i."""
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(10, 3.8))
    bands(a1, groups["ai"], data, "delaminated_fraction", counts=False)
    a1.set(xlabel="strain ε", ylabel="delaminated share of the interface (larger side)")
    a1.legend(fontsize=7)
    rows = table["ai"]
    for key, lab, mk in (("micro_delamination_end_over_t", "(d1+d2)/t at the crack roots", "o-"),
                         ("delaminated_fraction_end", "delaminated share", "s--")):
        a2.errorbar([r["value"] for r in rows], [r[key]["mean"] for r in rows], yerr=[r[key]["std"] for r in rows],
                    fmt=mk, capsize=3, label=lab)
    a2.set_xscale("log", base=2)
    a2.set(xlabel="a_i", ylabel="at the end of the run")
    a2.legend()
    study.grid(a1, a2)
    fig.suptitle("delamination against the interface strength (m = 4, n_y = 10, mean ± 1 std)", fontsize=10)
    study.save(fig, path, 100)


def fig10(groups, data, path):
    """fig10_damage.png: damage d = E_eff/E_0 against strain for several m."""
    fig, ax = plt.subplots(figsize=(5.5, 4))
    bands(ax, groups["m"], data, "damage")
    ax.set(xlabel="strain ε", ylabel="d = E_eff / E_0", ylim=(0, 1.05),
           title=f"stiffness loss, n_x = {groups['m'][0][2][0].nx}, n_y = 10, a_i = 3, mean ± 1 std")
    study.grid(ax)
    ax.legend()
    study.save(fig, path, 100)


# ---------------------------------------------------------------------- snapshots

def frames_of(d):
    """The run's frames {part: (file, time)} by step, for the steps with a bonds frame and a row; the row of a step."""
    row, by = {int(s): i for i, s in enumerate(d["step"].astype(np.int64))}, {}
    for t, part, f in d["result"].frames:
        by.setdefault(study.frame_step(f), {})[part] = (f, t)
    return [(s, f) for s, f in sorted(by.items()) if s in row and "bonds" in f], row


def snapshot(d, step, files, row):
    """One frame of a run: (row, (current positions, bond end points, cell arrays with the fibres' reference x
    from the particles frame), current x of the segmentation cracks there, its summary)."""
    f = Frame(*files["bonds"], "bonds")
    pts, conn, arr = f.points[:, :2], f.lines, {n: f.cell_data[n] for n in ("type", "strain", "broken")}
    q = Frame(*files["particles"], "particles") if "particles" in files else None
    xc, i = np.zeros(0), row[step]
    if q is not None and len(q.points) == len(pts):  # the bonds file holds the particles' points in their order
        arr["x_ref"] = pts[:, 0] - q.point_data["displacement"][:, 0]
        o = np.argsort(arr["x_ref"], kind="stable")  # the cracks' reference x mapped to the current x
        xc = np.interp([float(r["x"]) for r in d["cracks"].get(int(d["load_step"][i]), [])], arr["x_ref"][o], pts[o, 0])
    info = {"strain": float(d["strain"][i]), "step": step, "file": study.rel(f.file, ROOT),
            "segmentation_cracks": int(d["segmentation_cracks"][i]), "broken_bulk": int(d["broken_bulk"][i])}
    return i, (pts, conn, arr), xc, info


def draw_ply(ax, bonds, xlim, ylim, xc, color_strain=None):
    """Broken bonds over the ply (light band between the rails), or every intact bulk bond coloured by its strain;
    segmentation cracks at the current x xc marked by triangles above the ply."""
    pts, conn, arr = bonds
    a, b = pts[conn[:, 0]], pts[conn[:, 1]]
    xm, broken, iface = 0.5 * (a[:, 0] + b[:, 0]), arr["broken"].astype(bool), arr["type"] == 1
    inwin, segs = (xm >= xlim[0] - 1) & (xm <= xlim[1] + 1), np.stack([a, b], axis=1)
    if color_strain is not None:
        # the inclined bulk bonds: they carry the load along x (the bonds along y are contracted)
        intact = inwin & ~broken & ~iface & (np.abs(a[:, 0] - b[:, 0]) > 0.3)
        lc = LineCollection(segs[intact], cmap="viridis", norm=color_strain, lw=0.9, antialiaseds=False)
        lc.set_array(arr["strain"][intact])
        ax.add_collection(lc)
    else:
        ax.axhspan(ylim[0] + 0.5, ylim[1] - 0.5, color="0.9", lw=0)
    for sel, color in ((~iface, "red"), (iface, "blue")):
        ax.add_collection(LineCollection(segs[inwin & broken & sel], colors=color, lw=0.9, antialiaseds=False))
    ax.set(xlim=xlim, ylim=ylim, yticks=[])
    ax.tick_params(labelsize=6, length=2, pad=1)
    k = (xc >= xlim[0]) & (xc <= xlim[1])
    ax.plot(xc[k], np.full(k.sum(), ylim[1] + 0.4), "v", ms=4, color="k", clip_on=False)


def strip_axes(specs, width=11.0, top=0.3, bottom=0.1):
    """Axes of true aspect stacked top to bottom: specs = [(dy/dx, has_title)]; returns fig, axes."""
    aw, tick, head = width - 0.45, 0.2, 0.27
    total = top + bottom + sum(aw * r + tick + (head if t else 0.0) for r, t in specs)
    fig, y, axs = plt.figure(figsize=(width, total)), total - top, []
    for r, t in specs:
        y -= (head if t else 0.0) + aw * r
        axs.append(fig.add_axes([0.3 / width, y / total, aw / width, aw * r / total]))
        y -= tick
    return fig, axs


def strips_of(pts, n, part=1.0):
    """n equal windows along x over the share part of the current positions, the common y range, dy/dx of one."""
    lo, hi = pts[:, 0].min() - 0.5, pts[:, 0].max() + 0.5
    e, yl = np.linspace(lo, lo + part * (hi - lo), n + 1), (pts[:, 1].min() - 0.6, pts[:, 1].max() + 0.6)
    return list(zip(e[:-1], e[1:])), yl, (yl[1] - yl[0]) / (e[1] - e[0])


def fig_strips(panels, nstrips, title, path):
    """fig9_snapshots.png, fig9_thick.png: each panel (head, bonds, crack x) as nstrips strips of the ply."""
    windows = [strips_of(bonds[0], nstrips) for _, bonds, _ in panels]
    fig, axs = strip_axes([(ratio, j == 0) for _, _, ratio in windows for j in range(nstrips)], top=0.35)
    for p, ((head, bonds, xc), (xl, yl, _)) in enumerate(zip(panels, windows)):
        for j, x in enumerate(xl):
            draw_ply(axs[p * nstrips + j], bonds, x, yl, xc)
        axs[p * nstrips].set_title(head, fontsize=8, pad=7)
    fig.suptitle(title, fontsize=8, y=0.995)
    study.save(fig, path, 100, tight=False)


def fig9(run, d, c, path_snap, path_stress):
    """fig9_snapshots.png: the broken bonds of one run at four strains (seed Fig. 9 c-f): micro cracks before the
    first segmentation crack, the first one, the quasi-periodic pattern (<L> < c t), saturation; fig9_stress.png:
    the bond strain in the quasi-periodic state. Returns the frames' summaries."""
    (fr, row), n, lm, bb = frames_of(d), d["segmentation_cracks"], d["mean_segment_length"], d["broken_bulk"]
    pick = {}
    for title, sel, k in (("micro cracks before the first segmentation crack", lambda i: n[i] == 0 and bb[i] > 0, -1),
                          ("first segmentation crack", lambda i: n[i] >= 1, 0),
                          (f"quasi-periodic pattern (⟨L⟩ < {c:g} t)", lambda i: lm[i] < c * d["t"], 0)):
        hits = [(s, f) for s, f in fr if sel(row[s])]
        if hits:
            pick[title] = hits[k]
    pick["saturation (end of the run)"] = fr[-1]
    shots = {title: snapshot(d, step, files, row) for title, (step, files) in pick.items()}
    panels = [(f"{title}: ε = {d['strain'][i]:.4f}, N_seg = {int(n[i])}, broken bulk = {int(bb[i])}, broken "
               f"interface = {int(d['broken_interface'][i])}", bonds, xc) for title, (i, bonds, xc, _) in shots.items()]
    fig_strips(panels, 3, f"n_x = {run.nx}, n_y = {run.ny}, m = {run.m:g}, a_i = {run.ai:g}, seed {run.seed}: broken "
               "bulk bonds red, broken interface bonds blue, segmentation cracks ▼; the ply in 3 strips, deformed "
               "positions", path_snap)
    for title, (i, bonds, xc, _) in shots.items():
        if title.startswith("quasi"):
            fig_stress(run, d, i, bonds, xc, path_stress)
    return {title: shot[3] for title, shot in shots.items()}


def fig_stress(run, d, i, bonds, xc, path):
    """fig9_stress.png: the left third of the ply, intact inclined bulk bonds coloured by their strain, and the
    profile of their mean strain per half-column along the whole ply (seed Fig. 9 d)."""
    pts, conn, arr = bonds
    a, b = pts[conn[:, 0]], pts[conn[:, 1]]
    intact = ~arr["broken"].astype(bool) & (arr["type"] == 0) & (np.abs(a[:, 0] - b[:, 0]) > 0.3)
    hi = float(f"{np.percentile(arr['strain'][intact], 99.5):.2g}")
    norm = BoundaryNorm(np.linspace(0.0, hi, 9), 256)  # 8 levels: small PNG
    xl, yl, ratio = strips_of(pts, 2, part=1 / 3)
    fig, axs = strip_axes([(ratio, True), (ratio, False), (0.012, False), (0.13, True)], top=0.1, bottom=0.4)
    for ax, x in zip(axs, xl):
        draw_ply(ax, bonds, x, yl, xc, color_strain=norm)
    xm = 0.5 * (a[:, 0] + b[:, 0])
    xr = 0.5 * (arr["x_ref"][conn[:, 0]] + arr["x_ref"][conn[:, 1]]) if "x_ref" in arr else xm
    col = np.round(xr / (np.sqrt(3) / 4)).astype(int)
    cs, pa = np.unique(col[intact]), axs[-1]
    pa.plot([xm[intact & (col == k)].mean() for k in cs], [arr["strain"][intact & (col == k)].mean() for k in cs],
            lw=0.6, color="k")
    for x in xc:
        pa.axvline(x, color="red", lw=0.5, alpha=0.6)
    pa.set(xlim=(pts[:, 0].min() - 0.5, pts[:, 0].max() + 0.5), ylim=(0, None))
    pa.tick_params(labelsize=6, length=2, pad=1)
    pa.set_ylabel("mean strain", fontsize=7)
    pa.set_title("mean strain of the intact inclined bulk bonds per half-column along the whole ply (red: "
                 "segmentation cracks); the strain recovers between the cracks", fontsize=8, pad=4)
    cb = fig.colorbar(ScalarMappable(norm=norm, cmap="viridis"), cax=axs[2], orientation="horizontal")
    cb.set_ticks(np.linspace(0.0, hi, 5))
    cb.ax.xaxis.set_major_formatter(FormatStrFormatter("%.4f"))
    cb.ax.tick_params(labelsize=7)
    axs[0].set_title(f"colour: strain of the intact inclined bulk bonds (bar below), ε = {d['strain'][i]:.4f}, "
                     f"N_seg = {int(d['segmentation_cracks'][i])} (n_x = {run.nx}, n_y = {run.ny}, seed {run.seed}); "
                     "broken bonds red/blue; the left third of the ply", fontsize=8, pad=7)
    study.save(fig, path, 100, tight=False)


def fig9_thick(items, path):
    """fig9_thick.png: the saturation pattern (the last frame) of the thick plies, items = [(run, columns)]."""
    shots = {}
    for run, d in items:
        fr, row = frames_of(d)
        shots[run] = snapshot(d, *fr[-1], row)
    fig_strips([(f"n_x = {run.nx}, n_y = {run.ny}, m = {run.m:g}, a_i = {run.ai:g}, seed {run.seed}, end of the run "
                 f"(saturated): ε = {info['strain']:.4f}, N_seg = {info['segmentation_cracks']}, broken bulk = "
                 f"{info['broken_bulk']}; 2 strips; broken bulk bonds red, interface blue", bonds, xc)
                for run, (_, bonds, xc, info) in shots.items()], 2, "", path)
    return {f"n_y = {run.ny}": shot[3] for run, shot in shots.items()}


# --------------------------------------------------------------------------- main

def markdown(summ):
    """The study's sections of summary.md."""
    f = study.fmt_stats
    L = ["Values are mean ± std (number of realisations). Sizes: " + summ["sizes"], "",
         "## Fig. 7: scaling exponents of ⟨L⟩", "", summ["regime_rule"], ""]
    L += study.md_table(["curve", "c", "α (sparse)", "β (dense)", "α/(α+2)"],
                        [[lab, c if c != "breakpoint" else f"best split (⟨L⟩/t there: {f(s['break_L_over_t'], 3)})",
                          f(s["alpha"], 3), f(s["beta"], 3), f(s["alpha_over_alpha_plus_2"], 3)]
                         for lab, byc in summ["fig7_fits"].items() for c, s in byc.items()]) + [""]
    for name, title in (("fig7", "Fig. 7 runs"), ("ai", "Sweep a_i"), ("m", "Sweep m"), ("ny", "Sweep n_y"),
                        ("ny50", "n_y = 50")):
        if name in summ["table"]:
            L += [f"## {title}", ""] + study.metric_table(
                "set", [(r["label"], r) for r in summ["table"][name]], [("nx", "n_x")] + COLS,
                lambda v: f(v) if isinstance(v, dict) else str(v),
                last=("stop", lambda r: ", ".join(f"{k}: {v}" for k, v in r["stop_reasons"].items())))
    return L


def main():
    """The command line: runs, figures, summary; exit status 1 if a run failed."""
    ap = study.parser(__doc__, "build/study-transverse_ply", "small sizes (n_x 200 and 100), 2 seeds: a few minutes",
                      jobs=os.cpu_count() or 1)
    ap.add_argument("--seeds", type=int, default=None, help="realisations per parameter set (default 4, quick 2)")
    ap.add_argument("--full-seeds", action="store_true", help="give the thick plies all seeds too (long)")
    ap.add_argument("--threads", type=int, default=1, help="kernel threads of each run (default 1)")
    ap.add_argument("--regime-c", type=float, default=3.0, help="sparse/dense boundary <L> = c t (default 3)")
    ap.add_argument("--ny50", action="store_true",
                    help="add one n_x 400 (quick 100), n_y 50 run for the thick snapshot")
    args = ap.parse_args()
    args.seeds = args.seeds or (2 if args.quick else 4)
    s, groups, c = study.Study(args, ROOT, "docs/models/transverse_ply"), plan(args), args.regime_c
    runs = {r.key: r for entries in groups.values() for _, _, rs in entries for r in rs}
    s.run(runs.values(), threads=args.threads)
    data, metrics = {}, {}
    for key, r in runs.items():
        if s.result(r) is not None:
            data[key] = load(s.result(r))
            metrics[key] = {**run_metrics(data[key], c), "run_folder": s.rel(s.runs_dir / key), "seed": r.seed}
    run_checks(s, metrics)
    s.draw("fig7_scaling.png", fig7, groups["fig7"], data, metrics, c)
    fig7_fits = {}
    for label, _, rs in groups["fig7"]:
        ms = [metrics[r.key] for r in rs if r.key in metrics]
        fig7_fits[label] = {**{f"{cc:g}": fit_stats(ms, cc) for cc in sorted({2.0, 3.0, 4.0, c})},
                            "breakpoint": breakpoint_stats(ms)}
    table = sweep_table(groups, metrics)
    s.draw("fig8_segments.png", fig8, groups, data)
    s.draw("fig8_parameters.png", fig8_params, table)
    s.draw("fig8_delamination.png", fig8_delam, groups, data, table)
    s.draw("fig10_damage.png", fig10, groups, data)
    snap, thin = {}, groups["fig7"][0][2][0]
    if thin.key in data:
        snap["thin"] = s.draw(["fig9_snapshots.png", "fig9_stress.png"], fig9, thin, data[thin.key], c)
    thick = [(r, data[r.key]) for r in (groups[n][-1][2][0] for n in ("ny", "ny50") if n in groups)
             if r.vtk_every and r.key in data]
    if thick:
        snap["thick"] = s.draw("fig9_thick.png", fig9_thick, thick)
    nxb, nxs = groups["fig7"][0][2][0].nx, groups["ai"][0][2][0].nx
    summ = {"scene": SCENE, "runs": len(runs), "fig7_fits": fig7_fits, "table": table, "snapshots": snap,
            "per_run": metrics, "regime_rule": REGIME_RULE.format(c=c),
            "sizes": (f"Fig. 7 curves and snapshots n_x = {nxb}; sweeps n_x = {nxs} (ply length n_x √3/2, thickness "
                      f"t = n_y); seeds 1..{args.seeds} (thick plies fewer unless --full-seeds, see the seeds of each "
                      "row in summary.json).")}
    return s.finish("Transverse ply study", summ, markdown(summ), ok="every run completed, every load step relaxed, "
                    "every run stopped by saturation or delamination")


if __name__ == "__main__":
    sys.exit(main())
