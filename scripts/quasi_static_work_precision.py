#!/usr/bin/python3
"""Work-precision of quasi-static loading: each relaxation method and strain step against the exact one_break
reference on a shrunk transverse ply without contacts (one_break treats no contacts).

docs/accuracy.md "Quasi-static loading" quotes the table it prints. From the repository:

  FRACDEM_BUILD=build/dev /usr/bin/python3 scripts/quasi_static_work_precision.py [--out DIR] [--nx N] [--seed S]

The ply is scenes/transverse_ply_small.yaml (n_x = 100 by default, n_y = 10) with the contacts removed, loaded to
ε = 0.02 (the `until` conditions dropped, so every run covers the same strain). Errors, against one_break:
- stress: RMS over the method's load steps of σ(ε_n) − σ_ref(ε_n), over the reference's peak stress, where
  σ_ref between two events is exactly linear from the origin with the bonds left after the earlier one;
- broken: mean over a grid of 400 strains of |B(ε) − B_ref(ε)| over the reference's final count, B the broken-bond
  count of the last row at or below ε;
- first crack: the strain of the first segmentation crack, minus the reference's.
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
MAX_STRAIN = 0.02
FIRE = ["quasi_static.relaxation=fire", "quasi_static.predictor=proportional"]
METHODS = [  # name, strain steps, --set overrides
    ("damped", (1e-4, 5e-5, 2.5e-5), []),
    ("fire, 1e-6, most_critical", (1e-4, 5e-5, 2.5e-5), FIRE),
    ("fire, 1e-2, all_overloaded", (1e-4, 5e-5, 2.5e-5),
     FIRE + ["quasi_static.force_tolerance=1e-2", "quasi_static.avalanche=all_overloaded"]),
]


def scene_without_contacts(out):
    """scenes/transverse_ply_small.yaml without its contacts block and its until conditions."""
    lines, skip = [], False
    for line in (ROOT / "scenes/transverse_ply_small.yaml").read_text().splitlines():
        if line.startswith("contacts:"):
            skip = True
            continue
        if skip and (line.startswith("  ") or not line.strip()):
            continue
        skip = False
        lines.append(line)
    text = "\n".join(lines) + "\n"
    i = text.index("  until:")
    j = text.index("\nanalyses:")
    text = text[:i] + text[j + 1:]
    path = out / "ply_no_contacts.yaml"
    path.write_text(text)
    return path


def run(scene, folder, sets, nx, seed):
    cmd = [str(BINARY), "run", str(scene), "--out", str(folder), "--quiet", "--seed", str(seed),
           "--set", f"model.nx={nx}", "--set", f"quasi_static.max_strain={MAX_STRAIN}", "--set", "output[1].every=100000"]
    for s in sets:
        cmd += ["--set", s]
    subprocess.run(cmd, check=True)
    with open(folder / "observables.csv") as f:
        rows = [{k: float(v) for k, v in r.items()} for r in csv.DictReader(f)]
    return rows, json.loads((folder / "run.json").read_text())


def reference_stress(ref, e):
    """σ_ref(ε): linear from the origin between events, with the bonds after the last event at or below ε."""
    last = None
    for r in ref:
        if r["strain"] <= e:
            last = r
    if last is None or last["strain"] == 0:
        first = next(r for r in ref if r["strain"] > 0)
        return first["stress"] * e / first["strain"]  # before the first event: the intact ply, linear
    return last["stress"] * e / last["strain"]


def count_at(rows, e, key="broken_bonds"):
    v = 0.0
    for r in rows:
        if r["strain"] <= e * (1 + 1e-12):
            v = r[key]
    return v


def first_crack(rows):
    return next((r["strain"] for r in rows if r["segmentation_cracks"] > 0), math.nan)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--out", default=str(ROOT / "runs" / "quasi_static_work_precision"))
    ap.add_argument("--nx", type=int, default=100)
    ap.add_argument("--seed", type=int, default=1)
    a = ap.parse_args()
    out = Path(a.out)
    out.mkdir(parents=True, exist_ok=True)
    scene = scene_without_contacts(out)
    ref, ref_run = run(scene, out / "one_break", ["quasi_static.method=one_break"], a.nx, a.seed)
    ref = [r for r in ref if r["strain"] <= MAX_STRAIN]
    peak = max(r["stress"] for r in ref)
    final = ref[-1]["broken_bonds"]
    grid = [MAX_STRAIN * k / 400 for k in range(1, 401)]
    print(f"one_break: {len(ref)} events to ε = {MAX_STRAIN}, {final:.0f} broken bonds, peak stress {peak:.5g}, "
          f"first segmentation crack at {first_crack(ref):.6g}, {ref_run['wall_seconds']:.2f} s\n")
    print("| method | strain step | steps | run time | stress error | broken-bond error | first crack error |")
    print("|---|---:|---:|---:|---:|---:|---:|")
    for name, steps, sets in METHODS:
        for h in steps:
            folder = out / (name.replace(", ", "_").replace(" ", "_") + f"_{h:g}")
            rows, r = run(scene, folder, sets + [f"quasi_static.strain_step={h}"], a.nx, a.seed)
            rows = [x for x in rows if 0 < x["strain"] <= MAX_STRAIN * (1 + 1e-12)]
            es = math.sqrt(sum((x["stress"] - reference_stress(ref, x["strain"])) ** 2 for x in rows) / len(rows)) / peak
            eb = sum(abs(count_at(rows, e) - count_at(ref, e)) for e in grid) / len(grid) / final
            ef = first_crack(rows) - first_crack(ref)
            print(f"| {name} | {h:g} | {r['steps']} | {r['wall_seconds']:.2f} s | {es:.2%} | {eb:.2%} | {ef:+.2e} |",
                  flush=True)


if __name__ == "__main__":
    sys.exit(main())
