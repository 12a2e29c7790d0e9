"""The session from Python: zero-copy views, stepping, the run with a callback,
checkpoints, threads. Every comparison with `fracdem run` is byte for byte."""

import json
import os
import signal

import numpy as np
import pytest

import fracdem
from conftest import LATTICE, LATTICE_SET, PLY, PLY_SET, run_cli, same_files


def address(a):
    return a.__array_interface__["data"][0]


def test_columns_are_read_only_views_of_the_kernels_storage(lattice_scene):
    s = fracdem.Session(lattice_scene)
    s.prepare()
    x = s.particles["x"]
    assert not x.flags.writeable and not x.flags.owndata
    with pytest.raises(ValueError):
        x[0] = 1.0
    # No copy: the same memory on every call, and after steps (the storage never moves).
    assert address(s.particles["x"]) == address(x)
    before = x.copy()
    s.step(200)
    assert address(s.particles["x"]) == address(x)
    assert not np.array_equal(x, before)  # the view shows the state as it is now
    # The array keeps the session alive: the base chain ends at the session.
    base = x
    while isinstance(base, np.ndarray):
        base = base.base
    assert base is s
    bonds = s.bonds[0]
    assert bonds["law"] == "central_spring"
    assert address(s.bonds[0]["strain"]) == address(bonds["strain"])
    assert len(bonds["i"]) == len(bonds["strain"]) and "phi_i" not in bonds  # no beam columns for springs
    assert s.particles.names[:2] == ["x", "y"] and "omega" not in s.particles


def test_a_view_outlives_its_session_variable(lattice_scene):
    s = fracdem.Session(lattice_scene)
    s.prepare()
    x = s.particles["x"]
    expected = x.copy()
    del s
    np.testing.assert_array_equal(x, expected)  # still valid: the array holds the session


def test_breaks_are_a_record_array_of_the_kernels_list(lattice_scene):
    s = fracdem.Session(lattice_scene)
    s.prepare()
    s.step(1500)
    b = s.breaks
    assert len(b) == s.observable("broken_bonds") > 0
    assert b.dtype.names == ("step", "time", "element", "table", "bond", "x", "y", "cause", "bond_strain",
                             "bond_force", "strain")
    assert np.all(np.diff(b["step"]) >= 0)
    # At the break: a stretched spring (k = 1, l0 = 1: force = strain), and the specimen's strain, which
    # grows with the step at the scene's constant pulling speed.
    assert np.all(b["bond_strain"] > 0)
    np.testing.assert_allclose(b["bond_force"], b["bond_strain"], rtol=1e-12)
    assert np.all(np.isfinite(b["strain"])) and np.all(np.diff(b["strain"]) >= 0) and b["strain"][-1] > 0
    assert s.break_cause_names[b["cause"][0]] == "strain"
    broken = s.bonds[0]["broken"]
    assert np.count_nonzero(broken) == len(b) and np.all(broken[b["bond"]] > 0)


def test_stepping_then_running_writes_what_fracdem_run_writes(tmp_path):
    cli = run_cli(LATTICE, tmp_path / "cli", LATTICE_SET, "--threads", "2")
    assert cli.returncode == 0, cli.stderr
    s = fracdem.Session(fracdem.load(LATTICE, set=LATTICE_SET), threads=2)
    r = s.run(out=tmp_path / "py")
    assert r["status"] == "completed" and r["stop_reason"] == "max_steps reached"
    cmp = same_files(tmp_path / "py", tmp_path / "cli")
    assert cmp["differ"] == [] and cmp["only"] == [] and "checkpoints/" not in cmp["common"]
    info = json.loads((tmp_path / "py" / "run.json").read_text())
    assert info["status"] == "completed"


def test_a_callback_sees_the_session_and_can_stop_the_run(tmp_path, lattice_scene):
    seen = []

    def watch(s):
        seen.append((s.step_count, s.observable("stress")))
        return s.step_count < 1000

    s = fracdem.Session(lattice_scene)
    r = s.run(out=tmp_path / "run", every=250, callback=watch)
    assert [k for k, _ in seen] == [250, 500, 750, 1000]
    assert r["status"] == "completed" and r["stop_reason"] == "stopped by the watcher" and r["steps"] == 1000
    run = fracdem.read_run(tmp_path / "run")
    assert run.status == "completed"
    assert run.observables["step"][-1] == 1000  # the final state is written


def test_until_stops_at_a_time(lattice_scene):
    s = fracdem.Session(lattice_scene)
    r = s.run(until=100.0)  # dt = 0.25: 400 steps
    assert r["steps"] == 400 and s.time == pytest.approx(100.0)


def test_a_callback_that_raises_stops_the_run_cleanly_and_the_exception_reaches_the_caller(tmp_path, lattice_scene):
    class Boom(Exception):
        pass

    def watch(s):
        if s.step_count == 700:
            raise Boom("the analysis found what it looked for")

    s = fracdem.Session(lattice_scene)
    with pytest.raises(Boom, match="found what it looked for"):
        s.run(out=tmp_path / "run", every=100, callback=watch)
    run = fracdem.read_run(tmp_path / "run")
    assert run.status == "failed"
    assert "the Python callback raised" in run.info["stop_reason"]
    obs = run.observables
    assert list(obs["step"]) == [0, 100, 200, 300, 400, 500, 600, 700]  # complete rows, the last one written
    assert run.frames and run.frame(-1).points.shape[1] == 3  # the frames are closed and readable


def test_ctrl_c_in_a_run_stops_it_as_sigint_stops_fracdem_run(tmp_path, lattice_scene):
    def watch(s):
        if s.step_count == 600:
            os.kill(os.getpid(), signal.SIGINT)  # as a Ctrl-C at the terminal

    s = fracdem.Session(lattice_scene)
    with pytest.raises(KeyboardInterrupt):
        s.run(out=tmp_path / "run", every=100, callback=watch)
    run = fracdem.read_run(tmp_path / "run")
    assert run.status == "interrupted"
    # A checkpoint of the step it stopped at, from which the run continues.
    assert (tmp_path / "run" / "checkpoints" / "step_000000000600.fdc").is_file()
    assert fracdem.Session.from_checkpoint(tmp_path / "run" / "checkpoints" / "step_000000000600.fdc").step_count == 600


def test_the_quasi_static_driver_calls_back_after_load_steps(tmp_path):
    steps = []
    s = fracdem.Session(fracdem.load(PLY, set=PLY_SET))
    assert s.quasi_static
    r = s.run(every=2, callback=lambda s: steps.append((s.load_step, s.applied_strain)) or len(steps) < 3)
    assert [k for k, _ in steps] == [2, 4, 6]
    assert r["stop_reason"] == "stopped by the watcher"
    strain = [e for _, e in steps]
    assert strain == sorted(strain) and strain[0] > 0


def test_a_checkpoint_from_python_continues_bit_identically(tmp_path, lattice_scene):
    a = fracdem.Session(lattice_scene)
    a.prepare()
    a.step(700)
    a.write_checkpoint(str(tmp_path / "at700.fdc"))
    a.step(500)
    b = fracdem.Session.from_checkpoint(tmp_path / "at700.fdc")
    assert b.restarted and b.step_count == 700
    b.step(500)
    for name in ("x", "y", "vx", "vy", "fx", "fy"):
        assert np.array_equal(a.particles[name], b.particles[name]), name
    assert np.array_equal(a.bonds[0]["broken"], b.bonds[0]["broken"])
    # A checkpoint cannot go into a session that has stepped.
    with pytest.raises(fracdem.SessionError, match="freshly built session"):
        a.restore(str(tmp_path / "at700.fdc"))


def test_misuse_is_a_session_error_with_the_kernels_message(lattice_scene):
    s = fracdem.Session(lattice_scene)
    with pytest.raises(fracdem.SessionError, match=r"before prepare\(\)"):
        s.step(1)
    s.prepare()
    with pytest.raises(fracdem.SessionError, match="no observable 'strss'; this session has: time, step"):
        s.observable("strss")
    with pytest.raises(fracdem.SessionError, match="no particle column 'z'"):
        s.particles["z"]
    with pytest.raises(fracdem.SessionError, match="no rotational degrees of freedom"):
        s.particles["omega"]
    with pytest.raises(ValueError, match="every must be a positive"):
        s.run(every=0)
    with pytest.raises(TypeError, match="expected a fracdem.Scene"):
        fracdem.Session("scenes/lattice_tension.yaml")


def test_velocities_are_set_between_steps_consistently(lattice_scene):
    kicked, plain = fracdem.Session(lattice_scene), fracdem.Session(lattice_scene)
    for s in (kicked, plain):
        s.prepare()
        s.step(100)
    n = len(kicked.particles["x"])
    kick = 1e-3
    kicked.set_velocities(kicked.particles["vx"] + kick, kicked.particles["vy"])
    plain.set_velocities(plain.particles["vx"], plain.particles["vy"])  # the same restart, no kick
    x0 = kicked.particles["x"].copy()
    for s in (kicked, plain):
        s.step(1)
    # Velocity Verlet: the kick moves a free particle by kick · dt more, less the
    # viscous damping's share γ dt / 2 = 6e-4 of it (γ = 0.005, dt = 0.25).
    free = (kicked.particles["x0"] > 1) & (kicked.particles["x0"] < 28)
    extra = (kicked.particles["x"] - plain.particles["x"])[free]
    np.testing.assert_allclose(extra, kick * 0.25 * (1 - 0.005 * 0.25 / 2), rtol=1e-6)
    held = ~free & (kicked.particles["x0"] < 0.75)  # the clamped left edge keeps its prescribed motion
    np.testing.assert_array_equal(kicked.particles["x"][held], plain.particles["x"][held])
    assert np.any(kicked.particles["x"] != x0)
    with pytest.raises(fracdem.SessionError, match=r"expected 360 values each, found 3 and 360"):
        kicked.set_velocities([1.0, 2.0, 3.0], np.zeros(n))
    with pytest.raises(fracdem.SessionError, match=r"vx\[0\] is nan"):
        kicked.set_velocities(np.full(n, np.nan), np.zeros(n))


def test_changed_continues_the_state_with_a_new_parameter(tmp_path, lattice_scene):
    a = fracdem.Session(lattice_scene)
    a.prepare()
    a.step(600)
    # The same parameters: the continuation is the uninterrupted run, bit for bit.
    same = a.changed(set={})
    b = fracdem.Session(lattice_scene)
    b.prepare()
    b.step(600)
    same.step(300)
    b.step(300)
    assert np.array_equal(same.particles["x"], b.particles["x"])
    # A stiffer damping from step 600 on: the state at 600 is kept, the motion after it differs.
    c = a.changed(set={"damping.gamma": 0.5})
    assert c.step_count == 600 and np.array_equal(c.particles["x"], a.particles["x"])
    assert any("restarting despite a change: scene damping.gamma" in w for w in c.warnings)
    c.step(300)
    a.step(300)
    ke_damped = np.sum(c.particles["vx"] ** 2 + c.particles["vy"] ** 2)
    ke = np.sum(a.particles["vx"] ** 2 + a.particles["vy"] ** 2)
    assert ke_damped < ke


def test_a_named_group_moves_rigidly(tmp_path):
    s = fracdem.Session(fracdem.load(PLY, set=PLY_SET))
    s.prepare()
    names = s.particles.group_names
    assert names, "the transverse ply names its groups"
    bit = 1 << 0
    members = (s.particles.group & bit) != 0
    before = s.particles["y"].copy()
    moved = s.move_group(names[0], 0.0, 1e-6)
    assert moved == np.count_nonzero(members) > 0
    np.testing.assert_array_equal(s.particles["y"][~members], before[~members])
    np.testing.assert_allclose(s.particles["y"][members] - before[members], 1e-6, rtol=1e-9)
    with pytest.raises(fracdem.SessionError, match="no group 'nowhere'; the model has"):
        s.move_group("nowhere", 0, 0)


def test_stepping_on_two_threads_gives_the_one_threads_state_bit_for_bit(lattice_scene):
    one, two = fracdem.Session(lattice_scene, threads=1), fracdem.Session(lattice_scene, threads=2)
    for s in (one, two):
        s.prepare()
        s.step(1200)
    for name in ("x", "y", "vx", "vy", "fx", "fy"):
        assert np.array_equal(one.particles[name], two.particles[name]), name
    assert np.array_equal(one.breaks, two.breaks)
