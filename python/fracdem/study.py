"""The shared parts of the study scripts (scripts/study_*.py): runs in parallel, their results, summaries.

    s = study.Study(study.parser(__doc__, "build/study-wood", "fewer runs").parse_args(), ROOT, "docs/models/wood")
    s.run([study.Run("rt", "scenes/wood_rt.yaml", ["quasi_static.max_strain=0.004"])])   # unless --no-run
    d = s.columns(run)                    # its observables (and run.json, the fracdem.Run), or None
    s.draw("curve.png", fig_curve, d)     # fig_curve(d, s.fig_dir / "curve.png"); a failure is a check
    sys.exit(s.finish("Wood study", {"peak": ...}, ["Text.", ("Runs", "run", rows, cols)]))   # summary.json, .md

A run is fracdem.Session(fracdem.load(scene, set=..., seed=...)).run(out=OUT/runs/<key>) in a worker process
(or the runner's command line, --fracdem), its output in run.log there. A folder that holds a completed run of
the same resolved scene is skipped; any other (an interrupted or changed run) is cleared and run again.
"""

import argparse
import concurrent.futures as cf
import io
import json
import math
import os
import re
import shutil
import subprocess
import sys
import time
from pathlib import Path

import matplotlib
import numpy as np

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402  (the studies' pyplot, on Agg)
from matplotlib.collections import LineCollection  # noqa: E402

plt.rcParams.update({"legend.fontsize": 8, "axes.titlesize": 9, "axes.titlelocation": "left"})
# breaks.csv's cause names as the frames' break_cause codes
CAUSES = {"strain": 1, "rotation": 2, "both": 3, "other": 4, "peeling": 5, "wall_tension": 6, "wall_bending": 7,
          "pullout": 8, "pull_out": 8, "fiber_rupture": 9}


class Run:
    """One run of a study: a key (its folder's name), a scene file, --set overrides ("key.path=value"), a seed.

    cost: a rough wall time in seconds on one core (the longest run first packs the workers best).
    """

    def __init__(self, key, scene, sets=(), seed=None, cost=4.0):
        self.key, self.scene, self.sets, self.seed, self.cost = key, str(scene), list(sets), seed, cost

    def load(self):
        """The run's fracdem.Scene (fracdem.load with its overrides and seed)."""
        import fracdem
        return fracdem.load(self.scene, set=self.sets or None, seed=self.seed)

    def command(self, runner="fracdem", out_dir="OUT", threads=1):
        """The equivalent runner command line, as a list of arguments."""
        cmd = [str(runner), "run", self.scene, "--out", str(out_dir), "--quiet"]
        cmd += ["--seed", str(self.seed)] if self.seed is not None else []
        cmd += ["--threads", str(threads)] if threads != 1 else []
        return cmd + [a for s in self.sets for a in ("--set", s)]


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
    """Runs one Run into run_dir unless it is completed there; returns (key, seconds, "skipped"/"ran"/"failed (...)").

    The output (and a failed run's error) goes to run_dir/run.log. runner: a runner executable whose command
    line runs instead of the module. cwd: the folder the scene paths are relative to.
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
    t0 = time.time()
    with open(run_dir / "run.log", "w") as log:
        if runner is not None:
            env = dict(os.environ, OMP_NUM_THREADS=str(threads))
            cmd = run.command(runner, run_dir, threads)
            rc = subprocess.run(cmd, env=env, stdout=log, stderr=subprocess.STDOUT).returncode
            error = None if rc == 0 else f"exit {rc}"
        else:
            error = _session_run(scene, run_dir, log, threads)
    if error is not None or not completed(run_dir):
        return run.key, time.time() - t0, f"failed ({error or 'not completed'}, see {run_dir / 'run.log'})"
    return run.key, time.time() - t0, "ran"


def _session_run(scene, run_dir, log, threads):
    """fracdem.Session(scene).run(out=run_dir) with stdout and stderr (the kernel's too) in log; the error or None."""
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
        for fd, saved_fd in zip((1, 2), saved):
            os.dup2(saved_fd, fd)
            os.close(saved_fd)


def run_all(runs, runs_dir, jobs=2, cwd=None, runner=None, threads=1, say=print):
    """Runs every Run into runs_dir/<key>, jobs at a time in worker processes, the longest (by cost) first.

    Each finished run is reported through say(). Returns ({key: state}, seconds).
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


def read_history(path):
    """The JSON list record_history() writes at path (empty if none)."""
    try:
        return json.loads(Path(path).read_text())
    except (OSError, ValueError):
        return []


def record_history(path, command, started, seconds, jobs, states):
    """Appends one call's run phase (command, start, seconds, counts of ran/skipped/failed) to the JSON list at path."""
    history = read_history(path)
    count = {k: sum(1 for v in states.values() if v.startswith(k)) for k in ("ran", "skipped", "failed")}
    history.append({"command": command, "started": time.strftime("%Y-%m-%d %H:%M:%S", time.localtime(started)),
                    "run_phase_seconds": seconds, "jobs": jobs, **count})
    Path(path).write_text(json.dumps(history, indent=1) + "\n")
    return history


def parser(doc, out, quick, jobs=2):
    """An argparse parser with the options every study has (a study adds its own).

    The description is the docstring doc's first paragraph, the epilog the rest; out, jobs: the defaults
    of --out and --jobs; quick: what --quick does.
    """
    ap = argparse.ArgumentParser(description=doc.split("\n\n")[0], epilog=doc.split("\n\n", 1)[1],
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--out", default=out, help=f"folder of the runs (OUT/runs) and history (default {out})")
    ap.add_argument("--jobs", type=int, default=jobs, help=f"runs in parallel (default {jobs}; one kernel thread each)")
    ap.add_argument("--quick", action="store_true", help=quick + "; figures and summary to OUT/quick")
    ap.add_argument("--figures", default=None, help="folder of the figures and summary (default the documented "
                                                    "figures' folder under docs/models/; --quick: OUT/quick)")
    ap.add_argument("--fracdem", default=None, help="run this runner's command line (a path from the current folder) "
                                                    "instead of the Python module")
    ap.add_argument("--no-run", action="store_true", help="only analyse the runs that exist")
    return ap


def command_line():
    """This script's command line as text: its file name and arguments."""
    return " ".join([Path(sys.argv[0]).name] + sys.argv[1:])


def rel(path, root):
    """path relative to root where it lies inside it, else as given (for summaries)."""
    try:
        return str(Path(path).resolve().relative_to(Path(root).resolve()))
    except ValueError:
        return str(path)


class Study:
    """One call of a study script: its folders, runs, results, checks, figures and summary.

    args: parser()'s options. The runs go to OUT/runs/<key>/, each call's run phase to OUT/history.json, the
    figures and summary to --figures, else OUT/quick (--quick), else root/figures (the documented figures).
    """

    def __init__(self, args, root, figures):
        self.args, self.root, self.t0 = args, Path(root), time.time()
        self.out = Path.cwd() / args.out  # (an absolute path stays as it is)
        self.runs_dir = self.out / "runs"
        self.fig_dir = Path.cwd() / args.figures if args.figures else (
            self.out / "quick" if args.quick else self.root / figures)
        for d in (self.runs_dir, self.fig_dir):
            d.mkdir(parents=True, exist_ok=True)
        self.jobs, self.threads = max(1, args.jobs), 1
        self.runner = Path.cwd() / args.fracdem if args.fracdem else None
        if self.runner is not None and not args.no_run and not self.runner.exists():
            sys.exit(f"{Path(sys.argv[0]).name}: no runner at {args.fracdem} (build it: scripts/build)")
        self.history = read_history(self.out / "history.json")
        self.planned, self.states, self.loaded, self.checks, self.figures = [], {}, {}, [], []

    def rel(self, path):
        """path relative to the repository root where possible (for the summary)."""
        return rel(path, self.root)

    def run(self, runs, threads=1):
        """Runs those of runs (each key once) not completed yet, unless --no-run; records the call in the history.

        These are the runs whose absence the summary reports as failures.
        """
        self.planned, self.threads = list({r.key: r for r in runs}.values()), max(1, threads)
        if not self.args.no_run:
            self.states, seconds = run_all(self.planned, self.runs_dir, self.jobs, cwd=self.root, runner=self.runner,
                                           threads=self.threads, say=lambda s: print(s, flush=True))
            self.history = record_history(self.out / "history.json", command_line(), self.t0, seconds, self.jobs,
                                          self.states)

    def result(self, run):
        """The Run's completed fracdem.Run, or None; read once, its wall time counted in run_seconds_total."""
        if run.key not in self.loaded:
            self.loaded[run.key] = result(run, self.runs_dir)
        return self.loaded[run.key]

    def columns(self, run):
        """The completed Run's observables as columns (see columns()), or None."""
        res = self.result(run)
        return columns(res) if res is not None else None

    def analyse(self, run, metrics, *args):
        """(columns, metrics(columns, *args) with the run's folder, seed and sets) of a completed Run, else None."""
        d = self.columns(run)
        return None if d is None else (d, {**metrics(d, *args), "run_folder": self.rel(self.runs_dir / run.key),
                                           "seed": run.seed, "sets": run.sets})

    def check(self, message):
        """Records a finding for the summary's checks."""
        self.checks.append(message)

    def cracks(self, res, name):
        """crack_state() of a fracdem.Run, or None; a frame not read, or one breaks.csv does not match, is a check."""
        try:
            c = crack_state(res, self.root)
        except Exception as e:  # noqa: BLE001
            self.check(f"{name}: crack frame not read: {type(e).__name__}: {e}")
            return None
        if not c["info"]["mapping_checked"]:
            self.check(f"{name}: breaks.csv did not match the frame's broken bonds; "
                       f"{c['info']['drawn_as_points']} later breaks drawn as points")
        return c

    def draw(self, names, fn, *args):
        """fn(*args, *paths) draws the figures names (one or a list) into the figures folder; returns its value.

        A failure is a check, not fatal (None is returned).
        """
        names = [names] if isinstance(names, str) else list(names)
        try:
            r = fn(*args, *(self.fig_dir / n for n in names))
            self.figures.extend(names)
            return r
        except Exception as e:  # noqa: BLE001
            self.check(f"{', '.join(names)} not drawn: {type(e).__name__}: {e}")
            print("warning:", self.checks[-1], file=sys.stderr)
            return None

    def finish(self, title, summary, sections, note="", ok="every run completed"):
        """Writes summary.json and summary.md into the figures folder, prints the checks; returns the exit status.

        summary: the study's own entries; sections: a markdown() spec of what comes between the common header
        (mode, command, times, note, history) and the checks and figures; ok: the check when there is none.
        The exit status is 1 if a planned run failed.
        """
        failed = [r.key for r in self.planned if self.result(r) is None]
        checks = (self.checks + [f"failed: {k}: {self.states.get(k, 'missing (not run here, or not completed)')}"
                                 for k in failed] + unrelaxed(self.loaded) + log_warnings(self.runs_dir, self.planned))
        runner = self.rel(self.runner) if self.runner else "fracdem"
        summ = {"mode": "quick" if self.args.quick else "default", "command": command_line(),
                "runs_dir": self.rel(self.runs_dir), "jobs": self.jobs, "wall_seconds": time.time() - self.t0,
                "run_commands": {r.key: " ".join(r.command(runner, self.rel(self.runs_dir / r.key), self.threads))
                                 for r in self.planned},
                "run_seconds_total": float(sum(wall_seconds(r.info) for r in self.loaded.values() if r is not None)),
                **summary, "checks": checks or [ok], "figures": self.figures, "states": self.states,
                "history": self.history}
        write_json(self.fig_dir / "summary.json", summ)
        lines = [f"# {title} (scripts/{Path(sys.argv[0]).name})", "",
                 f"Mode: {summ['mode']}. Command: `{summ['command']}`. Runs in `{summ['runs_dir']}`. Wall time of this "
                 f"call: {summ['wall_seconds']:.0f} s ({self.jobs} runs at a time); sum of the runs' own wall times "
                 f"(run.json): {summ['run_seconds_total']:.0f} s. {note}".rstrip(), ""]
        lines += [f"- {h['started']}: `{h['command']}`: run phase {h['run_phase_seconds']:.0f} s, ran {h['ran']}, "
                  f"skipped {h['skipped']}, failed {h['failed']}" for h in self.history] + [""] * bool(self.history)
        lines += markdown(sections) + ["## Checks", ""] + [f"- {s}" for s in summ["checks"]]
        (self.fig_dir / "summary.md").write_text("\n".join(lines + ["", "## Figures", ""] + [f"- {f}" for f in
                                                                                           self.figures] + [""]))
        print(f"figures and summary in {self.rel(self.fig_dir)} ({time.time() - self.t0:.0f} s)")
        print("\n".join("check: " + s for s in summ["checks"]))
        return 1 if failed else 0


def unrelaxed(results):
    """Checks of the load steps recorded unrelaxed (relaxed = 0 in observables.csv), per run of {key: fracdem.Run}."""
    out = []
    for key, res in results.items():
        obs = res.observables if res is not None else {}
        if "relaxed" in obs and np.any(obs["relaxed"] == 0):
            steps = int(obs["load_step"][-1]) if "load_step" in obs else len(obs["relaxed"])
            out.append(f"{key}: {int(np.sum(obs['relaxed'] == 0))} of {steps} load steps not relaxed "
                       "within max_relax_steps")
    return out


def log_warnings(runs_dir, runs):
    """Checks of the runner's warnings in the runs' run.log: one per kind (its numbers masked), with its runs."""
    warned = {}  # kind -> [(run, warning)]
    for r in runs:
        log = Path(runs_dir) / r.key / "run.log"
        for line in log.read_text().splitlines() if log.exists() else []:
            if "warning:" in line:
                w = line.split("warning:", 1)[1].strip()
                warned.setdefault(re.sub(r"\d[\d.eE+-]*", "#", w), []).append((r.key, w))
    out = []
    for hits in warned.values():
        keys = list(dict.fromkeys(k for k, _ in hits))
        out.append(f"runner warning in {len(keys)} runs ({', '.join(keys[:4])}{', …' if len(keys) > 4 else ''}), "
                   f"{len(hits)} times, the first: {hits[0][1][:200]}")
    return out


# ------------------------------------------------------------------------ tables, numbers

def columns(run):
    """A completed fracdem.Run's observables as columns, with run.json under "run" and the Run under "result"."""
    return {**run.observables, "run": run.info, "result": run}


def rows(table):
    """A table of columns ({name: array}, as fracdem.Run.tables holds) as a list of row dicts."""
    return [dict(zip(table, r)) for r in zip(*table.values())]


def wall_seconds(info):
    """A run's own wall time from its run.json (NaN if it has none)."""
    w = info.get("wall_seconds")
    return math.nan if w is None else float(w)


def fmt(v, nd=4):
    """A number for a Markdown table: nd significant digits, "–" for None and non-finite values, yes/no for bools."""
    if isinstance(v, bool):
        return "yes" if v else "no"
    if v is None or isinstance(v, float) and not math.isfinite(v):
        return "–"
    return f"{v:.{nd}g}" if isinstance(v, float) else str(v)


def write_json(path, obj):
    """Writes obj as indented JSON (numpy numbers as floats, text unescaped)."""
    Path(path).write_text(json.dumps(obj, indent=1, ensure_ascii=False, default=float) + "\n")


def md_table(header, rows):
    """A Markdown table as lines: the header (a list of column titles), its rule, one line per row of cells."""
    return ["| " + " | ".join(map(str, r)) + " |" for r in [header, ["---"] * len(header)] + list(rows)]


def table(title, first, items, cols, cell=fmt, last=None):
    """A Markdown table and a blank line: one row per (label, {key: value}) of items, a column per (key, title) of cols.

    title: a section heading before the table (None: none); first: the title of the label column; cell(value): a
    cell's text; last: an optional (title, fn(values)) column.
    """
    head = [first] + [t for _, t in cols] + ([last[0]] if last else [])
    return ([f"## {title}", ""] if title else []) + md_table(head, [
        [label] + [cell(m.get(k)) for k, _ in cols] + ([last[1](m)] if last else []) for label, m in items]) + [""]


def markdown(spec):
    """Markdown lines from a spec: a text is a paragraph (or a heading), a tuple the arguments of a table()."""
    lines = []
    for part in spec:
        lines += [part, ""] if isinstance(part, str) else table(*part)
    return lines


def stats(values):
    """{"mean", "std" (ddof 1; 0 for one value), "pm" (half the range), "n"} of the finite values, and "values".

    n counts the finite values; "values" holds them all (None as NaN).
    """
    v = np.array([x for x in values if x is not None and np.isfinite(x)], dtype=float)
    out = {"mean": math.nan, "std": math.nan, "pm": math.nan, "n": len(v),
           "values": [math.nan if x is None else float(x) for x in values]}
    if len(v):
        out.update(mean=float(v.mean()), std=float(v.std(ddof=1)) if len(v) > 1 else 0.0, pm=float(np.ptp(v) / 2))
    return out


def fmt_stats(s, nd=4, spread="std"):
    """A stats() value as "mean ± spread (n)" ("n of N" when some values are missing), "–" when there is none.

    spread: "std" or "pm" (half the range).
    """
    if s is None or s["n"] == 0:
        return "–"
    of = f" of {len(s['values'])}" if s["n"] < len(s["values"]) else ""
    return f"{s['mean']:.{nd}g} ± {s[spread]:.2g} ({s['n']}{of})"


def aggregate(metrics):
    """stats() over a list of metric dicts (the realisations) of each numeric key of the first, and their number."""
    keys = [k for k, v in metrics[0].items() if isinstance(v, (int, float)) and not isinstance(v, bool)]
    return {**{k: stats([m.get(k) for m in metrics]) for k in keys}, "realisations": len(metrics)}


def trend(name, xs, ys, x="v_f", increasing=True):
    """A check: whether ys grows (falls, increasing=False) monotonically with xs, and from the first to the last."""
    def text(vals):
        return ", ".join(f"{v:.3g}" if math.isfinite(v) else "–" for v in vals)

    def verdict(flag):
        return "holds" if flag else ("does not hold" if flag is not None else "not decidable")

    sign = 1 if increasing else -1
    mono = all(sign * (b - a) > 0 for a, b in zip(ys, ys[1:])) if len(ys) > 1 and all(map(math.isfinite, ys)) else None
    ends = sign * (ys[-1] - ys[0]) > 0 if len(ys) > 1 and math.isfinite(ys[-1] - ys[0]) else None
    return (f"{name}: means {text(ys)} for {x} = {text(xs)}: monotone {verdict(mono)}; "
            f"highest {x} {'above' if increasing else 'below'} lowest: {verdict(ends)}")


# ------------------------------------------------------------------------ frames, cracks

def frame_step(path):
    """The step of a VTK frame from its file name (bonds_NNNNNN.vtp: NNNNNN)."""
    return int(os.path.basename(path).rsplit("_", 1)[1].split(".")[0])


def crack_state(run, root="."):
    """The last bonds frame of a fracdem.Run with every break of the run, for a figure of its cracks.

    The VTK output writes only every few load steps: the breaks after the frame come from breaks.csv (bond
    index within its family's table, tables in the scene's order; the mapping checked on the breaks the frame
    holds), drawn on the frame's positions, or as markers (x, y, family, cause) where the mapping does not hold.
    Returns {"pts" (n, 2), "conn", "types", "families", "cause" (0 intact), "markers", "info" (for the summary)}.
    """
    frame = run.frame(-1, "bonds")
    if "break_cause" not in frame.cell_data:
        raise ValueError(f"{frame.file} has no broken bonds: the run's VTK output needs broken_bonds: true "
                         "(the study scenes set it)")
    step, cause, types = frame_step(frame.file), frame.cell_data["break_cause"].astype(int), frame.cell_data["bond_law"]
    families = [b.get("family") for b in run.info["scene"]["bonds"]]
    first = {t: int(np.argmax(types == t)) for t in np.unique(types)}
    count = {t: int(np.sum(types == t)) for t in np.unique(types)}

    def cell(r):  # the frame's cell of breaks.csv row r, or None
        t, b = families.index(r["family"]) if r["family"] in families else None, int(r["bond"])
        return first[t] + b if t in first and b < count[t] else None

    breaks = rows(run.breaks)
    earlier, later = [r for r in breaks if int(r["step"]) <= step], [r for r in breaks if int(r["step"]) > step]
    in_frame = int(np.count_nonzero(cause))
    mapped = len(earlier) == in_frame and all((i := cell(r)) is not None and cause[i] == CAUSES.get(r["cause"], -1)
                                              for r in earlier)
    markers, added = [], 0
    for r in later:
        i = cell(r) if mapped else None
        if i is None:
            markers.append((float(r["x"]), float(r["y"]), r["family"], CAUSES.get(r["cause"], 4)))
        elif cause[i] == 0:
            cause[i], added = CAUSES.get(r["cause"], 4), added + 1
    info = {"frame": rel(frame.file, root), "frame_step": step, "run_steps": run.info.get("steps"),
            "breaks_in_frame": in_frame, "breaks_after_frame": len(later), "added_from_breaks_csv": added,
            "drawn_as_points": len(markers), "mapping_checked": mapped, "breaks_csv_rows": len(breaks)}
    return {"pts": frame.points[:, :2], "conn": frame.lines, "types": types.astype(int), "families": families,
            "cause": cause, "markers": markers, "info": info}


# ------------------------------------------------------------------------ curves, figures

def step_curves(datas, col, step, x="strain"):
    """(grid, matrix runs x grid): column col of each run's columns as a step function of column x on the grid
    0, step, 2 step, ... to the largest end of x; a run's last value held after its end."""
    grid = np.arange(0.0, max(d[x][-1] for d in datas) + 0.5 * step, step)
    k = [np.clip(np.searchsorted(d[x], grid + 1e-12, side="right") - 1, 0, len(d[col]) - 1) for d in datas]
    return grid, np.array([d[col][i] for d, i in zip(datas, k)])


def band(ax, x, y, label, color, log=False):
    """The mean of the rows of y against x, with a band of ± 1 std (log: only where the mean is > 0, band floor 5 %)."""
    mu, sd = y.mean(0), (y.std(0, ddof=1) if len(y) > 1 else np.zeros(y.shape[1]))
    keep, lo = (mu > 0, np.maximum(mu - sd, mu * 0.05)) if log else (np.ones_like(mu, bool), mu - sd)
    ax.plot(x[keep], mu[keep], color=color, lw=1.4, label=label)
    ax.fill_between(x[keep], lo[keep], (mu + sd)[keep], color=color, alpha=0.15, lw=0)


def style(ax, legend="best", size=None, grid="major", **props):
    """ax.set(**props), the studies' light grid (of the ticks grid: "major", "both") and a legend at legend (None:
    none) in font size size; returns ax."""
    ax.set(**props)
    ax.grid(True, which=grid, lw=0.3, alpha=0.5)
    if legend:
        ax.legend(loc=legend, fontsize=size)
    return ax


def crack_panel(ax, c, layers, marker=None, pad=0.0):
    """Draws a crack_state() c on ax in mm: the bonds of each (selection, colour, width, zorder) of layers, the breaks
    drawn as points in the colour marker(family, cause) gives (None or a false value: none); the axes' limits the
    points' ± pad (mm), equal aspect. Returns the points in mm."""
    P = c["pts"] * 1e3
    segs = np.stack([P[c["conn"][:, 0]], P[c["conn"][:, 1]]], axis=1)
    for sel, color, lw, z in layers:
        ax.add_collection(LineCollection(segs[sel], colors=color, linewidths=lw, zorder=z))
    for x, y, family, cause in c["markers"]:
        if marker is not None and marker(family, cause):
            ax.plot(x * 1e3, y * 1e3, "o", ms=2.5, color=marker(family, cause), zorder=5)
    ax.set(xlim=(P[:, 0].min() - pad, P[:, 0].max() + pad), ylim=(P[:, 1].min() - pad, P[:, 1].max() + pad),
           aspect="equal")
    return P


def save(fig, path, dpi=150, rect=None, tight=True, colors=None):
    """Saves a figure after tight_layout(rect=rect) (unless not tight) and closes it.

    colors: a palette size for a quantised PNG (median cut, no dithering), for figures of thousands of
    antialiased lines: a quarter of the bytes of the full-colour file.
    """
    if tight:
        fig.tight_layout(rect=rect)
    if colors is None:
        fig.savefig(path, dpi=dpi)
    else:
        from PIL import Image
        buf = io.BytesIO()
        fig.savefig(buf, dpi=dpi, format="png")
        im = Image.open(buf).convert("RGB")
        im.quantize(colors=colors, method=Image.Quantize.MEDIANCUT, dither=Image.Dither.NONE).save(path, optimize=True)
    plt.close(fig)
