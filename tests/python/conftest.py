"""Shared fixtures of the Python module's tests: where the sources and the build are, the runner, small scenes."""

import filecmp
import os
import subprocess

import pytest

SOURCE = os.environ.get("FRACDEM_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))
BINARY = os.environ.get("FRACDEM_BINARY_DIR", os.path.join(SOURCE, "build", "release"))
RUNNER = os.path.join(BINARY, "bin", "fracdem")

# The spring lattice in tension, shrunk to run in a fraction of a second (as
# scripts/compare-outputs shrinks it), with a checkpoint every 500 steps.
LATTICE = os.path.join(SOURCE, "scenes", "lattice_tension.yaml")
LATTICE_SET = {"model.nx": 30, "model.ny": 12, "loading[1].group.x_above": 28.75, "stop.max_steps": 1500,
               "checkpoint.every": 500}
# The small transverse ply, quasi-static, a few load steps.
PLY = os.path.join(SOURCE, "scenes", "transverse_ply.yaml")
PLY_SET = {"model.nx": 40, "model.ny": 4, "quasi_static.strain_step": 1.0e-3, "stop.max_steps": 10000}


def set_args(overrides):
    """A --set dict as the runner's arguments."""
    out = []
    for k, v in overrides.items():
        out += ["--set", f"{k}={v}"]
    return out


def run_cli(scene, out, overrides, *extra):
    """`fracdem run` on a scene; the CompletedProcess (stdout, stderr as text)."""
    return subprocess.run([RUNNER, "run", scene, "--out", str(out), "--quiet", *set_args(overrides), *extra],
                          capture_output=True, text=True)


# run.json names the scene file, the wall time and the libraries' paths: compared
# by the tests that need it, field by field; every other file byte for byte.
def _files(folder, ignore):
    out = set()
    for root, _, names in os.walk(folder):
        for n in names:
            rel = os.path.relpath(os.path.join(root, n), folder)
            if rel not in ignore:
                out.add(rel)
    return out


def same_files(a, b, ignore=("run.json", "run.log")):
    """The files (in subfolders too) two run folders have in common and differ in, and those only one has."""
    names_a, names_b = _files(a, ignore), _files(b, ignore)
    common = sorted(names_a & names_b)
    _, mismatch, errors = filecmp.cmpfiles(a, b, common, shallow=False)
    return {"common": common, "differ": mismatch + errors, "only": sorted(names_a ^ names_b)}


@pytest.fixture
def lattice_scene():
    import fracdem
    return fracdem.load(LATTICE, set=LATTICE_SET)
