"""Parameter sweeps: a grid of parameter values times seeds, on the ensemble engine.

    result = fracdem.sweep("scenes/lattice_tension.yaml",
                           grid={"bonds[0].k": [1.0, 2.0], "damping.gamma": [0.005, 0.05]},
                           seeds=8, out="runs/k_gamma", set={"model.nx": 60})
    result.table["stress_peak"]          # sweep.csv: one row per run
    result.plot_bands("strain", "stress", "runs/k_gamma/stress_bands.png")

It runs `fracdem ensemble SCENE --grid ... --realizations N` (the same engine as
the command line, so local processes or, with mpi=R, R MPI ranks): each grid
point is an ensemble in OUT/point_NNNN/, finished runs are skipped and
interrupted ones continue from their checkpoints when the same sweep runs
again, and OUT/sweep.csv has one row per run: the point, its parameters, seed,
status, steps, and each observable's final and peak value.
"""

import os
import subprocess

import numpy as np

from . import _fracdem
from .run_reader import read_table
from .scenes import _yaml_value


def runner():
    """The fracdem program next to the kernel library this module uses (bin/ beside lib/)."""
    lib = _fracdem._kernel_library()
    exe = os.path.join(os.path.dirname(os.path.dirname(lib)), "bin", "fracdem")
    if not os.access(exe, os.X_OK):
        raise FileNotFoundError(f"no fracdem program at {exe} (next to the kernel {lib})")
    return exe


class Sweep:
    """A sweep's folder: the table of its runs and each point's ensemble statistics."""

    def __init__(self, folder):
        self.folder = os.fspath(folder)
        if not os.path.isfile(os.path.join(self.folder, "sweep.csv")):
            raise FileNotFoundError(f"{self.folder}: no sweep.csv, so no sweep was written here")
        self.table = read_table(os.path.join(self.folder, "sweep.csv"))
        self.points = read_table(os.path.join(self.folder, "points.csv"))
        self.parameters = [c for c in self.points if c not in ("point", "folder")]

    def statistics(self, point):
        """The ensemble statistics of one point (aggregate/observables.csv): {column_mean, _std, _p05, ...}."""
        folder = self.points["folder"][list(self.points["point"]).index(point)]
        return read_table(os.path.join(self.folder, folder, "aggregate", "observables.csv"))

    def label(self, point):
        """The point's parameters as text, "key = value, ...", for legends."""
        k = list(self.points["point"]).index(point)
        return ", ".join(f"{p} = {self.points[p][k]:g}" if np.issubdtype(self.points[p].dtype, np.number)
                         else f"{p} = {self.points[p][k]}" for p in self.parameters)

    def plot_bands(self, x, y, path=None, band=("p05", "p95")):
        """One curve per point: the mean of y against the mean of x, with the band between two percentiles."""
        import matplotlib
        if path is not None:
            matplotlib.use("Agg")
        import matplotlib.pyplot as plt

        fig, ax = plt.subplots(figsize=(7, 4.5))
        for point in self.points["point"]:
            st = self.statistics(point)
            line, = ax.plot(st[f"{x}_mean"], st[f"{y}_mean"], label=self.label(point))
            ax.fill_between(st[f"{x}_mean"], st[f"{y}_{band[0]}"], st[f"{y}_{band[1]}"], color=line.get_color(),
                            alpha=0.2, linewidth=0)
        ax.set_xlabel(x)
        ax.set_ylabel(y)
        ax.legend(fontsize="small")
        ax.set_title(f"mean and {band[0]}–{band[1]} band over the realisations of each point")
        if path is not None:
            fig.savefig(path, dpi=120, bbox_inches="tight")
            plt.close(fig)
        return fig

    def __repr__(self):
        return f"<fracdem.Sweep {self.folder}: {len(self.points['point'])} points, {len(self.table.get('point', []))} runs>"


def sweep(scene, grid, seeds, out, set=None, seed_base=None, jobs=None, threads=1, mpi=None, plots=False,
          quiet=True):
    """Runs every point of `grid` (a dict {key.path: [values]}, all combinations) with `seeds` realisations each.

    scene: a scene file; set: overrides for every run (as fracdem.load()); seed_base:
    the first seed (default the scene's); jobs, threads: as `fracdem ensemble` (local
    processes, kernel threads each); mpi: a number of MPI ranks to run on (mpirun -np).
    A sweep run again into the same `out` skips what is done and continues what was
    interrupted. Returns a Sweep; raises fracdem.Error if a run failed (the table says which).
    """
    if not grid:
        raise ValueError("sweep: give at least one parameter in grid")
    cmd = [runner(), "ensemble", os.fspath(scene), "--realizations", str(int(seeds)), "--out", os.fspath(out),
           "--threads", str(int(threads))]
    for key, values in grid.items():
        cmd += ["--grid", f"{key}=" + ",".join(_yaml_value(v) for v in values)]
    for key, value in (set or {}).items():
        cmd += ["--set", f"{key}={_yaml_value(value)}"]
    if seed_base is not None:
        cmd += ["--seed-base", str(int(seed_base))]
    if jobs is not None:
        cmd += ["--jobs", str(int(jobs))]
    if not plots:
        cmd.append("--no-plots")
    if quiet:
        cmd.append("--quiet")
    if mpi:
        cmd = ["mpirun", "--oversubscribe", "-np", str(int(mpi))] + cmd
    p = subprocess.run(cmd, capture_output=quiet, text=True)
    if p.returncode not in (0, 4) or not os.path.isfile(os.path.join(os.fspath(out), "sweep.csv")):
        raise _fracdem.Error(f"fracdem ensemble exited with {p.returncode}" + (f":\n{p.stderr}" if quiet else ""))
    result = Sweep(out)
    if p.returncode == 4:
        failed = [int(r) for r, s in zip(result.table["point"], result.table["status"]) if s != "completed"]
        raise _fracdem.Error(f"sweep {os.fspath(out)}: runs of points {sorted(failed)} failed; see sweep.csv")
    return result


def read_sweep(folder):
    """A sweep's folder (written by fracdem.sweep or `fracdem ensemble --grid`) as a Sweep."""
    return Sweep(folder)
