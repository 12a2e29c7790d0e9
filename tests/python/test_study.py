"""fracdem.study, the study scripts' shared parts: runs in worker processes, skipping what is done."""

import fracdem
from fracdem import study
from conftest import LATTICE, LATTICE_SET, RUNNER

SETS = [f"{k}={v}" for k, v in LATTICE_SET.items()]


def test_runs_run_once_and_rerun_when_their_scene_changes(tmp_path):
    runs = [study.Run("k1", LATTICE, SETS + ["bonds[0].k=1.0"]), study.Run("k2", LATTICE, SETS + ["bonds[0].k=2.0"])]
    quiet = lambda *a: None  # noqa: E731
    states, _ = study.run_all(runs, tmp_path, jobs=2, say=quiet)
    assert states == {"k1": "ran", "k2": "ran"}
    states, _ = study.run_all(runs, tmp_path, jobs=2, say=quiet)
    assert states == {"k1": "skipped", "k2": "skipped"}
    runs[1] = study.Run("k2", LATTICE, SETS + ["bonds[0].k=3.0"])
    states, _ = study.run_all(runs, tmp_path, jobs=2, say=quiet)
    assert states == {"k1": "skipped", "k2": "ran"}
    r = study.result(runs[1], tmp_path)
    assert isinstance(r, fracdem.Run) and r.status == "completed" and r.observables["step"][-1] == 1500
    bad = study.Run("bad", LATTICE, SETS + ["bonds[0].k=stiff"])
    states, _ = study.run_all([bad], tmp_path, say=quiet)
    assert states["bad"].startswith("failed (SceneError") and "bonds[0].k" in states["bad"]


def test_the_runners_command_line_writes_what_the_module_writes(tmp_path):
    run = study.Run("k1", LATTICE, SETS)
    quiet = lambda *a: None  # noqa: E731
    study.run_all([run], tmp_path / "module", say=quiet)
    study.run_all([run], tmp_path / "runner", runner=RUNNER, say=quiet)
    for name in ("observables.csv", "breaks.csv", "scene.resolved.yaml"):
        assert (tmp_path / "module" / "k1" / name).read_bytes() == (tmp_path / "runner" / "k1" / name).read_bytes()
