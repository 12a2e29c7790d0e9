"""Scenes from Python: from a file with --set, from dicts and lists, and their errors.

A scene from dicts must run exactly as the same scene from a file (every output
file byte for byte), and every bad scene of tests/input/bad_scenes must give,
from Python, the messages `fracdem run` prints.
"""

import glob
import os

import numpy as np
import pytest

import fracdem
from conftest import LATTICE, LATTICE_SET, SOURCE, run_cli, same_files

# A small spring lattice pulled apart, as a scene file and as the same tree of dicts.
LATTICE_TEXT = """\
fracdem: 1
seed: 7
model: {type: triangular_lattice, nx: 12, ny: 6, spacing: 1.0, fibre_fraction: 0.6, density: 1.0}
damping: {type: viscous, gamma: 0.01}
bonds: [{type: central_spring, k: 1.0}]
fracture: [{type: strain_rotation, eps_max: {weibull: {scale: 0.02, shape: 4}}}]
integrator: {type: velocity_verlet, dt: 0.05}
loading:
  - {type: velocity, group: {x_below: 0.25}, v: [0, 0], dofs: x}
  - {type: velocity, group: {x_above: 10.75}, v: [0.01, 0], dofs: x}
output: [{type: csv, every: 50}, {type: vtk, every: 400}]
stop: {max_steps: 800}
"""

LATTICE_TREE = {
    "fracdem": 1,
    "seed": 7,
    "model": {"type": "triangular_lattice", "nx": 12, "ny": 6, "spacing": 1.0, "fibre_fraction": 0.6,
              "density": 1.0},
    "bonds": [{"type": "central_spring", "k": 1.0}],
    "fracture": [{"type": "strain_rotation", "eps_max": {"weibull": {"scale": 0.02, "shape": 4}}}],
    "damping": {"type": "viscous", "gamma": 0.01},
    "integrator": {"type": "velocity_verlet", "dt": 0.05},
    "loading": [
        {"type": "velocity", "group": {"x_below": 0.25}, "v": (0, 0), "dofs": "x"},
        # a tuple and a numpy array stand for lists
        {"type": "velocity", "group": {"x_above": 10.75}, "v": np.array([0.01, 0.0]), "dofs": "x"},
    ],
    "output": [{"type": "csv", "every": 50}, {"type": "vtk", "every": 400}],
    "stop": {"max_steps": 800},
}


def test_a_scene_from_dicts_runs_as_the_same_scene_from_a_file(tmp_path):
    path = tmp_path / "lattice.yaml"
    path.write_text(LATTICE_TEXT)
    from_file = fracdem.load(path)
    from_tree = fracdem.scene(LATTICE_TREE, name="lattice in Python")
    assert from_tree.resolved_yaml() == from_file.resolved_yaml()
    for scene, out in ((from_file, tmp_path / "file"), (from_tree, tmp_path / "tree")):
        r = fracdem.Session(scene).run(out=out)
        assert r["status"] == "completed" and r["steps"] == 800
    cmp = same_files(tmp_path / "file", tmp_path / "tree")
    assert "observables.csv" in cmp["common"] and "scene.pvd" in cmp["common"]
    assert cmp["differ"] == [] and cmp["only"] == []


def test_set_overrides_are_the_command_lines(tmp_path):
    s = fracdem.load(LATTICE, set=LATTICE_SET)
    fracdem.Session(s).run(out=tmp_path / "py")
    cli = run_cli(LATTICE, tmp_path / "cli", LATTICE_SET)
    assert cli.returncode == 0, cli.stderr
    cmp = same_files(tmp_path / "py", tmp_path / "cli")
    assert len(cmp["common"]) >= 8 and cmp["differ"] == [] and cmp["only"] == []
    # A list of "key=value" strings is the same as the dict; seed= as --seed.
    as_list = fracdem.load(LATTICE, set=[f"{k}={v}" for k, v in LATTICE_SET.items()], seed=5)
    assert as_list.seed == 5
    assert as_list.resolved_yaml() == fracdem.load(LATTICE, set=LATTICE_SET, seed=5).resolved_yaml()


def test_a_tree_reports_every_error_at_once_by_key_path():
    tree = dict(LATTICE_TREE, integrator={"type": "velocity_verlet", "dt": -1.0},
                bonds=[{"type": "central_spring", "k": "stiff"}])
    with pytest.raises(fracdem.SceneError) as e:
        fracdem.scene(tree, name="broken lattice")
    keys = [i["key"] for i in e.value.issues]
    assert keys == ["bonds[0].k", "integrator.dt"]
    for issue in e.value.issues:
        assert issue["file"] == "broken lattice" and issue["line"] == 0
        assert issue["text"] in str(e.value)
    assert "expected a number" in e.value.issues[0]["message"] and "'stiff'" in e.value.issues[0]["message"]
    assert len(str(e.value).splitlines()) == 2


def test_values_python_cannot_put_in_a_scene_are_named_by_key_path():
    with pytest.raises(fracdem.SceneError, match=r"model\.nx: expected a dict, list, string, number, boolean or None, "
                                                 r"found a object"):
        fracdem.scene(dict(LATTICE_TREE, model=dict(LATTICE_TREE["model"], nx=object())))
    with pytest.raises(fracdem.SceneError, match=r"model: expected string keys, found the key 3"):
        fracdem.scene(dict(LATTICE_TREE, model={3: "x"}))
    with pytest.raises(TypeError, match="expected a dict of scene blocks"):
        fracdem.scene([1, 2])


BAD_SCENES = sorted(glob.glob(os.path.join(SOURCE, "tests", "input", "bad_scenes", "*.yaml")))


@pytest.mark.parametrize("path", BAD_SCENES, ids=[os.path.basename(p) for p in BAD_SCENES])
def test_every_bad_scene_gives_the_runners_messages(path, tmp_path):
    cli = run_cli(path, tmp_path / "cli", {}, "--dry-run")
    assert cli.returncode != 0
    # The runner's lines without its summary line ("fracdem: N errors in ...").
    expected = [l for l in cli.stderr.splitlines() if l and not l.startswith("fracdem: ")]
    assert expected, cli.stderr
    with pytest.raises(fracdem.Error) as e:
        fracdem.Session(fracdem.load(path))  # a scene error at load, a build error at the build
    assert str(e.value).splitlines() == expected
