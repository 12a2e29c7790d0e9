"""fracdem from Python: build, run and analyse discrete element simulations of fracture.

    import fracdem
    scene = fracdem.load("scenes/lattice_tension.yaml", set={"model.nx": 40})
    s = fracdem.Session(scene)
    s.prepare()
    s.step(100)
    x = s.particles["x"]              # a read-only view of the kernel's column, no copy
    print(s.observable("stress"))
    s.run(out="runs/tension")         # the rest of the run, outputs as the scene says

    run = fracdem.read_run("runs/tension")   # a finished run's tables and frames

The guide is docs/python.md; every function has its docstring.
"""

from ._fracdem import (  # noqa: F401  (the kernel's classes, re-exported)
    BuildError,
    CheckpointError,
    Error,
    InstabilityError,
    Scene,
    SceneError,
    SessionError,
    __version__,
    abi_version,
)
from .scenes import load, scene, scene_from_text  # noqa: F401
from .session import Session  # noqa: F401
from .run_reader import Run, read_run  # noqa: F401
from .sweep import Sweep, read_sweep, sweep  # noqa: F401

__all__ = [
    "BuildError",
    "CheckpointError",
    "Error",
    "InstabilityError",
    "Run",
    "Scene",
    "SceneError",
    "Session",
    "SessionError",
    "Sweep",
    "load",
    "read_run",
    "read_sweep",
    "scene",
    "scene_from_text",
    "sweep",
]
