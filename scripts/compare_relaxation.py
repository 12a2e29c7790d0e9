#!/usr/bin/python3
"""Quasi-static relaxation methods side by side: realisations of a study scene under damped relaxation and under
FIRE with the proportional predictor, run in one sitting, compared by the study's statistics and run time.

docs/performance.md "Quasi-static relaxation: damped against FIRE" quotes what it prints. From the repository:

  /usr/bin/python3 scripts/compare_relaxation.py SCENE [--realizations N] [--jobs J] [--out DIR]
                                                 [--fire KEY=VALUE ...] [--reuse]

SCENE is transverse_ply, wood_rt or hpfrcc_tension (scenes/SCENE.yaml). Each method runs as one
`fracdem ensemble` of N realisations (seeds 1..N) with J at once; --fire adds quasi_static overrides to the FIRE
runs (e.g. force_tolerance=1e-3); --reuse summarises the runs already in DIR. Prints a Markdown table: per method
the mean and standard deviation over the realisations of each statistic, the wall time per realisation and the
ratio of the mean wall times; and the stress-strain curves' largest difference of the means over the peak stress.
"""

import argparse
import csv
import json
import math
import os
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
BINARY = Path(os.environ.get("FRACDEM_BUILD", ROOT / "build/release")) / "bin/fracdem"
FIRE = ["quasi_static.relaxation=fire", "quasi_static.predictor=proportional"]


def stats_transverse_ply(rows):
    first = next((r["strain"] for r in rows if r["segmentation_cracks"] > 0), math.nan)
    return {"segmentation cracks (end)": rows[-1]["segmentation_cracks"],
            "mean segment length (end)": rows[-1]["mean_segment_length"],
            "strain of the first segmentation crack": first,
            "broken bonds (end)": rows[-1]["broken_bonds"], "strain (end)": rows[-1]["strain"]}


def stats_common(rows):
    peak = max(range(len(rows)), key=lambda k: rows[k]["stress"])
    first = next((r["strain"] for r in rows if r["broken_bonds"] > 0), math.nan)
    return {"peak stress": rows[peak]["stress"], "strain at the peak": rows[peak]["strain"],
            "strain of the first break": first, "broken bonds (end)": rows[-1]["broken_bonds"],
            "strain (end)": rows[-1]["strain"]}


STATS = {"transverse_ply": stats_transverse_ply, "wood_rt": stats_common, "hpfrcc_tension": stats_common}


def read_rows(path):
    with open(path) as f:
        return [{k: float(v) for k, v in r.items()} for r in csv.DictReader(f)]


def run_ensemble(scene, out, sets, n, jobs):
    cmd = [str(BINARY), "ensemble", str(ROOT / "scenes" / f"{scene}.yaml"), "--realizations", str(n), "--jobs",
           str(jobs), "--out", str(out), "--no-plots", "--quiet"]
    for s in sets:
        cmd += ["--set", s]
    print("$", " ".join(cmd), flush=True)
    subprocess.run(cmd, check=True)


def realisations(out):
    dirs = sorted(p.parent for p in Path(out).glob("realization_*/observables.csv"))
    res = []
    for d in dirs:
        run = json.loads((d / "run.json").read_text())
        res.append((read_rows(d / "observables.csv"), run))
    return res


def mean_sd(xs):
    xs = [x for x in xs if not math.isnan(x)]
    if not xs:
        return math.nan, math.nan
    m = sum(xs) / len(xs)
    sd = math.sqrt(sum((x - m) ** 2 for x in xs) / (len(xs) - 1)) if len(xs) > 1 else 0.0
    return m, sd


def mean_curve(runs, grid):
    """The mean stress over the realisations at each strain of the grid (linear interpolation; NaN past a run's end)."""
    out = []
    for e in grid:
        vals = []
        for rows, _ in runs:
            for a, b in zip(rows, rows[1:]):
                if a["strain"] <= e <= b["strain"] and b["strain"] > a["strain"]:
                    w = (e - a["strain"]) / (b["strain"] - a["strain"])
                    vals.append((1 - w) * a["stress"] + w * b["stress"])
                    break
        out.append(sum(vals) / len(vals) if len(vals) == len(runs) else math.nan)
    return out


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("scene", choices=sorted(STATS))
    ap.add_argument("--realizations", type=int, default=8)
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--out", default=None)
    ap.add_argument("--fire", nargs="*", default=[])
    ap.add_argument("--reuse", action="store_true")
    a = ap.parse_args()
    out = Path(a.out or ROOT / "runs" / f"compare_relaxation_{a.scene}")
    methods = {"damped": [], "fire": FIRE + [f"quasi_static.{s}" for s in a.fire]}
    if not a.reuse:
        for name, sets in methods.items():
            run_ensemble(a.scene, out / name, sets, a.realizations, a.jobs)
    runs = {name: realisations(out / name) for name in methods}
    per = {name: [STATS[a.scene](rows) for rows, _ in rs] for name, rs in runs.items()}
    keys = list(per["damped"][0])
    print(f"\n{a.scene}: {len(runs['damped'])} realisations each, FIRE with {' '.join(methods['fire'])}\n")
    print("| statistic | damped | fire | difference / scatter |")
    print("|---|---:|---:|---:|")
    for k in keys:
        (md, sd), (mf, sf) = mean_sd([p[k] for p in per["damped"]]), mean_sd([p[k] for p in per["fire"]])
        n = len(per["damped"])
        scatter = math.sqrt((sd ** 2 + sf ** 2) / n) if n > 1 else math.nan  # the standard error of the difference
        ratio = (mf - md) / scatter if scatter > 0 else math.nan
        print(f"| {k} | {md:.5g} ± {sd:.2g} | {mf:.5g} ± {sf:.2g} | {ratio:+.2f} |")
    wall = {name: mean_sd([r["wall_seconds"] for _, r in rs]) for name, rs in runs.items()}
    steps = {name: mean_sd([r["steps"] for _, r in rs]) for name, rs in runs.items()}
    print(f"| steps per realisation | {steps['damped'][0]:.6g} | {steps['fire'][0]:.6g} | |")
    print(f"| wall seconds per realisation | {wall['damped'][0]:.4g} ± {wall['damped'][1]:.2g} | "
          f"{wall['fire'][0]:.4g} ± {wall['fire'][1]:.2g} | {wall['damped'][0] / wall['fire'][0]:.2f}× faster |")
    end = min(min(rows[-1]["strain"] for rows, _ in rs) for rs in runs.values())
    grid = [end * k / 200 for k in range(1, 201)]
    cd, cf = mean_curve(runs["damped"], grid), mean_curve(runs["fire"], grid)
    peak = max(x for x in cd if not math.isnan(x))
    pairs = [(e, x, y) for e, x, y in zip(grid, cd, cf) if not (math.isnan(x) or math.isnan(y))]
    first = min(mean_sd([next((r["strain"] for r in rows if r["broken_bonds"] > 0), math.nan) for rows, _ in rs])[0]
                for rs in runs.values())
    elastic = [abs(x - y) for e, x, y in pairs if e < first]
    rms = math.sqrt(sum((x - y) ** 2 for _, x, y in pairs) / len(pairs))
    worst = max(abs(x - y) for _, x, y in pairs)
    print(f"\nmean stress-strain curves up to strain {end:.4g}, differences over the peak stress: "
          f"{max(elastic, default=math.nan) / peak:.3%} at most before the first break (strain {first:.4g}), "
          f"{rms / peak:.3%} RMS over the curve, {worst / peak:.3%} at most")

if __name__ == "__main__":
    sys.exit(main())
