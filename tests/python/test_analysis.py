"""A Python callable as an analysis: its columns in the observables and the CSV, its errors."""

import numpy as np
import pytest

import fracdem
from conftest import LATTICE, LATTICE_SET


def mean_strain(s):
    bonds = s.bonds[0]
    intact = bonds["broken"] == 0
    return {"mean_bond_strain": float(np.mean(bonds["strain"][intact])),
            "max_bond_strain": float(np.max(bonds["strain"][intact]))}


def test_a_python_analysis_adds_columns_to_the_observables_and_the_csv(tmp_path, lattice_scene):
    s = fracdem.Session(lattice_scene)
    s.add_analysis(["mean_bond_strain", "max_bond_strain"], mean_strain)
    s.add_analysis("stretch_x", lambda s: float(np.max(s.particles["x"]) - np.min(s.particles["x"])))
    seen = {}

    def watch(s):
        if s.step_count == 800:
            seen.update(mean_strain(s), obs=s.observables())

    s.run(out=tmp_path / "run", every=100, callback=watch)
    assert seen["obs"]["mean_bond_strain"] == seen["mean_bond_strain"]
    assert seen["obs"]["max_bond_strain"] >= seen["obs"]["mean_bond_strain"] > 0
    run = fracdem.read_run(tmp_path / "run")
    obs = run.observables
    assert list(obs)[-3:] == ["mean_bond_strain", "max_bond_strain", "stretch_x"]
    k = int(np.flatnonzero(obs["step"] == 800)[0])
    assert obs["mean_bond_strain"][k] == pytest.approx(seen["mean_bond_strain"], rel=1e-10)
    assert obs["stretch_x"][0] == pytest.approx(29.5)  # nx = 30 rows offset by half a spacing


def test_an_analysis_that_raises_fails_the_run_cleanly_and_its_exception_is_raised(tmp_path, lattice_scene):
    def broken(s):
        if s.step_count >= 300:
            raise ZeroDivisionError("nothing to divide by")
        return 1.0

    s = fracdem.Session(lattice_scene)
    s.add_analysis("ratio", broken)
    with pytest.raises(ZeroDivisionError, match="nothing to divide by"):
        s.run(out=tmp_path / "run")
    run = fracdem.read_run(tmp_path / "run")
    assert run.status == "failed" and "analysis 'broken' (Python) raised" in run.info["stop_reason"]
    assert list(run.observables["step"]) == [0, 100, 200]


def test_an_analysis_that_returns_the_wrong_count_says_so(tmp_path, lattice_scene):
    s = fracdem.Session(lattice_scene)
    s.add_analysis(["a", "b"], lambda s: [1.0], name="short")
    message = r"analysis 'short' \(Python\) returned 1 values for its 2 columns"
    with pytest.raises(fracdem.Error, match=message):
        s.observables()  # observed on request
    with pytest.raises(fracdem.Error, match=message):
        s.run(out=tmp_path / "run")  # and on the steps the outputs write


def test_analyses_are_added_before_prepare_under_new_names(lattice_scene):
    s = fracdem.Session(lattice_scene)
    with pytest.raises(fracdem.SessionError, match="the column 'stress' exists already"):
        s.add_analysis("stress", lambda s: 0.0)
    s.prepare()
    with pytest.raises(fracdem.SessionError, match="after prepare"):
        s.add_analysis("later", lambda s: 0.0)
