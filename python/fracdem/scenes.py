"""Scenes from files, from YAML text, or from dicts and lists built in Python.

All three go through the kernel's one scene loader: the same schema, the same
defaults, the same messages. A scene built from dicts has no lines, so its
errors are located by key path ("bonds[0].E"). Every error of a scene is
reported at once, as one fracdem.SceneError whose message lists them and whose
.issues holds them one by one.
"""

import json
import os

from . import _fracdem


def _set_options(set):
    """--set overrides from a dict {"key.path": value} (or a list of "key=value")."""
    if set is None:
        return []
    if isinstance(set, (list, tuple)):
        return [str(s) for s in set]
    out = []
    for key, value in set.items():
        out.append(f"{key}={_yaml_value(value)}")
    return out


def _yaml_value(value):
    """A Python value as the YAML text --set reads: strings as given, the rest as JSON (a subset of YAML)."""
    if isinstance(value, str):
        return value
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, float):
        return repr(value)  # round-trips exactly
    if hasattr(value, "tolist"):  # numpy scalars and arrays
        value = value.tolist()
    return json.dumps(value)


def load(path, set=None, seed=None):
    """Reads and checks the scene file `path`.

    set: overrides applied before validation, as `fracdem run --set`: a dict
        {"model.nx": 40, "bonds[0].E": 2e9} (strings are YAML text as on the
        command line; other values are written exactly) or a list of
        "key.path=value" strings.
    seed: replaces the scene's seed, as `--seed`.
    Raises fracdem.SceneError listing every error of the scene.
    """
    return _fracdem._load_file(os.fspath(path), _set_options(set), seed)


def scene(tree, name="scene built in Python", set=None, seed=None):
    """Checks a scene given as dicts and lists with the schema of a scene file.

    tree: {"fracdem": 1, "model": {"type": "triangular_lattice", ...}, ...}; keys
        are strings, values dicts, lists (tuples, 1-D numpy arrays), strings,
        numbers, booleans or None.
    name: stands in for the file name in messages and in run.json.
    set, seed: as for load().
    """
    if not isinstance(tree, dict):
        raise TypeError(f"fracdem.scene: expected a dict of scene blocks, found {type(tree).__name__}")
    return _fracdem._load_tree(tree, name, _set_options(set), seed)


def scene_from_text(text, name="scene text", set=None, seed=None):
    """Checks a scene given as YAML text; errors carry `name`, line and column."""
    return _fracdem._load_text(text, name, _set_options(set), seed)
