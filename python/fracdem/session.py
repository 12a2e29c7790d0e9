"""The session: one simulation, built from a checked scene, stepped or run."""

import os

from . import _fracdem
from .scenes import scene_from_text


class Particles:
    """The particle columns by name, as read-only numpy views of the kernel's storage.

    s.particles["x"] is the kernel's own array (no copy) and stays valid for the
    session's life: the particle storage never moves. It changes as the session
    steps; take .copy() to keep a state. s.particles.names lists the columns.
    """

    def __init__(self, session):
        self._session = session

    def __getitem__(self, name):
        return self._session._particle(name)

    def __contains__(self, name):
        return name in self.names

    def __iter__(self):
        return iter(self.names)

    def __len__(self):
        return len(self.names)

    @property
    def names(self):
        return self._session.particle_column_names()

    @property
    def group(self):
        """The group bit flags per particle (bit k: membership of group_names[k])."""
        return self._session.group()

    @property
    def group_names(self):
        return self._session.group_names


class Session(_fracdem._Session):
    """A simulation built from a fracdem.Scene.

        s = fracdem.Session(fracdem.load("scenes/lattice_tension.yaml"), threads=2)
        s.prepare()        # boundary conditions at t = 0, neighbours, the time-step check, initial forces
        s.step(100)        # 100 passes through the step pipeline
        s.run(out="run")   # the rest as `fracdem run` does it: stop conditions, outputs, checkpoints

    Columns come out as read-only numpy views without a copy: s.particles["x"],
    s.bonds[k]["strain"], s.contacts["normal_force"], s.breaks. Particle and
    bond columns stay valid for the session's life; the contact table may be
    rebuilt and the list of breaks grow at any step, so views of those are
    valid until the next step (take .copy() to keep them).

    threads: the kernel's OpenMP threads for step() and run(); results are
    bit-identical for any count.
    """

    def __init__(self, scene, threads=1):
        if not isinstance(scene, _fracdem.Scene):
            raise TypeError("fracdem.Session: expected a fracdem.Scene (from fracdem.load() or fracdem.scene()), "
                            f"found {type(scene).__name__}")
        super().__init__(scene)
        self.threads = int(threads)

    @classmethod
    def from_checkpoint(cls, path, threads=1, allow_changes=False):
        """A session restored from the checkpoint `path`, built from the scene stored in it.

        It continues bit-identically to the run that wrote the checkpoint.
        """
        text, name = _fracdem._checkpoint_scene(os.fspath(path))
        s = cls(scene_from_text(text, name=name), threads=threads)
        s.restore(os.fspath(path), allow_changes=allow_changes)
        return s

    # --- Stepping ---------------------------------------------------------------

    def step(self, n=1):
        """Takes n steps (needs prepare()). A blown-up state raises fracdem.InstabilityError."""
        self._step(int(n), self.threads)

    def run(self, out=None, until=None, every=1, callback=None, quiet=True, threads=None):
        """The run as `fracdem run` does it, from the current state to the scene's stop conditions.

        out: the folder for the scene's outputs, checkpoints and run.json (None: write nothing).
        until: stop earlier, at this simulated time (s) in a dynamic run, at this
            applied strain in a quasi-static one.
        callback: f(session), called every `every` steps (every `every` load steps
            in a quasi-static run) after that step's outputs; returning False stops
            the run there (a normal end: final outputs written, run.json "completed").
            An exception in it stops the run cleanly (the state written, outputs
            closed, run.json "failed") and is raised here. Ctrl-C stops as SIGINT
            stops `fracdem run` (a checkpoint, outputs closed) and raises KeyboardInterrupt.
        Returns a dict: status ("completed", "interrupted", "failed"), stop_reason, steps, wall_seconds.
        A failed run (an instability, a plugin's error) raises fracdem.Error with
        its reason after closing the outputs.
        """
        if every is None or int(every) < 1:
            raise ValueError(f"Session.run: every must be a positive number of steps, found {every!r}")
        r = self._run("" if out is None else os.fspath(out), int(self.threads if threads is None else threads),
                      bool(quiet), callback, int(every), None if until is None else float(until))
        if r["status"] == "failed":
            raise _fracdem.Error(r["stop_reason"])
        return r

    def add_analysis(self, columns, fn, name=None):
        """Adds an analysis written in Python: fn(session) on every observation step.

        columns: the names of the columns it adds (a string for one); they follow
            the scene's observables in observables.csv and in observables().
        fn: returns a number (one column), a sequence of numbers, or a dict
            {column: number}; it reads the session (views, observables) and must
            not step it. An exception in it stops a run cleanly and is raised.
        Before prepare(). Slower than a C++ analysis plugin (a Python call per
        observation); for what runs on every step of a long run, write one.
        """
        if isinstance(columns, str):
            columns = [columns]
        columns = [str(c) for c in columns]
        self._add_analysis(name or getattr(fn, "__name__", "python"), columns, fn)

    # --- Changing the state ------------------------------------------------------

    def set_velocities(self, vx, vy):
        """Sets every particle's velocity (arrays of n values) between steps.

        The forces of the new state are evaluated and the integrator's history
        starts over from it, as after prepare(); prescribed components are set
        again by their loadings at the next step.
        """
        self._set_velocities(vx, vy)

    def changed(self, set, threads=None):
        """A new session that continues this one's state with changed parameters.

        set: --set overrides as for fracdem.load(), e.g. {"damping.gamma": 0.1} or
            {"loading[1].v": [0.02, 0]}. In a quasi-static run, call it between
            load steps (from a run's callback, or after run(until=...)).
        The state (positions, velocities, bonds and their history, breaks, the
        drivers' counters) is carried over as a checkpoint restored with the
        changes allowed; what a plugin drew from its parameters at the start
        (Weibull thresholds, a random layout) stays as it was drawn. This session
        is left as it is.
        """
        scene = scene_from_text(self.scene.resolved_yaml(), name=self.scene.file, set=set)
        s = type(self)(scene, threads=self.threads if threads is None else threads)
        s._restore_data(self._checkpoint_data(), f"{self.scene.file} at step {self.step_count}", True)
        return s

    # --- Looking ----------------------------------------------------------------

    @property
    def particles(self):
        """The particle columns by name (read-only numpy views, no copy)."""
        return Particles(self)

    @property
    def bonds(self):
        """One dict per bond table (one per bond law, in scene order): law, family and the columns as views."""
        return self._bond_tables()

    @property
    def contacts(self):
        """The contact law's candidate pairs: i, j and the slots (overlap, normal_force, fxi, ...), as views.

        Valid until the next step: the list is rebuilt as particles move.
        """
        return self._contacts()

    @property
    def breaks(self):
        """Every break so far, a numpy record array (step, time, element, table, bond, x, y, cause,
        bond_strain, bond_force, strain).

        cause indexes break_cause_names; bond_strain and bond_force are the element's strain and axial force
        when it broke, strain the specimen's at that step. Valid until the next step (the list grows).
        """
        return self._breaks()

    def __repr__(self):
        return (f"<fracdem.Session {self.scene.file}: step {self.step_count}, t = {self.time:g} s"
                f"{', quasi-static' if self.quasi_static else ''}>")
