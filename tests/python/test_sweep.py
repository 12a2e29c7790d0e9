"""Sweeps: a grid of two points times two seeds on the ensemble engine, interrupted and resumed,
and `fracdem ensemble --grid` on the command line writing the same table."""

import os
import signal
import subprocess
import time

import numpy as np
import pytest

import fracdem
from conftest import LATTICE, RUNNER

# Long enough (about a second a run here) that the interrupt lands inside the second point.
SET = {"model.nx": 60, "model.ny": 24, "loading[1].group.x_above": 58.75, "stop.max_steps": 12000,
       "stop.broken_in_two": False, "checkpoint.every": 2000, "output": "[{type: csv, every: 500}]"}
GRID = {"bonds[0].k": [1.0, 2.0]}


def grid_args():
    args = []
    for k, v in SET.items():
        args += ["--set", f"{k}={'false' if v is False else v}"]
    return args + ["--grid", "bonds[0].k=1.0,2.0"]


def test_a_sweep_interrupted_in_its_second_point_resumes_and_skips_what_is_done(tmp_path):
    out = tmp_path / "sweep"
    cmd = [RUNNER, "ensemble", LATTICE, "--realizations", "2", "--out", str(out), "--jobs", "2", "--no-plots",
           *grid_args()]
    p = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    # Interrupt once the first point is done and the second has started.
    deadline = time.time() + 120
    while not (out / "point_0001" / "logs").is_dir():
        assert p.poll() is None, "the sweep ended before the interrupt: " + p.stderr.read()
        assert time.time() < deadline
        time.sleep(0.02)
    time.sleep(0.1)  # a run takes about 0.6 s here: well inside the second point
    p.send_signal(signal.SIGINT)
    _, err = p.communicate(timeout=120)
    assert p.returncode != 0, err
    first = (out / "point_0000" / "realizations.csv").read_text()
    assert first.count(",completed,") == 2
    done_runs = [(out / "point_0000" / f"realization_000{k}" / "run.json").read_text() for k in (0, 1)]
    table = fracdem.read_sweep(out).table
    assert list(table["status"][:2]) == ["completed", "completed"]
    assert "completed" not in set(table["status"][2:]) or len(table["status"]) < 4

    # The same sweep from Python continues it: the first point is not run again.
    result = fracdem.sweep(LATTICE, grid=GRID, seeds=2, out=out, set=SET, jobs=2)
    assert (out / "point_0000" / "realizations.csv").read_text().count('"finished earlier"') == 2
    assert [(out / "point_0000" / f"realization_000{k}" / "run.json").read_text() for k in (0, 1)] == done_runs
    t = result.table
    assert list(t["point"]) == [0, 0, 1, 1] and list(t["bonds[0].k"]) == [1.0, 1.0, 2.0, 2.0]
    assert list(t["seed"]) == [42, 43, 42, 43]
    assert set(t["status"]) == {"completed"} and set(t["steps"]) == {12000}
    # A stiffer lattice carries more stress at the same strain, realisation by realisation.
    assert np.all(t["stress_peak"][2:] > t["stress_peak"][:2])
    assert result.parameters == ["bonds[0].k"]


def test_the_command_lines_grid_and_the_band_plots(tmp_path):
    small = dict(SET, **{"model.nx": 30, "model.ny": 12, "loading[1].group.x_above": 28.75, "stop.max_steps": 1500})
    result = fracdem.sweep(LATTICE, grid={"bonds[0].k": [1.0, 2.0], "damping.gamma": [0.005, 0.05]}, seeds=2,
                           out=tmp_path / "s", set=small)
    assert len(result.points["point"]) == 4 and len(result.table["point"]) == 8
    assert result.label(3) == "bonds[0].k = 2, damping.gamma = 0.05"
    st = result.statistics(1)
    assert st["n"][0] == 2 and "stress_p95" in st
    result.plot_bands("strain", "stress", tmp_path / "bands.png")
    assert (tmp_path / "bands.png").stat().st_size > 5000
    with pytest.raises(FileNotFoundError, match="no sweep.csv"):
        fracdem.read_sweep(tmp_path)
    bad = subprocess.run([RUNNER, "ensemble", LATTICE, "--realizations", "1", "--grid", "bonds[0].k"],
                         capture_output=True, text=True)
    assert bad.returncode == 1 and "--grid expects key.path=v1,v2,..." in bad.stderr
