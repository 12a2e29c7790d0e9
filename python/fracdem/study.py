"""The shared parts of the study scripts (scripts/study_*.py): runs in parallel, their results, summaries.

    from fracdem import study
    runs = [study.Run("k1", "scenes/wood_rt.yaml", ["quasi_static.max_strain=0.004"])]
    states, seconds = study.run_all(runs, "OUT/runs", jobs=2, cwd=ROOT)
    run = study.result(runs[0], "OUT/runs")       # a fracdem.Run, or None if not completed
    study.write_json("OUT/summary.json", {...})
    study.save(fig, "OUT/figure.png")

Each run is fracdem.Session(fracdem.load(scene, set=..., seed=...), threads=1).run(out=...)
in a worker process (or the runner's command line, for a study that needs it), in its
folder RUNS/<key>/ with its run.log. A folder that holds a completed run.json of the same
resolved scene is skipped; any other folder (an interrupted or changed run) is cleared and
run again.
"""

import argparse
import concurrent.futures as cf
import json
import math
import os
import shutil
import subprocess
import sys
import time
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402,F401  (the studies' pyplot, on Agg)


class Run:
    """One run of a study: a key (its folder's name), a scene file, --set overrides, an optional seed.

    sets: "key.path=value" strings, as on the runner's command line. cost: a rough
    wall time in seconds on one core (the longest run first packs the workers best).
    label: a name for legends and messages (default the key).
    """

    def __init__(self, key, scene, sets=(), seed=None, cost=4.0, label=None):
        self.key, self.scene, self.sets, self.seed = key, str(scene), list(sets), seed
        self.cost, self.label = cost, label or key

    def load(self):
        """The run's fracdem.Scene (fracdem.load with its overrides and seed)."""
        import fracdem
        return fracdem.load(self.scene, set=self.sets or None, seed=self.seed)

    def command(self, runner="fracdem", out_dir="OUT", threads=1):
        """The equivalent runner command line, as a list of arguments."""
        cmd = [str(runner), "run", self.scene, "--out", str(out_dir), "--quiet"]
        if self.seed is not None:
            cmd += ["--seed", str(self.seed)]
        if threads != 1:
            cmd += ["--threads", str(threads)]
        for s in self.sets:
            cmd += ["--set", s]
        return cmd


def completed(run_dir, scene=None):
    """Whether run_dir holds a completed run.json (and, given a fracdem.Scene, of that resolved scene)."""
    run_dir = Path(run_dir)
    try:
        if json.loads((run_dir / "run.json").read_text()).get("status") != "completed":
            return False
        return scene is None or (run_dir / "scene.resolved.yaml").read_text() == scene.resolved_yaml()
    except (OSError, ValueError):
        return False


def execute(run, run_dir, cwd=None, runner=None, threads=1):
    """Runs one Run into run_dir unless it is already completed there; returns (key, seconds, state).

    state is "skipped", "ran" or "failed (...)". The run's output (and the error of a
    failed run) goes to run_dir/run.log. runner: a runner executable to run the
    command line instead of the module. cwd: the folder scene paths are relative to.
    """
    if cwd is not None:
        os.chdir(cwd)
    run_dir = Path(run_dir).resolve()
    try:
        scene = run.load()
    except Exception as e:  # noqa: BLE001
        return run.key, 0.0, f"failed ({type(e).__name__}: {e})"
    if completed(run_dir, scene):
        return run.key, 0.0, "skipped"
    if run_dir.exists():
        shutil.rmtree(run_dir)  # a partial or changed run: start again in a clean folder
    run_dir.mkdir(parents=True)
    log_path = run_dir / "run.log"
    t0 = time.time()
    with open(log_path, "w") as log:
        if runner is not None:
            env = dict(os.environ, OMP_NUM_THREADS=str(threads))
            rc = subprocess.run(run.command(runner, run_dir, threads), env=env, stdout=log, stderr=subprocess.STDOUT).returncode
            error = None if rc == 0 else f"exit {rc}"
        else:
            error = _session_run(scene, run_dir, log, threads)
    dt = time.time() - t0
    if error is not None or not completed(run_dir):
        return run.key, dt, f"failed ({error or 'not completed'}, see {log_path})"
    return run.key, dt, "ran"


def _session_run(scene, run_dir, log, threads):
    """fracdem.Session(scene).run(out=run_dir) with stdout and stderr (the kernel's too) in log."""
    import fracdem
    sys.stdout.flush()
    sys.stderr.flush()
    saved = os.dup(1), os.dup(2)
    os.dup2(log.fileno(), 1)
    os.dup2(log.fileno(), 2)
    try:
        s = fracdem.Session(scene, threads=threads)
        r = s.run(out=str(run_dir))
        print(f"{r['status']}: {r['stop_reason']}, {r['steps']} steps, {r['wall_seconds']:.3f} s", file=log, flush=True)
        for w in s.warnings:
            print("warning:", w, file=log, flush=True)
        return None
    except Exception as e:  # noqa: BLE001  (a failed run is reported, the others go on)
        print(f"{type(e).__name__}: {e}", file=log, flush=True)
        return f"{type(e).__name__}: {e}"
    finally:
        os.dup2(saved[0], 1)
        os.dup2(saved[1], 2)
        os.close(saved[0])
        os.close(saved[1])


def run_all(runs, runs_dir, jobs=2, cwd=None, runner=None, threads=1, say=print):
    """Runs every Run into runs_dir/<key>, jobs at a time in worker processes; returns ({key: state}, seconds).

    The longest (by cost) first; each finished run is reported through say().
    """
    runs_dir = Path(runs_dir)
    runs_dir.mkdir(parents=True, exist_ok=True)
    queue = sorted(runs, key=lambda r: -r.cost)
    left = sum(r.cost for r in queue if not completed(runs_dir / r.key))
    say(f"{len(queue)} runs, {jobs} at a time; estimated {left / 60:.0f} core-minutes to run")
    states, t0 = {}, time.time()
    with cf.ProcessPoolExecutor(max_workers=max(1, jobs)) as ex:
        futs = [ex.submit(execute, r, runs_dir / r.key, cwd, runner, threads) for r in queue]
        for n, f in enumerate(cf.as_completed(futs), 1):
            key, dt, state = f.result()
            states[key] = state
            say(f"[{n}/{len(queue)}] {key}: {state}" + (f" in {dt:.0f} s" if state != "skipped" else "")
                + f"  (elapsed {time.time() - t0:.0f} s)")
    return states, time.time() - t0


def result(run, runs_dir):
    """The Run's folder as a fracdem.Run if it holds a completed run, else None."""
    import fracdem
    d = Path(runs_dir) / run.key
    return fracdem.read_run(str(d.resolve())) if completed(d) else None


def record_history(path, command, started, seconds, jobs, states):
    """Appends one call's run phase (command, start, seconds, counts of ran/skipped/failed) to the JSON list at path."""
    path = Path(path)
    try:
        history = json.loads(path.read_text())
    except (OSError, ValueError):
        history = []
    count = {k: sum(1 for v in states.values() if v.startswith(k)) for k in ("ran", "skipped", "failed")}
    history.append({"command": command, "started": time.strftime("%Y-%m-%d %H:%M:%S", time.localtime(started)),
                    "run_phase_seconds": seconds, "jobs": jobs, **count})
    path.write_text(json.dumps(history, indent=1) + "\n")
    return history


def read_history(path):
    """The JSON list record_history() writes at path (empty if none)."""
    try:
        return json.loads(Path(path).read_text())
    except (OSError, ValueError):
        return []


def parser(doc, out, quick, figures, jobs=2):
    """An argparse parser with the options every study has; description and epilog from the script's docstring.

    --out (default `out`), --jobs (default `jobs`), --quick (help `quick`), --figures
    (help `figures`), --fracdem (a runner whose command line runs instead of the
    module) and --no-run (only analyse the runs there are). A study adds its own.
    """
    ap = argparse.ArgumentParser(description=doc.split("\n\n")[0], formatter_class=argparse.RawDescriptionHelpFormatter,
                                 epilog=doc.split("\n\n", 1)[1])
    ap.add_argument("--out", default=out, help=f"folder of the run folders (default {out})")
    ap.add_argument("--jobs", type=int, default=jobs, help=f"runs in parallel (default {jobs}; one kernel thread each)")
    ap.add_argument("--quick", action="store_true", help=quick)
    ap.add_argument("--figures", default=None, help=figures)
    ap.add_argument("--fracdem", default=None, help="run this runner's command line instead of the Python module")
    ap.add_argument("--no-run", action="store_true", help="only analyse the runs that exist")
    return ap


def resolve(path, root):
    """A path from the command line: as is if absolute, else from the current folder if it exists there, else from root."""
    p = Path(path)
    return p if p.is_absolute() else (Path.cwd() / p if (Path.cwd() / p).exists() else Path(root) / p)


def command_line():
    """This script's command line as text: its file name and arguments."""
    return " ".join([Path(sys.argv[0]).name] + sys.argv[1:])


def rel(path, root):
    """path relative to root where it lies inside it, else as given (for summaries)."""
    try:
        return str(Path(path).resolve().relative_to(Path(root).resolve()))
    except ValueError:
        return str(path)


def fmt(v, nd=4):
    """A number for a Markdown table: nd significant digits, "–" for None and non-finite values."""
    if v is None:
        return "–"
    if isinstance(v, float):
        return "–" if not math.isfinite(v) else f"{v:.{nd}g}"
    return str(v)


def write_json(path, obj):
    """Writes obj as indented JSON (numpy numbers as floats, text unescaped)."""
    Path(path).write_text(json.dumps(obj, indent=1, ensure_ascii=False, default=float) + "\n")


def write_markdown(path, lines):
    """Writes a list of Markdown lines."""
    Path(path).write_text("\n".join(lines))


def save(fig, path, dpi=150, rect=None, tight=True):
    """Saves a matplotlib figure (Agg), after tight_layout(rect=rect) unless not tight, and closes it."""
    if tight:
        fig.tight_layout(rect=rect)
    fig.savefig(path, dpi=dpi)
    plt.close(fig)


def grid(*axes):
    """The studies' light grid on each of the axes; returns them."""
    for a in axes:
        a.grid(True, lw=0.3, alpha=0.5)
    return axes


def md_table(header, rows):
    """A Markdown table as lines: the header (a list of column titles), its rule, one line per row of cells."""
    return ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)] + ["| " + " | ".join(map(str, r)) + " |" for r in rows]


class Report:
    """The figures drawn and the checks found while a study analyses its runs."""

    def __init__(self):
        self.figures, self.checks = [], []

    def check(self, message):
        """Records a finding for the summary's checks."""
        self.checks.append(message)

    def draw(self, names, fn, *args):
        """Calls fn(*args), which draws the figures `names`; a failure is a check, not fatal. Returns fn's value."""
        try:
            r = fn(*args)
            self.figures.extend(names)
            return r
        except Exception as e:  # noqa: BLE001
            self.check(f"{', '.join(names)} not drawn: {type(e).__name__}: {e}")
            print("warning:", self.checks[-1], file=sys.stderr)
            return None


# ------------------------------------------------------------- realisations, frames, curves

def columns(run):
    """A completed fracdem.Run's observables as columns, with run.json under "run" and the Run under "result"."""
    d = dict(run.observables)
    d["run"], d["result"] = run.info, run
    return d


def rows(table):
    """A table of columns ({name: array}, as fracdem.Run.tables holds) as a list of row dicts."""
    return [dict(zip(table, r)) for r in zip(*table.values())]


def frame_step(path):
    """The step of a VTK frame from its file name (bonds_NNNNNN.vtp: NNNNNN)."""
    return int(os.path.basename(path).rsplit("_", 1)[1].split(".")[0])


def frames_by_step(run, part="bonds"):
    """A fracdem.Run's frames as [(step, {part: (time, file)})] by step, only the steps with a frame of part."""
    by = {}
    for t, p, f in run.frames:
        by.setdefault(frame_step(f), {})[p] = (t, f)
    return [(s, v) for s, v in sorted(by.items()) if part in v]


def read_frame(files, part):
    """The frame of part from one entry {part: (time, file)} of frames_by_step(), as a fracdem Frame."""
    from .run_reader import Frame
    t, f = files[part]
    return Frame(f, t, part)


def stats(values):
    """{"mean", "std" (ddof 1; 0 for one value), "n"} of the finite values (None and NaN left out)."""
    import numpy as np
    v = np.array([x for x in values if x is not None and np.isfinite(x)], dtype=float)
    if len(v) == 0:
        return {"mean": float("nan"), "std": float("nan"), "n": 0}
    return {"mean": float(v.mean()), "std": float(v.std(ddof=1)) if len(v) > 1 else 0.0, "n": int(len(v))}


def fmt_stats(s, nd=4):
    """A stats() value for a Markdown table: "mean ± std (n)", "–" when there is none."""
    if s is None or s["n"] == 0:
        return "–"
    return f"{s['mean']:.{nd}g} ± {s['std']:.2g} ({s['n']})"


def step_grid(datas, step, x="strain"):
    """0, step, 2 step, ... up to the largest end of column x over the runs' columns."""
    import numpy as np
    return np.arange(0.0, max(d[x][-1] for d in datas) + 0.5 * step, step)


def step_curves(datas, col, grid, x="strain"):
    """Matrix (runs x grid) of column col as a step function of column x, the last value held after a run's end."""
    import numpy as np
    out = []
    for d in datas:
        k = np.searchsorted(d[x], grid + 1e-12, side="right") - 1
        out.append(d[col][np.clip(k, 0, len(d[col]) - 1)])
    return np.array(out)


def band(ax, x, y, label, color, log=False):
    """The mean of the rows of y against x, with a band of ± 1 std (log: only where the mean is > 0, band floor 5 %)."""
    import numpy as np
    mu, sd = y.mean(0), (y.std(0, ddof=1) if len(y) > 1 else np.zeros(y.shape[1]))
    lo, hi = mu - sd, mu + sd
    keep = (mu > 0) if log else np.ones_like(mu, bool)
    if log:
        lo = np.maximum(lo, mu * 0.05)
    ax.plot(x[keep], mu[keep], color=color, lw=1.4, label=label)
    ax.fill_between(x[keep], lo[keep], hi[keep], color=color, alpha=0.15, lw=0)


def history_md(history):
    """Markdown lines of record_history()'s list, one per call."""
    return [f"- {h['started']}: `{h['command']}`: run phase {h['run_phase_seconds']:.0f} s, ran {h['ran']}, "
            f"skipped {h['skipped']}, failed {h['failed']}" for h in history]


def copy_figures(names, src, dst):
    """Copies the files names from folder src to folder dst (made if missing)."""
    Path(dst).mkdir(parents=True, exist_ok=True)
    for f in names:
        shutil.copy2(Path(src) / f, Path(dst) / f)
