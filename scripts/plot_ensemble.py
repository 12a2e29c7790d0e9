#!/usr/bin/python3
"""Band plots of an ensemble's statistics (fracdem ensemble runs this at its end).

usage: /usr/bin/python3 scripts/plot_ensemble.py ENSEMBLE_DIR [--x COLUMN] [--only NAME ...]

Reads ENSEMBLE_DIR/aggregate/observables.csv and writes one PNG per observable
into ENSEMBLE_DIR/aggregate/plots/: the mean over the realisations as a line,
mean ± one standard deviation as a dark band, the 5th to 95th percentile as a
light band, and the number of realisations that reached each point when it
falls. The x axis is the mean strain when the strain moves, else the mean time,
else the key column (load_step or step); --x picks another column.
"""

import argparse
import csv
import os
import sys

try:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
except ImportError:
    sys.exit("plot_ensemble.py: matplotlib is missing (Debian: apt-get install python3-matplotlib); "
             "the statistics are in aggregate/*.csv")

# Columns that describe the clock, not the material: no plot of their own.
CLOCK = {"time", "step", "dt", "load_step", "relax_steps", "relaxed"}


def read(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    if len(rows) < 2:
        sys.exit(f"plot_ensemble.py: {path} holds no rows")
    header = rows[0]
    cols = {name: [float(r[k]) for r in rows[1:]] for k, name in enumerate(header)}
    return header, cols


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("ensemble_dir")
    ap.add_argument("--x", help="column of aggregate/observables.csv for the x axis (a name with or without _mean)")
    ap.add_argument("--only", nargs="*", help="plot only these observables")
    a = ap.parse_args()

    agg = os.path.join(a.ensemble_dir, "aggregate")
    header, cols = read(os.path.join(agg, "observables.csv"))
    key = header[0]
    observables = [h[: -len("_mean")] for h in header if h.endswith("_mean")]

    def moving(name):
        v = cols.get(name + "_mean")
        return v is not None and max(v) > min(v)

    if a.x:
        xname = a.x if a.x in cols else a.x + "_mean"
        if xname not in cols:
            sys.exit(f"plot_ensemble.py: --x {a.x}: no such column in {agg}/observables.csv")
    else:
        xname = next((n + "_mean" for n in ("strain", "time") if moving(n)), key)
    x = cols[xname]
    xlabel = xname[: -len("_mean")] if xname.endswith("_mean") else xname
    n = cols["n"]
    n_max = max(n)

    out = os.path.join(agg, "plots")
    os.makedirs(out, exist_ok=True)
    wanted = [o for o in observables if o not in CLOCK and o != xlabel and (not a.only or o in a.only)]
    for name in wanted:
        mean, std = cols[name + "_mean"], cols[name + "_std"]
        lo, hi = cols[name + "_p05"], cols[name + "_p95"]
        fig, ax = plt.subplots(figsize=(6.4, 4.4), dpi=120)
        ax.fill_between(x, lo, hi, color="tab:blue", alpha=0.18, linewidth=0, label="5th–95th percentile")
        ax.fill_between(x, [m - s for m, s in zip(mean, std)], [m + s for m, s in zip(mean, std)],
                        color="tab:blue", alpha=0.35, linewidth=0, label="mean ± std")
        ax.plot(x, mean, color="tab:blue", linewidth=1.4, label=f"mean of {int(n_max)} realisations")
        ax.set_xlabel(xlabel)
        ax.set_ylabel(name)
        top = ax
        if min(n) < n_max:  # realisations that stopped early: the count behind each point
            top = ax.twinx()
            top.plot(x, n, color="0.5", linewidth=0.8, linestyle=":", label="realisations at this point")
            top.set_ylabel("realisations at this point", color="0.4")
            top.set_ylim(0, n_max * 1.05)
        # One legend below the axes: inside, it would hide some curve or band.
        handles, labels = ax.get_legend_handles_labels()
        if top is not ax:
            h2, l2 = top.get_legend_handles_labels()
            handles, labels = handles + h2, labels + l2
        fig.legend(handles, labels, loc="lower center", ncol=2, fontsize="small", frameon=False)
        ax.set_title(f"{name} over {int(n_max)} realisations")
        fig.tight_layout(rect=(0, 0.12, 1, 1))
        fig.savefig(os.path.join(out, name + ".png"))
        plt.close(fig)
    print(f"plot_ensemble.py: {len(wanted)} plots in {out}")


if __name__ == "__main__":
    main()
