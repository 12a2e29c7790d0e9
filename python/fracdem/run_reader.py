"""Reading a finished run's folder: its tables, run.json and VTK frames as numpy arrays.

    run = fracdem.read_run("runs/tension")
    run.observables["stress"]           # a column of observables.csv, as a float array
    run.breaks["cause"]                 # breaks.csv, text columns as str arrays
    run.info["status"]                  # run.json
    run.tables["cracks"]                # any other CSV the run's analyses wrote
    f = run.frame(-1, "bonds")          # the last bond frame: points, lines, point/cell/field data
    f.cell_data["strain"]

Nothing here parses a file the kernel did not write; a folder with no run in
it is an error naming what is missing.
"""

import csv
import json
import os
import xml.etree.ElementTree as ET

import numpy as np


def _column(values):
    """A CSV column as a float array when every value is a number (empty: NaN), else as str."""
    try:
        return np.array([float(v) if v != "" else np.nan for v in values], dtype=float)
    except ValueError:
        return np.array(values, dtype=str)


def read_table(path):
    """A CSV file with a header row as a dict {column: numpy array}, in the file's column order.

    A last row cut short (a run killed while writing) is left out.
    """
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    if not rows:
        return {}
    header = rows[0]
    body = [r for r in rows[1:] if len(r) == len(header)]
    return {name: _column([r[k] for r in body]) for k, name in enumerate(header)}


class Frame:
    """One VTK frame: a .vtp file of the run, read with the vtk module.

    points: (n, 3) float array; lines: (m, 2) int array of point indices (bonds)
    or None; polys: a list of point-index arrays (polygon particles) or None;
    point_data, cell_data, field_data: dicts {name: numpy array}. time: the
    frame's time in scene.pvd; part: "particles", "bonds", ...; file: its path.
    """

    def __init__(self, path, time, part):
        self.file = path
        self.time = time
        self.part = part
        self._read()

    def _read(self):
        from vtkmodules.util.numpy_support import vtk_to_numpy
        from vtkmodules.vtkIOXML import vtkXMLPolyDataReader

        reader = vtkXMLPolyDataReader()
        reader.SetFileName(self.file)
        reader.Update()
        data = reader.GetOutput()
        if data is None or reader.GetErrorCode() != 0:
            raise OSError(f"{self.file}: not a readable VTK polydata file")

        def arrays(attributes):
            out = {}
            for k in range(attributes.GetNumberOfArrays()):
                a = attributes.GetAbstractArray(k)
                if a is None:
                    continue
                if a.IsA("vtkStringArray"):
                    out[a.GetName()] = np.array([a.GetValue(i) for i in range(a.GetNumberOfValues())], dtype=str)
                else:
                    out[a.GetName()] = vtk_to_numpy(a)
            return out

        pts = data.GetPoints()
        self.points = vtk_to_numpy(pts.GetData()) if pts is not None else np.zeros((0, 3))
        self.point_data = arrays(data.GetPointData())
        self.cell_data = arrays(data.GetCellData())
        self.field_data = arrays(data.GetFieldData())
        self.lines = self._cells(data.GetLines(), vtk_to_numpy, fixed=2)
        self.polys = self._cells(data.GetPolys(), vtk_to_numpy, fixed=None)

    @staticmethod
    def _cells(cells, vtk_to_numpy, fixed):
        if cells is None or cells.GetNumberOfCells() == 0:
            return None
        offsets = vtk_to_numpy(cells.GetOffsetsArray())
        conn = vtk_to_numpy(cells.GetConnectivityArray())
        if fixed is not None and np.all(np.diff(offsets) == fixed):
            return conn.reshape(-1, fixed)
        return [conn[offsets[k]:offsets[k + 1]] for k in range(len(offsets) - 1)]

    def __repr__(self):
        return f"<fracdem.Frame {self.part} t = {self.time:g}: {len(self.points)} points, {os.path.basename(self.file)}>"


class Run:
    """A run's folder. See read_run()."""

    def __init__(self, folder):
        self.folder = os.fspath(folder)
        info = os.path.join(self.folder, "run.json")
        if not os.path.isfile(info):
            raise FileNotFoundError(f"{self.folder}: no run.json, so no fracdem run was written here")
        with open(info) as f:
            self.info = json.load(f)
        self._tables = None
        self._frames = None

    @property
    def tables(self):
        """Every CSV table of the folder by file name without .csv: observables, breaks, the analyses' own."""
        if self._tables is None:
            self._tables = {}
            for name in sorted(os.listdir(self.folder)):
                if name.endswith(".csv"):
                    self._tables[name[:-4]] = read_table(os.path.join(self.folder, name))
        return self._tables

    @property
    def observables(self):
        """observables.csv: {column: float array} (an empty dict when the scene wrote no CSV)."""
        return self.tables.get("observables", {})

    @property
    def breaks(self):
        """breaks.csv: {column: array}; step, time, element, bond, x, y as floats, the rest as str."""
        return self.tables.get("breaks", {})

    @property
    def status(self):
        """run.json's status: "completed", "interrupted", "failed", or "running" (still running, or killed)."""
        return self.info.get("status")

    @property
    def frames(self):
        """The frames scene.pvd lists, in order: a list of (time, part, file)."""
        if self._frames is None:
            self._frames = []
            pvd = os.path.join(self.folder, "scene.pvd")
            if os.path.isfile(pvd):
                for d in ET.parse(pvd).getroot().iter("DataSet"):
                    self._frames.append((float(d.get("timestep")), d.get("name"),
                                         os.path.join(self.folder, d.get("file"))))
        return self._frames

    def parts(self):
        """The names of the frame series ("particles", "bonds", ...)."""
        seen = []
        for _, part, _ in self.frames:
            if part not in seen:
                seen.append(part)
        return seen

    def times(self, part="particles"):
        """The times of the frames of one series."""
        return np.array([t for t, p, _ in self.frames if p == part])

    def frame(self, index=-1, part="particles"):
        """The index-th frame of a series (negative counts from the end), read as a Frame."""
        series = [(t, f) for t, p, f in self.frames if p == part]
        if not series:
            raise KeyError(f"{self.folder}: no '{part}' frames; this run has {self.parts() or 'no frames'}")
        t, f = series[index]
        return Frame(f, t, part)

    def __repr__(self):
        return f"<fracdem.Run {self.folder}: {self.status}, {len(self.frames)} frames, tables {list(self.tables)}>"


def read_run(folder):
    """A finished (or interrupted) run's folder as a fracdem.Run: tables, run.json, frames."""
    return Run(folder)
