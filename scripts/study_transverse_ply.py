#!/usr/bin/python3
"""Parameter study of the transverse ply model: segment scaling, sweeps of a_i, m and n_y (Wittel et al. Figs. 7-10).

docs/models/transverse_ply.md, "The study", says what it runs and draws. Run it from the repository:
/usr/bin/python3 scripts/study_transverse_ply.py [--quick]: the runs in OUT/runs/<key>/, the figures, summary.json
and summary.md in docs/models/transverse_ply/ (--quick: in OUT/quick). The default study: 49 runs, 35 min on 2 cores.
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

SCENE, STRAIN_STEP = "scenes/transverse_ply.yaml", 5.0e-5  # the scene and its quasi_static.strain_step
COLORS = plt.rcParams["axes.prop_cycle"].by_key()["color"]
SWEEPS = {"ai": ("a_i", "interface strength a_i (m = 4, n_y = 10)"), "m": ("m", "Weibull shape m (a_i = 3, n_y = 10)"),
          "ny": ("n_y", "thickness n_y (m = 4, a_i = 3)")}   # the sweeps' parameter and title
COLS = [("eps_first_break", "ε first break"), ("eps_first_segmentation", "ε first segm."),
        ("broken_bulk_before_first", "broken bulk before 1st segm."), ("eps_last_new_crack", "ε last new crack"),
        ("n_seg_end", "N_seg end"), ("spacing_end_over_t", "⟨L⟩/t end"),
        ("spacing_at_eps002_over_t", "⟨L⟩/t at ε=0.02"), ("eps_delamination_5pc", "ε delam. 5 %"),
        ("delaminated_fraction_end", "delam. share end"), ("micro_delamination_end_over_t", "(d1+d2)/t end"),
        ("eps_d09", "ε(d=0.9)"), ("d_transition_width", "ε(d=0.5)−ε(d=0.9)"), ("max_damage_drop", "max Δd one step"),
        ("broken_bulk_per_crack_row", "broken bulk/(N_seg t)"), ("wall_seconds", "run s")]
REGIME_RULE = ("Events: the load steps where N_seg grows (⟨L⟩ = L/(N_seg+1) after it); per realisation a power law "
               "of ⟨L⟩ against ε in the sparse (⟨L⟩ ≥ c t) and the dense regime (⟨L⟩ < c t), at least 3 events each, "
               "c = {c:g} in the figure; 'best split': the two power laws with the least squared residuals of log ⟨L⟩.")
KEYS = [k for k, _ in COLS] + ["damage_end", "eps_d05"]   # the metrics the sweep table gives


class Ply(study.Run):
    """One realisation of the scene: ply size n_x x n_y, Weibull shape m, interface strength a_i, seed."""

    def __init__(self, nx, ny, m=4.0, ai=3.0, seed=1, vtk_every=None):
        self.nx, self.ny, self.m, self.ai, self.vtk_every = nx, ny, m, ai, vtk_every
        key = f"nx{nx}_ny{ny}_m{m:g}_ai{ai:g}_s{seed}" + (f"_vtk{vtk_every}" if vtk_every else "")
        sets = [f"model.nx={nx}", f"model.ny={ny}", f"fracture[0].eps_max.weibull.shape={m:g}",
                f"fracture[1].eps_max.weibull.shape={m:g}", f"fracture[1].strength_factor={ai:g}",
                f"output[1].every={vtk_every or 10**9}"]   # 10**9: no VTK frames
        # rough wall time on one core (measured: n_x 400: n_y 10 ~25 s, 20 ~180 s, 40 ~650 s)
        super().__init__(key, SCENE, sets, seed, cost=25.0 * (nx / 400.0) * (ny / 10.0) ** 2.4)


def plan(args):
    """Groups of runs: name -> list of (label, value, [Ply per seed]); the thick plies get fewer seeds (not --quick)."""
    q, seeds = args.quick, list(range(1, args.seeds + 1))
    nx_big, nx_sweep = (200, 100) if q else (800, 400)
    # Fig. 7: n_y = 10 and 20 at the paper's length; seed 1 of n_y = 10 writes the snapshot frames.
    g = {"fig7": [(f"n_y = {ny}", ny, [Ply(nx_big, ny, seed=s, vtk_every=5 if (ny == 10 and s == 1) else None)
                                       for s in (seeds if ny == 10 or q else seeds[:3])]) for ny in (10, 20)]}
    g["ai"] = [(f"a_i = {a:g}", a, [Ply(nx_sweep, 10, ai=a, seed=s) for s in seeds]) for a in (0.5, 1, 2, 3, 4, 8)]
    g["m"] = [(f"m = {m:g}", m, [Ply(nx_sweep, 10, m=m, seed=s) for s in seeds]) for m in (2, 4, 8, 16)]
    nys = (10, 20) if q else (10, 20, 40)
    g["ny"] = [(f"n_y = {ny}", ny, [Ply(nx_sweep, ny, seed=s, vtk_every=20 if (ny == nys[-1] and s == 1) else None)
                                    for s in (seeds if ny <= 20 else seeds[:2])]) for ny in nys]
    return g


def load(run):
    """A completed run's columns (study.columns) with L, t and the cracks of cracks.csv by load step."""
    d = study.columns(run)
    d["L"] = d["mean_segment_length"][0]  # <L> with no crack: the ply length
    d["t"] = d["mean_segment_length"][0] / d["segment_aspect"][0]  # ply thickness
    d["cracks"] = {}  # load step -> the cracks recorded there
    for r in study.rows(run.tables.get("cracks", {})):
        d["cracks"].setdefault(int(r["load_step"]), []).append(r)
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
    eps, n, lm, t, bb, dmg = (d[k] for k in ("strain", "segmentation_cracks", "mean_segment_length", "t", "broken_bulk",
                                              "damage"))
    first, ev = np.nonzero(n >= 1)[0], events(d)
    i1 = first[0] if len(first) else None

    def first_eps(sel):
        k = np.nonzero(sel)[0]
        return float(eps[k[0]]) if len(k) else math.nan

    j = min(np.searchsorted(eps, 0.02 + 1e-12, side="right") - 1, len(eps) - 1)  # held after the end
    m = {"stop_reason": d["run"].get("stop_reason", ""), "wall_seconds": d["run"].get("wall_seconds", math.nan),
         "eps_first_break": first_eps(bb > 0), "eps_first_segmentation": float(eps[i1]) if i1 is not None else math.nan,
         # micro cracks just before the first segmentation crack
         "broken_bulk_before_first": float(bb[i1 - 1]) if i1 else math.nan,
         "eps_last_new_crack": float(eps[ev[-1]]) if len(ev) else math.nan,
         "n_seg_end": float(n[-1]), "spacing_end_over_t": float(lm[-1] / t),
         "delaminated_fraction_end": float(d["delaminated_fraction"][-1]),
         "micro_delamination_end_over_t": float((d["delamination_d1"][-1] + d["delamination_d2"][-1]) / t),
         "damage_end": float(dmg[-1]), "max_damage_drop": float(np.max(-np.diff(dmg))) if len(dmg) > 1 else math.nan,
         "eps_d09": first_eps(dmg <= 0.9), "eps_d05": first_eps(dmg <= 0.5),  # the window of the stiffness loss
         "eps_delamination_5pc": first_eps(d["delaminated_fraction"] >= 0.05),  # 5 % of an interface broken
         "spacing_at_eps002_over_t": float(lm[j] / t), "fit_breakpoint": fit_breakpoint(d),
         # a crack path proxy at the end: broken bulk bonds per crack and fibre row
         "broken_bulk_per_crack_row": float(bb[-1] / (n[-1] * t)) if n[-1] > 0 else math.nan}
    m["d_transition_width"] = m["eps_d05"] - m["eps_d09"]
    m.update({f"fit_c{cc:g}": fit_regimes(d, cc) for cc in sorted({2.0, 3.0, 4.0, c})})
    return m


def fit_stats(metrics, cs):
    """The exponents over the realisations: {c: ...} of the regime fits for each boundary c of cs, and "breakpoint"."""
    out = {}
    for c in cs:
        a, b = ([f[reg]["exponent"] if f[reg] else None for f in (mm[f"fit_c{c:g}"] for mm in metrics)]
                for reg in ("sparse", "dense"))
        out[f"{c:g}"] = {"alpha": study.stats(a), "beta": study.stats(b),
                         "alpha_over_alpha_plus_2": study.stats([x / (x + 2) if x is not None else None for x in a])}
    f = [mm["fit_breakpoint"] for mm in metrics if mm["fit_breakpoint"]]
    out["breakpoint"] = {k: study.stats([x[k] for x in f]) for k in ("alpha", "beta", "break_L_over_t", "break_eps")}
    out["breakpoint"]["alpha_over_alpha_plus_2"] = study.stats([x["alpha"] / (x["alpha"] + 2) for x in f])
    return out


def sweep_table(groups, metrics):
    """Per group, one row per parameter value: the stats of each of KEYS over its realisations."""
    tab = {}
    for name in ("ai", "m", "ny", "fig7"):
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


def bands(ax, entries, data, col, scale=None, log=False, counts=True, legend="best", size=None, **props):
    """study.band of column col (times scale(columns), if given) over the realisations of each entry (label, value,
    runs) against the strain (log: without the first grid point, strain 0); then study.style(ax, legend, size,
    **props)."""
    for k, (label, _, runs) in enumerate(entries):
        ds = [data[r.key] for r in runs if r.key in data]
        if ds:
            g, y = study.step_curves(ds, col, STRAIN_STEP)
            y = y * np.array([[scale(d) if scale else 1.0] for d in ds])
            j = 1 if log else 0
            study.band(ax, g[j:], y[:, j:], f"{label} ({len(ds)} runs)" if counts else label, COLORS[k % len(COLORS)],
                       log=log)
    study.style(ax, legend, size, **props)


def errorbars(ax, x, rows, key, **kw):
    """The mean ± std of metric key over the rows of a sweep table against x."""
    ax.errorbar(x, np.array([r[key]["mean"] for r in rows]), yerr=np.array([r[key]["std"] for r in rows]), **kw)


def fig7(entries, data, metrics, fits, c, path):
    """fig7_scaling.png: N_seg and <L> against strain (log-log) with the fits per regime (fits: fit_stats() per
    entry), Eq. 12's prediction."""
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(10, 4.2))
    bands(a1, entries, data, "segmentation_cracks", log=True, legend="upper left", ylabel="segmentation cracks N_seg",
          title=f"n_x = {entries[0][2][0].nx}, m = 4, a_i = 3, mean ± 1 std")
    bands(a2, entries, data, "mean_segment_length", log=True, counts=False, legend="upper right",
          ylabel="mean segment length ⟨L⟩", title=f"fits (solid), Eq. 12 prediction (dotted); dashed: ⟨L⟩ = {c:g} t")
    for k, (label, _, runs) in enumerate(entries):
        ms = [metrics[r.key] for r in runs if r.key in metrics]
        if not ms:
            continue
        fs = fits[label][f"{c:g}"]
        for reg in ("sparse", "dense"):
            fr = [mm[f"fit_c{c:g}"][reg] for mm in ms if mm[f"fit_c{c:g}"][reg]]
            if not fr:
                continue
            e, a, e0, e1 = np.mean([(f["exponent"], f["log_prefactor"], *f["eps_range"]) for f in fr], axis=0)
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
        study.style(a, None, grid="both", xscale="log", yscale="log", xlabel="strain ε", xlim=(3e-3, None))
        a.xaxis.set_major_locator(FixedLocator([3e-3, 5e-3, 1e-2, 2e-2, 3e-2]))
        a.xaxis.set_major_formatter(FormatStrFormatter("%g"))
        a.xaxis.set_minor_formatter(NullFormatter())
    study.save(fig, path, 100)


def fig8(groups, data, path):
    """fig8_segments.png: crack density N_seg t/L against strain for the a_i, m and n_y sweeps."""
    fig, axs = plt.subplots(1, 3, figsize=(12.6, 3.8))
    for ax, name in zip(axs, ("ai", "m", "ny")):
        bands(ax, groups[name], data, "segmentation_cracks", scale=lambda d: d["t"] / d["L"], size=7,
              title=SWEEPS[name][1], xlabel="strain ε", ylabel="N_seg t / L")
    fig.suptitle(f"segmentation crack density, n_x = {groups['ai'][0][2][0].nx}, mean ± 1 std", fontsize=10)
    study.save(fig, path, 100)


def fig8_params(table, path):
    """fig8_parameters.png: first-segmentation strain and saturation spacing <L>_sat/t per parameter value."""
    fig, axs = plt.subplots(2, 3, figsize=(12.0, 6.0))
    for j, name in enumerate(("ai", "m", "ny")):
        rows, logx, (a1, a2) = table[name], name in ("ai", "m"), axs[:, j]
        x = np.array([r["value"] for r in rows], float)
        errorbars(a1, x, rows, "eps_first_segmentation", fmt="o-", capsize=3)
        a1.plot(x, [r["eps_first_break"]["mean"] for r in rows], "s--", ms=4, color="gray", label="first broken bond")
        errorbars(a2, x, rows, "spacing_end_over_t", fmt="o-", capsize=3)
        errorbars(a2, x * 1.04 if logx else x + 0.6, rows, "spacing_at_eps002_over_t", fmt="s--", ms=4, capsize=2,
                  color="gray", label="at ε = 0.02")
        for xv, r in zip(x, rows):
            if "delaminated_fraction" in r["stop_reasons"]:
                a2.annotate("delam.", (xv, r["spacing_end_over_t"]["mean"]), textcoords="offset points", xytext=(3, 3),
                            fontsize=7)
        study.style(a1, size=7, xlabel=SWEEPS[name][0], ylabel="first segmentation strain", title=SWEEPS[name][1])
        study.style(a2, size=7, xlabel=SWEEPS[name][0], ylabel="⟨L⟩/t at the end (saturation)")
        for ax in (a1, a2) if logx else ():
            ax.set_xscale("log", base=2)
    study.save(fig, path, 100)


def fig8_delam(groups, data, table, path):
    """fig8_delamination.png: delaminated interface share against strain, and delamination at the end, per a_i."""
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(10, 3.8))
    bands(a1, groups["ai"], data, "delaminated_fraction", counts=False, size=7, xlabel="strain ε",
          ylabel="delaminated share of the interface (larger side)")
    for key, lab, mk in (("micro_delamination_end_over_t", "(d1+d2)/t at the crack roots", "o-"),
                         ("delaminated_fraction_end", "delaminated share", "s--")):
        errorbars(a2, [r["value"] for r in table["ai"]], table["ai"], key, fmt=mk, capsize=3, label=lab)
    a2.set_xscale("log", base=2)
    study.style(a2, xlabel="a_i", ylabel="at the end of the run")
    fig.suptitle("delamination against the interface strength (m = 4, n_y = 10, mean ± 1 std)", fontsize=10)
    study.save(fig, path, 100)


def fig10(groups, data, path):
    """fig10_damage.png: damage d = E_eff/E_0 against strain for several m."""
    fig, ax = plt.subplots(figsize=(5.5, 4))
    bands(ax, groups["m"], data, "damage", xlabel="strain ε", ylabel="d = E_eff / E_0", ylim=(0, 1.05),
          title=f"stiffness loss, n_x = {groups['m'][0][2][0].nx}, n_y = 10, a_i = 3, mean ± 1 std")
    study.save(fig, path, 100)


def frames_of(d):
    """The run's frames {part: (file, time)} by step, for the steps with a bonds frame and a row; the row of a step."""
    row, by = {int(s): i for i, s in enumerate(d["step"].astype(np.int64))}, {}
    for t, part, f in d["result"].frames:
        by.setdefault(study.frame_step(f), {})[part] = (f, t)
    return [(s, f) for s, f in sorted(by.items()) if s in row and "bonds" in f], row


def snapshot(d, step, files, row):
    """One frame of a run: (row, (current positions, bond end points, cell arrays with the fibres' reference x
    from the particles frame), current x of the segmentation cracks there)."""
    f = Frame(*files["bonds"], "bonds")
    pts, conn, arr = f.points[:, :2], f.lines, {n: f.cell_data[n] for n in ("bond_law", "strain", "broken")}
    q = Frame(*files["particles"], "particles") if "particles" in files else None
    xc, i = np.zeros(0), row[step]
    if q is not None and len(q.points) == len(pts):  # the bonds file holds the particles' points in their order
        arr["x_ref"] = pts[:, 0] - q.point_data["displacement"][:, 0]
        o = np.argsort(arr["x_ref"], kind="stable")  # the cracks' reference x mapped to the current x
        xc = np.interp([float(r["x"]) for r in d["cracks"].get(int(d["load_step"][i]), [])], arr["x_ref"][o], pts[o, 0])
    return i, (pts, conn, arr), xc


def draw_ply(ax, bonds, xlim, ylim, xc, color_strain=None):
    """Broken bonds over the ply (light band between the rails), or every intact bulk bond coloured by its strain;
    segmentation cracks at the current x xc marked by triangles above the ply."""
    pts, conn, arr = bonds
    a, b = pts[conn[:, 0]], pts[conn[:, 1]]
    xm, broken, iface = 0.5 * (a[:, 0] + b[:, 0]), arr["broken"].astype(bool), arr["bond_law"] == 1
    inwin, segs = (xm >= xlim[0] - 1) & (xm <= xlim[1] + 1), np.stack([a, b], axis=1)
    if color_strain is not None:
        # the inclined bulk bonds: they carry the load along x (the bonds along y are contracted)
        intact = inwin & ~broken & ~iface & (np.abs(a[:, 0] - b[:, 0]) > 0.3)
        ax.add_collection(LineCollection(segs[intact], array=arr["strain"][intact], cmap="viridis", norm=color_strain,
                                         lw=0.9, antialiaseds=False))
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
    """fig9_snapshots.png: the broken bonds of one run at four strains (Wittel et al. Fig. 9 c-f): micro cracks before the
    first segmentation crack, the first one, the quasi-periodic pattern (<L> < c t), saturation; fig9_stress.png:
    the bond strain in the quasi-periodic state."""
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
               f"interface = {int(d['broken_interface'][i])}", bonds, xc) for title, (i, bonds, xc) in shots.items()]
    fig_strips(panels, 3, f"n_x = {run.nx}, n_y = {run.ny}, m = {run.m:g}, a_i = {run.ai:g}, seed {run.seed}: broken "
               "bulk bonds red, broken interface bonds blue, segmentation cracks ▼; the ply in 3 strips, deformed "
               "positions", path_snap)
    for title, (i, bonds, xc) in shots.items():
        if title.startswith("quasi"):
            fig_stress(run, d, i, bonds, xc, path_stress)


def fig_stress(run, d, i, bonds, xc, path):
    """fig9_stress.png: the left third of the ply, intact inclined bulk bonds coloured by their strain, and the
    profile of their mean strain per half-column along the whole ply (Wittel et al. Fig. 9 d)."""
    pts, conn, arr = bonds
    a, b = pts[conn[:, 0]], pts[conn[:, 1]]
    intact = ~arr["broken"].astype(bool) & (arr["bond_law"] == 0) & (np.abs(a[:, 0] - b[:, 0]) > 0.3)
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
    fig.colorbar(ScalarMappable(norm=norm, cmap="viridis"), cax=axs[2], orientation="horizontal",
                 ticks=np.linspace(0.0, hi, 5), format="%.4f").ax.tick_params(labelsize=7)
    axs[0].set_title(f"colour: strain of the intact inclined bulk bonds (bar below), ε = {d['strain'][i]:.4f}, "
                     f"N_seg = {int(d['segmentation_cracks'][i])} (n_x = {run.nx}, n_y = {run.ny}, seed {run.seed}); "
                     "broken bonds red/blue; the left third of the ply", fontsize=8, pad=7)
    study.save(fig, path, 100, tight=False)


def fig9_thick(run, d, path):
    """fig9_thick.png: the saturation pattern (the last frame) of a thick ply."""
    fr, row = frames_of(d)
    i, bonds, xc = snapshot(d, *fr[-1], row)
    fig_strips([(f"n_x = {run.nx}, n_y = {run.ny}, m = {run.m:g}, a_i = {run.ai:g}, seed {run.seed}, end of the run "
                 f"(saturated): ε = {d['strain'][i]:.4f}, N_seg = {int(d['segmentation_cracks'][i])}, broken bulk = "
                 f"{int(d['broken_bulk'][i])}; 2 strips; broken bulk bonds red, interface blue", bonds, xc)], 2, "",
               path)


def markdown(summ):
    """The study's sections of summary.md, as a study.markdown() spec."""
    f, cell = study.fmt_stats, lambda v: study.fmt_stats(v) if isinstance(v, dict) else str(v)
    fits = [(lab, {"c": c if c != "breakpoint" else f"best split (⟨L⟩/t there: {f(s['break_L_over_t'], 3)})",
                   **{k: f(s[k], 3) for k in ("alpha", "beta", "alpha_over_alpha_plus_2")}})
            for lab, byc in summ["fig7_fits"].items() for c, s in byc.items()]
    stop = ("stop", lambda r: ", ".join(f"{k}: {v}" for k, v in r["stop_reasons"].items()))
    return ["Values are mean ± std (number of realisations). Sizes: " + summ["sizes"],
            "## Fig. 7: scaling exponents of ⟨L⟩", summ["regime_rule"],
            (None, "curve", fits, [("c", "c"), ("alpha", "α (sparse)"), ("beta", "β (dense)"),
                                   ("alpha_over_alpha_plus_2", "α/(α+2)")], str)] + [
            (title, "set", [(r["label"], r) for r in summ["table"][name]], [("nx", "n_x")] + COLS, cell, stop)
            for name, title in (("fig7", "Fig. 7 runs"), ("ai", "Sweep a_i"), ("m", "Sweep m"), ("ny", "Sweep n_y"))]


def main():
    """The command line: runs, figures, summary; exit status 1 if a run failed."""
    ap = study.parser(__doc__, "build/study-transverse_ply", "small sizes (n_x 200 and 100), 2 seeds: a few minutes",
                      jobs=os.cpu_count() or 1)
    ap.add_argument("--seeds", type=int, default=None, help="realisations per parameter set (default 4, quick 2)")
    ap.add_argument("--threads", type=int, default=1, help="kernel threads of each run (default 1)")
    ap.add_argument("--regime-c", type=float, default=3.0, help="sparse/dense boundary <L> = c t (default 3)")
    args = ap.parse_args()
    args.seeds = args.seeds or (2 if args.quick else 4)
    s, groups, c = study.Study(args, ROOT, "docs/models/transverse_ply"), plan(args), args.regime_c
    runs = {r.key: r for entries in groups.values() for _, _, rs in entries for r in rs}
    s.run(runs.values(), threads=args.threads)
    data = {key: load(s.result(r)) for key, r in runs.items() if s.result(r) is not None}
    metrics = {key: {**run_metrics(d, c), "run_folder": s.rel(s.runs_dir / key), "seed": runs[key].seed}
               for key, d in data.items()}
    run_checks(s, metrics)
    fig7_fits = {label: fit_stats([metrics[r.key] for r in rs if r.key in metrics], sorted({2.0, 3.0, 4.0, c}))
                 for label, _, rs in groups["fig7"]}
    s.draw("fig7_scaling.png", fig7, groups["fig7"], data, metrics, fig7_fits, c)
    table = sweep_table(groups, metrics)
    s.draw("fig8_segments.png", fig8, groups, data)
    s.draw("fig8_parameters.png", fig8_params, table)
    s.draw("fig8_delamination.png", fig8_delam, groups, data, table)
    s.draw("fig10_damage.png", fig10, groups, data)
    thin, thick = groups["fig7"][0][2][0], groups["ny"][-1][2][0]   # the runs that write frames
    if thin.key in data:
        s.draw(["fig9_snapshots.png", "fig9_stress.png"], fig9, thin, data[thin.key], c)
    if thick.key in data:
        s.draw("fig9_thick.png", fig9_thick, thick, data[thick.key])
    summ = {"scene": SCENE, "runs": len(runs), "fig7_fits": fig7_fits, "table": table,
            "per_run": metrics, "regime_rule": REGIME_RULE.format(c=c),
            "sizes": f"Fig. 7 curves and snapshots n_x = {thin.nx}; sweeps n_x = {groups['ai'][0][2][0].nx} (ply "
                     f"length n_x √3/2, thickness t = n_y); seeds 1..{args.seeds} (each row's in summary.json)."}
    return s.finish("Transverse ply study", summ, markdown(summ), ok="every run completed, every load step relaxed, "
                    "every run stopped by saturation or delamination")


if __name__ == "__main__":
    sys.exit(main())
