"""fracdem.read_run: a finished run's tables, run.json and frames, checked against the session that wrote them."""

import numpy as np
import pytest

import fracdem
from conftest import LATTICE, LATTICE_SET, run_cli


def test_a_runs_folder_reads_back_as_the_session_saw_it(tmp_path):
    s = fracdem.Session(fracdem.load(LATTICE, set=LATTICE_SET))
    last = {}

    def keep(s):
        if s.step_count == 1000:  # a VTK frame step of this scene
            last.update(x=s.particles["x"].copy(), y=s.particles["y"].copy(), stress=s.observable("stress"),
                        strain=s.bonds[0]["strain"].copy(), broken=s.bonds[0]["broken"].copy(), breaks=len(s.breaks))

    s.run(out=tmp_path / "run", every=100, callback=keep)
    run = fracdem.read_run(tmp_path / "run")
    assert run.status == "completed" and run.info["steps"] == 1500
    obs = run.observables
    assert list(obs)[:3] == ["time", "step", "dt"]
    k = int(np.flatnonzero(obs["step"] == 1000)[0])
    assert obs["stress"][k] == pytest.approx(last["stress"], rel=1e-10)  # CSV keeps 12 significant digits
    assert run.parts() == ["particles", "bonds", "breaks"]
    times = run.times("particles")
    assert list(times) == [0.0, 250.0, 375.0]  # t = step · dt, dt = 0.25
    particles = run.frame(1, "particles")
    np.testing.assert_allclose(particles.points[:, 0], last["x"], rtol=0, atol=1e-12)
    np.testing.assert_allclose(particles.points[:, 1], last["y"], rtol=0, atol=1e-12)
    bonds = run.frame(1, "bonds")
    intact = last["broken"] == 0  # the frames draw intact bonds only
    assert bonds.lines.shape == (np.count_nonzero(intact), 2)
    np.testing.assert_allclose(bonds.cell_data["strain"], last["strain"][intact], rtol=1e-6, atol=1e-12)
    assert len(run.frame(1, "breaks").points) == last["breaks"]
    breaks = run.breaks
    assert np.count_nonzero(breaks["step"] <= 1000) == last["breaks"]
    assert set(breaks["cause"]) <= {"strain", "rotation", "both"}
    assert breaks["bond_law"][0] == "central_spring"  # text columns stay text


def test_a_run_cut_short_loses_only_its_last_partial_row(tmp_path):
    out = tmp_path / "run"
    assert run_cli(LATTICE, out, LATTICE_SET).returncode == 0
    text = (out / "observables.csv").read_text()
    (out / "observables.csv").write_text(text + "1,2,3")  # a row a killed run left half written
    obs = fracdem.read_run(out).observables
    assert len(obs["step"]) == text.count("\n") - 1


def test_a_folder_without_a_run_is_refused_by_name(tmp_path):
    with pytest.raises(FileNotFoundError, match="no run.json"):
        fracdem.read_run(tmp_path)
    assert run_cli(LATTICE, tmp_path / "run", dict(LATTICE_SET, output="[{type: csv, every: 100}]")).returncode == 0
    with pytest.raises(KeyError, match="no 'bonds' frames"):
        fracdem.read_run(tmp_path / "run").frame(0, "bonds")
