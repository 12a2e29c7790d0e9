#!/usr/bin/python3
"""Parameter study of the transverse ply model (docs/models/transverse_ply.md, seed
Figs. 7-10).

Runs scenes/transverse_ply.yaml with several realisations (seeds) per parameter set on the
Python module (fracdem.study: worker processes), then draws the figures and writes
summary.json / summary.md:

  fig7_scaling.png        N_seg and <L> against strain (log-log), n_y = 10 and 20, with
                          power laws fitted in the sparse and dense regimes and the
                          prediction beta = alpha/(alpha+2) of seed Eq. 12 (seed Fig. 7)
  fig8_segments.png       crack density N_seg t/L against strain for the a_i, m and n_y
                          sweeps (seed Fig. 8 b-d)
  fig8_parameters.png     first-segmentation strain and saturation spacing <L>_sat/t per
                          parameter value
  fig8_delamination.png   delaminated interface share against strain, and micro-
                          delamination length at the end, per a_i
  fig10_damage.png        damage d = E_eff/E_0 against strain for several m (seed Fig. 10)
  fig9_snapshots.png      broken bonds of one full-size run at four strains (seed Fig. 9 c-f)
  fig9_stress.png         bond strain in the quasi-periodic state (seed Fig. 9 d)
  fig9_thick.png          saturation pattern of a thick ply (seed Fig. 9 b)

Run it from the repository: /usr/bin/python3 scripts/study_transverse_ply.py [--quick].
If `import fracdem` fails, the module is taken from <repo>/build/release/python (built by
scripts/build). --fracdem RUNNER runs the runner's command line instead of the module.

Sizes of the default study (35 min on 2 cores, 49 runs): the Fig. 7 curves and the
snapshots use the paper's length n_x = 800; the sweeps use n_x = 400. The expensive
thick plies get fewer seeds (n_x = 800, n_y = 20: at most 3; n_y = 40: at most 2)
unless --full-seeds. --ny50 adds one n_x = 400, n_y = 50 run for the thick snapshot
(20 min or more on its own; alone it can use --jobs 1 --threads 2). --quick uses n_x = 200 (Fig. 7) and n_x = 100 (sweeps), 2 seeds.

Regimes of the fit (documented rule, --regime-c, default 3): the events are the load
steps at which N_seg grows, with <L> = L/(N_seg+1) after the step. Sparse
(uncorrelated) regime: from the first segmentation crack while <L> >= c t (t the ply
thickness); dense (correlated) regime: the events with <L> < c t up to the last new
crack (saturation). Each regime is fitted per realisation by least squares of
log <L> against log strain, <L> ~ strain^-alpha (sparse), strain^-beta (dense); a
regime with fewer than 3 events gives no fit. The summary also gives the exponents for
c = 2 and 4, and for the "best split": per realisation, the split of the events into two
power laws (at least 3 events each) with the least summed squared residuals of log <L>.

Runs: OUT/runs/<key>/; a folder that holds a completed run.json of the same resolved scene
is not run again, any other is cleared and run again. OUT/history.json records every
call's run phase. Mean curves: each run's observables are a step function of the strain;
after a run stops (saturated or delaminated) its last values are held.
"""

import math
import os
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
from fracdem.study import plt
import matplotlib  # noqa: E402
import matplotlib.ticker  # noqa: E402,F401
from matplotlib.collections import LineCollection  # noqa: E402

SCENE = "scenes/transverse_ply.yaml"
STRAIN_STEP = 5.0e-5  # quasi_static.strain_step of the scene
BASE_M, BASE_AI = 4.0, 3.0
NO_VTK = 10**9  # output[1].every for runs that need no VTK frames
COLORS = plt.rcParams["axes.prop_cycle"].by_key()["color"]
SWEEP_TITLES = {"ai": "interface strength a_i (m = 4, n_y = 10)", "m": "Weibull shape m (a_i = 3, n_y = 10)",
                "ny": "thickness n_y (m = 4, a_i = 3)"}
KEYS = ["eps_first_break", "eps_first_segmentation", "broken_bulk_before_first", "clusters_before_first",
        "eps_last_new_crack", "n_seg_end", "spacing_end_over_t", "density_end", "delaminated_fraction_end",
        "micro_delamination_end_over_t", "damage_end", "max_damage_drop", "eps_d09", "eps_d05", "d_transition_width",
        "broken_bulk_per_crack_row", "crack_tilt_over_t", "wall_seconds", "unrelaxed_load_steps", "max_relax_steps",
        "eps_delamination_5pc", "spacing_at_eps002_over_t", "density_at_eps002"]
COLS = [("eps_first_break", "ε first break"), ("eps_first_segmentation", "ε first segm."),
        ("broken_bulk_before_first", "broken bulk before 1st segm."), ("eps_last_new_crack", "ε last new crack"),
        ("n_seg_end", "N_seg end"), ("spacing_end_over_t", "⟨L⟩/t end"), ("density_end", "N_seg t/L end"),
        ("spacing_at_eps002_over_t", "⟨L⟩/t at ε=0.02"), ("eps_delamination_5pc", "ε delam. 5 %"),
        ("delaminated_fraction_end", "delam. share end"), ("micro_delamination_end_over_t", "(d1+d2)/t end"),
        ("eps_d09", "ε(d=0.9)"), ("d_transition_width", "ε(d=0.5)−ε(d=0.9)"), ("max_damage_drop", "max Δd one step"),
        ("broken_bulk_per_crack_row", "broken bulk/(N_seg t)"), ("crack_tilt_over_t", "|x_top−x_bot|/t"),
        ("wall_seconds", "run s")]


def rel(p):
    """A path relative to the repository root where possible (for the summary)."""
    return study.rel(p, ROOT)


# ---------------------------------------------------------------------------- runs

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
    """Groups of runs: name -> list of (label, value, [Ply per seed])."""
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
    by_step = {}  # load step -> the cracks recorded there
    for r in study.rows(run.tables.get("cracks", {})):
        by_step.setdefault(int(r["load_step"]), []).append(r)
    d["cracks"] = by_step
    d["final_cracks"] = by_step[max(by_step)] if by_step else []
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
        if len(idx) >= 3 and np.ptp(np.log(eps[idx])) > 0:
            slope, icpt = np.polyfit(np.log(eps[idx]), np.log(lm[idx]), 1)
            out[name] = {"exponent": -slope, "log_prefactor": icpt, "eps_range": [eps[idx[0]], eps[idx[-1]]], "events": len(idx)}
        else:
            out[name] = None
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
    """The numbers of one realisation for the summary."""
    eps, n, lm, t = d["strain"], d["segmentation_cracks"], d["mean_segment_length"], d["t"]
    bb, dmg, info = d["broken_bulk"], d["damage"], d["run"]
    first = np.nonzero(n >= 1)[0]
    i1 = first[0] if len(first) else None
    ev, fb = events(d), np.nonzero(bb > 0)[0]

    def first_eps(sel):
        k = np.nonzero(sel)[0]
        return float(eps[k[0]]) if len(k) else float("nan")

    m = {"stop_reason": info.get("stop_reason", ""), "wall_seconds": info.get("wall_seconds", float("nan")),
         "particles": info.get("particles"), "steps": info.get("steps"),
         "unrelaxed_load_steps": int(np.sum(d["relaxed"] == 0)), "max_relax_steps": int(np.max(d["relax_steps"])),
         "eps_end": float(eps[-1]), "eps_first_break": float(eps[fb[0]]) if len(fb) else float("nan"),
         "eps_first_segmentation": float(eps[i1]) if i1 is not None else float("nan"),
         # micro cracks just before the first segmentation crack
         "broken_bulk_before_first": float(bb[i1 - 1]) if i1 else float("nan"),
         "clusters_before_first": float(d["crack_clusters"][i1 - 1]) if i1 else float("nan"),
         "eps_last_new_crack": float(eps[ev[-1]]) if len(ev) else float("nan"),
         "n_seg_end": float(n[-1]), "spacing_end_over_t": float(lm[-1] / t), "density_end": float(n[-1] * t / d["L"]),
         "delaminated_fraction_end": float(d["delaminated_fraction"][-1]),
         "micro_delamination_end_over_t": float((d["delamination_d1"][-1] + d["delamination_d2"][-1]) / t),
         "damage_end": float(dmg[-1]), "max_damage_drop": float(np.max(-np.diff(dmg))) if len(dmg) > 1 else float("nan")}
    m["eps_d09"], m["eps_d05"] = first_eps(dmg <= 0.9), first_eps(dmg <= 0.5)  # the window of the stiffness loss
    m["eps_delamination_5pc"] = first_eps(d["delaminated_fraction"] >= 0.05)  # 5 % of an interface broken
    j = min(np.searchsorted(eps, 0.02 + 1e-12, side="right") - 1, len(eps) - 1)  # held after the end
    m["spacing_at_eps002_over_t"] = float(lm[j] / t)
    m["density_at_eps002"] = float(n[j] * t / d["L"])
    m["d_transition_width"] = m["eps_d05"] - m["eps_d09"]
    # crack path proxies at the end: broken bulk bonds per crack and fibre row, tilt of the cracks
    m["broken_bulk_per_crack_row"] = float(bb[-1] / (n[-1] * t)) if n[-1] > 0 else float("nan")
    tilt = [abs(float(r["x_top"]) - float(r["x_bottom"])) / t for r in d["final_cracks"]]
    m["crack_tilt_over_t"] = float(np.mean(tilt)) if tilt else float("nan")
    for cc in sorted({2.0, 3.0, 4.0, c}):
        m[f"fit_c{cc:g}"] = fit_regimes(d, cc)
    m["fit_breakpoint"] = fit_breakpoint(d)
    return m


def fit_stats(metrics, c):
    """The exponents of one c over the realisations."""
    a = [mm[f"fit_c{c:g}"]["sparse"]["exponent"] if mm[f"fit_c{c:g}"]["sparse"] else None for mm in metrics]
    b = [mm[f"fit_c{c:g}"]["dense"]["exponent"] if mm[f"fit_c{c:g}"]["dense"] else None for mm in metrics]
    return {"alpha": study.stats(a), "beta": study.stats(b),
            "alpha_over_alpha_plus_2": study.stats([x / (x + 2) if x is not None else None for x in a])}


def breakpoint_stats(metrics):
    """The best-split exponents over the realisations."""
    f = [mm["fit_breakpoint"] for mm in metrics if mm["fit_breakpoint"]]
    a = [x["alpha"] for x in f]
    return {"alpha": study.stats(a), "beta": study.stats([x["beta"] for x in f]),
            "alpha_over_alpha_plus_2": study.stats([x / (x + 2) for x in a]),
            "break_L_over_t": study.stats([x["break_L_over_t"] for x in f]), "break_eps": study.stats([x["break_eps"] for x in f])}


def sweep_table(groups, metrics, keys):
    """Per group, one row per parameter value: the stats of each key over its realisations."""
    tab = {}
    for name in [k for k in ("ai", "m", "ny", "ny50", "fig7") if k in groups]:
        tab[name] = []
        for label, value, runs in groups[name]:
            ms = [metrics[r.key] for r in runs if r.key in metrics]
            row = {"label": label, "value": value, "nx": runs[0].nx, "ny": runs[0].ny, "m": runs[0].m, "ai": runs[0].ai,
                   "seeds": [r.seed for r in runs], "runs_analysed": len(ms)}
            row.update({k: study.stats([mm[k] for mm in ms]) for k in keys})
            reasons = {}
            for mm in ms:
                r = mm["stop_reason"].split(" at ")[0].split(" (")[0]
                reasons[r] = reasons.get(r, 0) + 1
            row["stop_reasons"] = reasons
            tab[name].append(row)
    return tab


def ensemble(runs, data):
    """The columns of the completed runs and their strain grid."""
    ds = [data[r.key] for r in runs if r.key in data]
    return ds, (study.step_grid(ds, STRAIN_STEP) if ds else None)


# ------------------------------------------------------------------------ figures

def fig7(entries, data, metrics, c, path):
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(10, 4.2))
    for k, (label, ny, runs) in enumerate(entries):
        ds, g = ensemble(runs, data)
        if not ds:
            continue
        col = COLORS[k]
        x = g[1:]
        study.band(a1, x, study.step_curves(ds, "segmentation_cracks", g)[:, 1:], f"{label} ({len(ds)} runs)", col, log=True)
        study.band(a2, x, study.step_curves(ds, "mean_segment_length", g)[:, 1:], f"{label}", col, log=True)
        ms = [metrics[r.key] for r in runs if r.key in metrics]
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
        a2.axhline(c * ds[0]["t"], color=col, lw=0.6, ls="--")
        txt = (f"{label}: α = {fs['alpha']['mean']:.2f} ± {fs['alpha']['std']:.2f}, β = {fs['beta']['mean']:.2f} ± "
               f"{fs['beta']['std']:.2f}, α/(α+2) = {fs['alpha_over_alpha_plus_2']['mean']:.2f} ± "
               f"{fs['alpha_over_alpha_plus_2']['std']:.2f}")
        a1.text(0.98, 0.03 + 0.06 * k, txt, transform=a1.transAxes, fontsize=7, color=col, ha="right")
    for a in (a1, a2):
        a.set_xscale("log")
        a.set_yscale("log")
        a.xaxis.set_major_locator(matplotlib.ticker.FixedLocator([3e-3, 5e-3, 1e-2, 2e-2, 3e-2]))
        a.xaxis.set_major_formatter(matplotlib.ticker.FormatStrFormatter("%g"))
        a.xaxis.set_minor_formatter(matplotlib.ticker.NullFormatter())
        a.set_xlabel("strain ε")
        a.grid(True, which="both", lw=0.3, alpha=0.5)
    a1.set_ylabel("segmentation cracks N_seg")
    a2.set_ylabel("mean segment length ⟨L⟩")
    a1.legend(fontsize=8, loc="upper left")
    a2.legend(fontsize=8, loc="upper right")
    a2.set_title(f"fits (solid), Eq. 12 prediction (dotted); dashed: ⟨L⟩ = {c:g} t", fontsize=9)
    a1.set_title(f"n_x = {entries[0][2][0].nx}, m = 4, a_i = 3, mean ± 1 std", fontsize=9)
    a1.set_xlim(left=3e-3)
    a2.set_xlim(left=3e-3)
    study.save(fig, path, 100)


def fig8(groups, data, path):
    names = [k for k in ("ai", "m", "ny") if k in groups]
    fig, axs = plt.subplots(1, len(names), figsize=(4.2 * len(names), 3.8), squeeze=False)
    for ax, name in zip(axs[0], names):
        for k, (label, _, runs) in enumerate(groups[name]):
            ds, g = ensemble(runs, data)
            if ds:
                y = np.array([c * d["t"] / d["L"] for c, d in zip(study.step_curves(ds, "segmentation_cracks", g), ds)])
                study.band(ax, g, y, f"{label} ({len(ds)})", COLORS[k % len(COLORS)])
        ax.set_title(SWEEP_TITLES[name], fontsize=9)
        ax.set_xlabel("strain ε")
        ax.set_ylabel("N_seg t / L")
        study.grid(ax)
        ax.legend(fontsize=7)
    fig.suptitle(f"segmentation crack density, n_x = {groups['ai'][0][2][0].nx}, mean ± 1 std", fontsize=10)
    study.save(fig, path, 100)


def fig8_params(table, path):
    names = [k for k in ("ai", "m", "ny") if k in table]
    fig, axs = plt.subplots(2, len(names), figsize=(4.0 * len(names), 6.0), squeeze=False)
    for j, name in enumerate(names):
        rows = table[name]
        x = np.array([r["value"] for r in rows], float)
        logx = name in ("ai", "m")
        for i, (key, lab) in enumerate((("eps_first_segmentation", "first segmentation strain"),
                                        ("spacing_end_over_t", "⟨L⟩/t at the end (saturation)"))):
            ax = axs[i, j]
            mu = np.array([r[key]["mean"] for r in rows])
            ax.errorbar(x, mu, yerr=np.array([r[key]["std"] for r in rows]), fmt="o-", capsize=3)
            if key == "eps_first_segmentation":
                ax.plot(x, np.array([r["eps_first_break"]["mean"] for r in rows]), "s--", ms=4, color="gray", label="first broken bond")
                ax.legend(fontsize=7)
            if logx:
                ax.set_xscale("log", base=2)
            ax.set_xlabel({"ai": "a_i", "m": "m", "ny": "n_y"}[name])
            ax.set_ylabel(lab)
            study.grid(ax)
            if key == "spacing_end_over_t":
                s2 = [r["spacing_at_eps002_over_t"] for r in rows]
                ax.errorbar(x * (1.04 if logx else 1) + (0 if logx else 0.6), np.array([s["mean"] for s in s2]),
                            yerr=np.array([s["std"] for s in s2]), fmt="s--", ms=4, capsize=2, color="gray", label="at ε = 0.02")
                ax.legend(fontsize=7)
                for xv, mv, r in zip(x, mu, rows):
                    if "delaminated_fraction" in r["stop_reasons"]:
                        ax.annotate("delam.", (xv, mv), textcoords="offset points", xytext=(3, 3), fontsize=7)
        axs[0, j].set_title(SWEEP_TITLES[name], fontsize=9)
    study.save(fig, path, 100)


def fig8_delam(groups, data, table, path):
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(10, 3.8))
    for k, (label, _, runs) in enumerate(groups["ai"]):
        ds, g = ensemble(runs, data)
        if ds:
            study.band(a1, g, study.step_curves(ds, "delaminated_fraction", g), label, COLORS[k % len(COLORS)])
    a1.set_xlabel("strain ε")
    a1.set_ylabel("delaminated share of the interface (larger side)")
    study.grid(a1)
    a1.legend(fontsize=7)
    rows = table["ai"]
    x = [r["value"] for r in rows]
    for key, lab, mk in (("micro_delamination_end_over_t", "(d1+d2)/t at the crack roots", "o-"),
                         ("delaminated_fraction_end", "delaminated share", "s--")):
        a2.errorbar(x, [r[key]["mean"] for r in rows], yerr=[r[key]["std"] for r in rows], fmt=mk, capsize=3, label=lab)
    a2.set_xscale("log", base=2)
    a2.set_xlabel("a_i")
    a2.set_ylabel("at the end of the run")
    study.grid(a2)
    a2.legend(fontsize=8)
    fig.suptitle("delamination against the interface strength (m = 4, n_y = 10, mean ± 1 std)", fontsize=10)
    study.save(fig, path, 100)


def fig10(groups, data, path):
    fig, ax = plt.subplots(figsize=(5.5, 4))
    for k, (label, _, runs) in enumerate(groups["m"]):
        ds, g = ensemble(runs, data)
        if ds:
            study.band(ax, g, study.step_curves(ds, "damage", g), f"{label} ({len(ds)})", COLORS[k % len(COLORS)])
    ax.set_xlabel("strain ε")
    ax.set_ylabel("d = E_eff / E_0")
    ax.set_ylim(0, 1.05)
    study.grid(ax)
    ax.legend(fontsize=8)
    ax.set_title(f"stiffness loss, n_x = {groups['m'][0][2][0].nx}, n_y = 10, a_i = 3, mean ± 1 std", fontsize=9)
    study.save(fig, path, 100)


# ---------------------------------------------------------------------- snapshots

def read_bonds(files):
    """Current positions, bond end points, cell arrays and (from the particles frame) reference x of the points."""
    f = study.read_frame(files, "bonds")
    pts, conn = f.points[:, :2], f.lines
    arr = {n: f.cell_data[n] for n in ("type", "strain", "broken")}
    if "particles" in files:  # the bonds file holds the particles' points in the particles' order
        q = study.read_frame(files, "particles")
        if len(q.points) == len(pts):
            arr["x_ref"] = pts[:, 0] - q.point_data["displacement"][:, 0]
    return pts, conn, arr


def crack_x(d, i):
    """The x of the segmentation cracks at row i."""
    return [float(r["x"]) for r in d["cracks"].get(int(d["load_step"][i]), [])]


def mark_cracks(ax, pts, arr, xs, ylim):
    """Small triangles above the ply at the segmentation cracks (reference x mapped to the current x)."""
    if "x_ref" not in arr or not xs:
        return
    o = np.argsort(arr["x_ref"], kind="stable")
    xc = np.interp(np.array(xs, float), arr["x_ref"][o], pts[o, 0])
    lo, hi = ax.get_xlim()
    k = (xc >= lo) & (xc <= hi)
    ax.plot(xc[k], np.full(k.sum(), ylim[1] + 0.4), "v", ms=4, color="k", clip_on=False)


def draw_ply(ax, pts, conn, arr, xlim, ylim, color_strain=None, xs=None):
    """Broken bonds over the ply (light band between the rails), or every intact bulk bond coloured by its strain."""
    a, b = pts[conn[:, 0]], pts[conn[:, 1]]
    xm = 0.5 * (a[:, 0] + b[:, 0])
    inwin = (xm >= xlim[0] - 1) & (xm <= xlim[1] + 1)
    broken = arr["broken"].astype(bool)
    iface = arr["type"] == 1
    segs = np.stack([a, b], axis=1)
    if color_strain is not None:
        # the inclined bulk bonds: they carry the load along x (the bonds along y are contracted)
        intact = inwin & ~broken & ~iface & (np.abs(a[:, 0] - b[:, 0]) > 0.3)
        lc = LineCollection(segs[intact], cmap="viridis", norm=color_strain, lw=0.9, antialiaseds=False)
        lc.set_array(arr["strain"][intact])
        ax.add_collection(lc)
    else:
        ax.axhspan(ylim[0] + 0.5, ylim[1] - 0.5, color="0.9", lw=0)
    ax.add_collection(LineCollection(segs[inwin & broken & ~iface], colors="red", lw=0.9, antialiaseds=False))
    ax.add_collection(LineCollection(segs[inwin & broken & iface], colors="blue", lw=0.9, antialiaseds=False))
    ax.set_xlim(*xlim)
    ax.set_ylim(*ylim)
    ax.set_yticks([])
    ax.tick_params(labelsize=6, length=2, pad=1)
    mark_cracks(ax, pts, arr, xs or [], ylim)


def strip_axes(specs, width=11.0, top=0.3, bottom=0.1):
    """Axes of true aspect stacked top to bottom: specs = [(dy/dx, has_title)]; returns fig, axes."""
    aw, tick, head = width - 0.45, 0.2, 0.27
    hs = [aw * r for r, _ in specs]
    total = top + bottom + sum(h + tick + (head if t else 0.0) for h, (_, t) in zip(hs, specs))
    fig = plt.figure(figsize=(width, total))
    y, axs = total - top, []
    for h, (_, t) in zip(hs, specs):
        y -= (head if t else 0.0) + h
        axs.append(fig.add_axes([0.3 / width, y / total, aw / width, h / total]))
        y -= tick
    return fig, axs


def strips_of(pts, n):
    """n equal windows along x of the current positions, and the common y range."""
    e = np.linspace(pts[:, 0].min() - 0.5, pts[:, 0].max() + 0.5, n + 1)
    return list(zip(e[:-1], e[1:])), (pts[:, 1].min() - 0.6, pts[:, 1].max() + 0.6)


def frames_of(d):
    """The run's (step, frame files) with a row in the observables, and the row of each step."""
    row = {int(s): i for i, s in enumerate(d["step"].astype(np.int64))}
    return [(s, f) for s, f in study.frames_by_step(d["result"]) if s in row], row


def pick_frames(d, c):
    """The four snapshot frames of seed Fig. 9 c-f: title -> (step, frame files)."""
    fr, row = frames_of(d)
    n, lm, bb, t = d["segmentation_cracks"], d["mean_segment_length"], d["broken_bulk"], d["t"]
    pick = {}
    pre = [(s, b) for s, b in fr if n[row[s]] == 0 and bb[row[s]] > 0]
    if pre:
        pick["micro cracks before the first segmentation crack"] = pre[-1]
    first = [(s, b) for s, b in fr if n[row[s]] >= 1]
    if first:
        pick["first segmentation crack"] = first[0]
    per = [(s, b) for s, b in fr if lm[row[s]] < c * t]
    if per:
        pick["quasi-periodic pattern (⟨L⟩ < %g t)" % c] = per[0]
    pick["saturation (end of the run)"] = fr[-1]
    return pick, row


def fig9(run, d, c, path_snap, path_stress, nstrips=3):
    pick, row = pick_frames(d, c)
    info = {}
    loaded = [(title, step, bf["bonds"][1], read_bonds(bf)) for title, (step, bf) in pick.items()]
    xl, yl = strips_of(loaded[-1][3][0], nstrips)
    ratio = (yl[1] - yl[0]) / (xl[0][1] - xl[0][0])
    fig, axs = strip_axes([(ratio, j == 0) for _ in loaded for j in range(nstrips)], top=0.35)
    k = 0
    for title, step, bf, (pts, conn, arr) in loaded:
        i = row[step]
        head = (f"{title}: ε = {d['strain'][i]:.4f}, N_seg = {int(d['segmentation_cracks'][i])}, "
                f"broken bulk = {int(d['broken_bulk'][i])}, broken interface = {int(d['broken_interface'][i])}")
        info[title] = {"strain": float(d["strain"][i]), "step": step, "file": rel(bf),
                       "segmentation_cracks": int(d["segmentation_cracks"][i]), "broken_bulk": int(d["broken_bulk"][i])}
        for j, x in enumerate(strips_of(pts, nstrips)[0]):
            draw_ply(axs[k], pts, conn, arr, x, yl, xs=crack_x(d, i))
            if j == 0:
                axs[k].set_title(head, fontsize=8, loc="left", pad=7)
            k += 1
    fig.suptitle(f"n_x = {run.nx}, n_y = {run.ny}, m = {run.m:g}, a_i = {run.ai:g}, seed {run.seed}: broken bulk bonds red, "
                 f"broken interface bonds blue, segmentation cracks ▼; the ply in {nstrips} strips, deformed positions", fontsize=8, y=0.995)
    study.save(fig, path_snap, 100, tight=False)
    # bond strain in the quasi-periodic state (seed Fig. 9 d)
    per = [(t_, s_, b_, v_) for t_, s_, b_, v_ in loaded if t_.startswith("quasi")]
    if per:
        _, step, bf, (pts, conn, arr) = per[0]
        i = row[step]
        a_, b_ = pts[conn[:, 0]], pts[conn[:, 1]]
        intact = ~arr["broken"].astype(bool) & (arr["type"] == 0) & (np.abs(a_[:, 0] - b_[:, 0]) > 0.3)
        hi = float(f"{np.percentile(arr['strain'][intact], 99.5):.2g}")
        norm = matplotlib.colors.BoundaryNorm(np.linspace(0.0, hi, 9), 256)  # 8 levels: small PNG
        ns = 2
        xl, yl = strips_of(pts, 3 * ns)
        xl = xl[:ns]  # the left third, larger
        ratio2 = (yl[1] - yl[0]) / (xl[0][1] - xl[0][0])
        fig, axs = strip_axes([(ratio2, j == 0) for j in range(ns)] + [(0.012, False), (0.13, True)], top=0.1, bottom=0.4)
        xs = crack_x(d, i)
        for ax, x in zip(axs, xl):
            draw_ply(ax, pts, conn, arr, x, yl, color_strain=norm, xs=xs)
        # profile: mean strain of the intact inclined bulk bonds per fibre column, the whole ply
        pa = axs[-1]
        xm = 0.5 * (a_[:, 0] + b_[:, 0])
        col = np.round((0.5 * (arr["x_ref"][conn[:, 0]] + arr["x_ref"][conn[:, 1]])) / (np.sqrt(3) / 4)).astype(int) \
            if "x_ref" in arr else np.round(xm / (np.sqrt(3) / 4)).astype(int)
        cs = np.unique(col[intact])
        prof = np.array([arr["strain"][intact & (col == k)].mean() for k in cs])
        xpos = np.array([xm[intact & (col == k)].mean() for k in cs])
        pa.plot(xpos, prof, lw=0.6, color="k")
        pa.set_xlim(pts[:, 0].min() - 0.5, pts[:, 0].max() + 0.5)
        pa.set_ylim(bottom=0)
        pa.tick_params(labelsize=6, length=2, pad=1)
        pa.set_ylabel("mean strain", fontsize=7)
        if "x_ref" in arr:
            o = np.argsort(arr["x_ref"], kind="stable")
            for xc in np.interp(np.array(xs, float), arr["x_ref"][o], pts[o, 0]):
                pa.axvline(xc, color="red", lw=0.5, alpha=0.6)
        pa.set_title("mean strain of the intact inclined bulk bonds per half-column along the whole ply (red: segmentation "
                     "cracks); the strain recovers between the cracks", fontsize=8, loc="left", pad=4)
        cb = fig.colorbar(matplotlib.cm.ScalarMappable(norm=norm, cmap="viridis"), cax=axs[ns], orientation="horizontal")
        cb.set_ticks(np.linspace(0.0, hi, 5))
        cb.ax.xaxis.set_major_formatter(matplotlib.ticker.FormatStrFormatter("%.4f"))
        cb.ax.tick_params(labelsize=7)
        axs[0].set_title(f"colour: strain of the intact inclined bulk bonds (bar below), ε = {d['strain'][i]:.4f}, N_seg = "
                         f"{int(d['segmentation_cracks'][i])} (n_x = {run.nx}, n_y = {run.ny}, seed {run.seed}); "
                         f"broken bonds red/blue; the left third of the ply", fontsize=8, loc="left", pad=7)
        study.save(fig, path_stress, 100, tight=False)
    return info


def fig9_thick(items, path, nstrips=2):
    """Saturation pattern of the thick plies: items = [(run, data)]."""
    loaded = []
    for run, d in items:
        fr, row = frames_of(d)
        step, bf = fr[-1]
        loaded.append((run, d, row[step], bf["bonds"][1], read_bonds(bf)))
    specs = []
    for _, _, _, _, (pts, _, _) in loaded:
        xl, yl = strips_of(pts, nstrips)
        specs += [((yl[1] - yl[0]) / (xl[0][1] - xl[0][0]), j == 0) for j in range(nstrips)]
    fig, axs = strip_axes(specs)
    info, k = {}, 0
    for run, d, i, bf, (pts, conn, arr) in loaded:
        xl, yl = strips_of(pts, nstrips)
        for j, x in enumerate(xl):
            draw_ply(axs[k + j], pts, conn, arr, x, yl, xs=crack_x(d, i))
        axs[k].set_title(f"n_x = {run.nx}, n_y = {run.ny}, m = {run.m:g}, a_i = {run.ai:g}, seed {run.seed}, end of the run "
                         f"(saturated): ε = {d['strain'][i]:.4f}, N_seg = {int(d['segmentation_cracks'][i])}, broken bulk = "
                         f"{int(d['broken_bulk'][i])}; {nstrips} strips; broken bulk bonds red, interface blue",
                         fontsize=8, loc="left", pad=7)
        k += nstrips
        info[f"n_y = {run.ny}"] = {"strain": float(d["strain"][i]), "file": rel(bf),
                                   "segmentation_cracks": int(d["segmentation_cracks"][i])}
    study.save(fig, path, 100, tight=False)
    return info


# ------------------------------------------------------------------------ summary

def write_summary(out, summ):
    """summary.json and summary.md in out."""
    study.write_json(out / "summary.json", summ)
    f = study.fmt_stats
    L = ["# Transverse ply study (scripts/study_transverse_ply.py)", "",
         f"Mode: {summ['mode']}. Command: `{summ['command']}`. Wall time of this call: {summ['wall_seconds']:.0f} s; "
         f"sum of the single-run wall times: {summ['run_seconds_total']:.0f} s ({summ['runs']} runs, {summ['jobs']} in parallel).", ""]
    L += study.history_md(summ.get("history", [])) + ["", "Values are mean ± std (number of realisations). Sizes: " + summ["sizes"],
                                                      "", "## Fig. 7: scaling exponents of ⟨L⟩", "", summ["regime_rule"], ""]
    L += study.md_table(["curve", "c", "α (sparse)", "β (dense)", "α/(α+2)"],
                        [[lab, c if c != "breakpoint" else f"best split (⟨L⟩/t there: {f(s['break_L_over_t'], 3)})",
                          f(s["alpha"], 3), f(s["beta"], 3), f(s["alpha_over_alpha_plus_2"], 3)]
                         for lab, byc in summ["fig7_fits"].items() for c, s in byc.items()]) + [""]
    for name, title in (("fig7", "Fig. 7 runs"), ("ai", "Sweep a_i"), ("m", "Sweep m"), ("ny", "Sweep n_y"), ("ny50", "n_y = 50")):
        if name in summ["table"]:
            L += [f"## {title}", ""] + study.md_table(
                ["set", "n_x"] + [t for _, t in COLS] + ["stop"],
                [[r["label"], r["nx"]] + [f(r[k]) for k, _ in COLS] + [", ".join(f"{k}: {v}" for k, v in r["stop_reasons"].items())]
                 for r in summ["table"][name]]) + [""]
    L += ["## Checks", ""] + [f"- {s}" for s in summ["checks"]] + ["", "## Figures", ""] + [f"- {x}" for x in summ["figures"]] + [""]
    study.write_markdown(out / "summary.md", L)


# --------------------------------------------------------------------------- main

def main():
    """The command line: runs, figures, summary; exit status 1 if a run failed."""
    ap = study.parser(__doc__, "build/study/transverse_ply, quick: ..._quick",
                      "small sizes (n_x 200 and 100), 2 seeds: a few minutes",
                      "also copy the PNGs into this folder (e.g. docs/models/transverse_ply)", jobs=os.cpu_count() or 1)
    ap.set_defaults(out=None)
    ap.add_argument("--seeds", type=int, default=None, help="realisations per parameter set (default 4, quick 2)")
    ap.add_argument("--full-seeds", action="store_true", help="give the thick plies all seeds too (long)")
    ap.add_argument("--threads", type=int, default=1, help="kernel threads of each run (default 1)")
    ap.add_argument("--regime-c", type=float, default=3.0, help="sparse/dense boundary <L> = c t (default 3)")
    ap.add_argument("--ny50", action="store_true", help="add one n_x 400 (quick 100), n_y 50 run for the thick snapshot")
    args = ap.parse_args()
    if args.seeds is None:
        args.seeds = 2 if args.quick else 4
    out = Path.cwd() / args.out if args.out else ROOT / ("build/study/transverse_ply" + ("_quick" if args.quick else ""))
    runner = study.resolve(args.fracdem, ROOT) if args.fracdem else None
    if runner is not None and not args.no_run and not runner.exists():
        sys.exit(f"study_transverse_ply.py: no runner at {args.fracdem}")
    runs_dir = out / "runs"
    runs_dir.mkdir(parents=True, exist_ok=True)
    t0 = time.time()
    groups = plan(args)
    runs = {r.key: r for entries in groups.values() for _, _, rs in entries for r in rs}
    states, history = {}, study.read_history(out / "history.json")
    if not args.no_run:
        states, elapsed = study.run_all(list(runs.values()), runs_dir, max(1, args.jobs), cwd=ROOT, runner=runner,
                                        threads=max(1, args.threads), say=lambda s: print(s, flush=True))
        history = study.record_history(out / "history.json", study.command_line(), t0, elapsed, max(1, args.jobs), states)

    data, metrics, failed, c = {}, {}, [], args.regime_c
    for key, r in runs.items():
        res = study.result(r, runs_dir)
        if res is not None:
            data[key] = load(res)
            metrics[key] = run_metrics(data[key], c)
        else:
            failed.append(f"{key}: {states.get(key, 'missing (not run here, or not completed)')}")

    report = study.Report()
    report.draw(["fig7_scaling.png"], fig7, groups["fig7"], data, metrics, c, out / "fig7_scaling.png")
    fig7_fits = {}
    for label, _, rs in groups["fig7"]:
        ms = [metrics[r.key] for r in rs if r.key in metrics]
        fig7_fits[label] = {f"{cc:g}": fit_stats(ms, cc) for cc in sorted({2.0, 3.0, 4.0, c})}
        fig7_fits[label]["breakpoint"] = breakpoint_stats(ms)
    report.draw(["fig8_segments.png"], fig8, groups, data, out / "fig8_segments.png")
    table = sweep_table(groups, metrics, KEYS)
    report.draw(["fig8_parameters.png"], fig8_params, table, out / "fig8_parameters.png")
    report.draw(["fig8_delamination.png"], fig8_delam, groups, data, table, out / "fig8_delamination.png")
    report.draw(["fig10_damage.png"], fig10, groups, data, out / "fig10_damage.png")

    snap, snap_run = {}, groups["fig7"][0][2][0]
    if snap_run.key in data:
        snap["thin"] = report.draw(["fig9_snapshots.png", "fig9_stress.png"], fig9, snap_run, data[snap_run.key], c,
                                   out / "fig9_snapshots.png", out / "fig9_stress.png")
    thick = [(r, data[r.key]) for r in (groups[n][-1][2][0] for n in ("ny", "ny50") if n in groups) if r.vtk_every and r.key in data]
    if thick:
        snap["thick"] = report.draw(["fig9_thick.png"], fig9_thick, thick, out / "fig9_thick.png")

    checks = []
    for key, mm in metrics.items():
        if mm["unrelaxed_load_steps"]:
            checks.append(f"{key}: {mm['unrelaxed_load_steps']} load steps not relaxed (max relax steps {mm['max_relax_steps']})")
        if "max_strain" in mm["stop_reason"] or "saturated" not in mm["stop_reason"] and "delaminated" not in mm["stop_reason"]:
            checks.append(f"{key}: stopped by '{mm['stop_reason']}'")
        if not math.isfinite(mm["eps_first_segmentation"]):
            checks.append(f"{key}: no segmentation crack (stop: {mm['stop_reason']})")
    checks += [f"failed: {f}" for f in failed] + report.checks
    if not checks:
        checks.append("every run completed, every load step relaxed, every run stopped by saturation or delamination")

    nxb, nxs = groups["fig7"][0][2][0].nx, groups["ai"][0][2][0].nx
    summ = {
        "mode": "quick" if args.quick else "default", "command": study.command_line(),
        "run_command_template": " ".join(snap_run.command(rel(runner) if runner else "fracdem", "DIR", args.threads))
        .replace(f"--seed {snap_run.seed}", "--seed N"),
        "scene": SCENE,
        "sizes": (f"Fig. 7 curves and snapshots n_x = {nxb}; sweeps n_x = {nxs} (ply length n_x √3/2, thickness t = n_y); "
                  f"seeds 1..{args.seeds} (thick plies fewer unless --full-seeds, see the seeds of each row in summary.json)."),
        "regime_rule": (f"Events: the load steps where N_seg grows, ⟨L⟩ = L/(N_seg+1) after the step. Sparse regime: events with "
                        f"⟨L⟩ ≥ c t; dense regime: events with ⟨L⟩ < c t up to the last new crack; fit of log ⟨L⟩ against "
                        f"log ε per realisation (at least 3 events), c = {c:g} in the figure, c = 2, 3, 4 in the table. "
                        f"'best split': per realisation, the split of the events into two power laws (at least 3 events "
                        f"each) with the least summed squared residuals of log ⟨L⟩ (no c)."),
        "wall_seconds": time.time() - t0, "run_seconds_total": float(sum(m_["wall_seconds"] for m_ in metrics.values())),
        "runs": len(runs), "jobs": args.jobs, "fig7_fits": fig7_fits, "table": table, "snapshots": snap, "checks": checks,
        "figures": report.figures, "history": history, "per_run": metrics,
    }
    write_summary(out, summ)
    if args.figures:
        study.copy_figures(report.figures, out, Path.cwd() / args.figures)
    print(f"figures and summary in {rel(out)} ({time.time() - t0:.0f} s)")
    for s in checks:
        print("check:", s)
    return 0 if not failed else 1


if __name__ == "__main__":
    sys.exit(main())
