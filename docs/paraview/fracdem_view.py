"""ParaView view of a fracdem run: particles as disks, bonds coloured by strain, breaks by cause.

Needs ParaView with Python (pvpython, pvbatch, or the GUI's Python shell), 5.10 or later; on
Debian 12 that is the package python3-paraview (5.11), see docs/paraview.md. Without Python,
load docs/paraview/fracdem.pvsm instead (File > Load State): the same view, saved by this script.
  - In the ParaView GUI: View -> Python Shell -> Run Script, choose this file. It opens
    runs/transverse_ply/scene.pvd (what scripts/run writes for the default scene) relative
    to ParaView's working folder, or the run named by the environment variable FRACDEM_RUN.
  - From a shell, to look at it:      paraview --script=docs/paraview/fracdem_view.py
  - Without a window, to save images: pvpython docs/paraview/fracdem_view.py RUN [--png FILE]
                                          [--movie FILE.png] [--size W H] [--label WHAT]
    --png saves the last frame; --movie saves every frame as FILE.0000.png, FILE.0001.png, ...
    (an image series; avi needs ParaView's FFMPEG build). --label time, strain, both (the
    default: what the frames carry) or none: the text in the upper left corner of every frame,
    from the frame's field data (time, strain, step), or the scene.pvd time where a frame has
    none. Without a display, run pvpython under xvfb-run (Debian package xvfb).
  - pvpython docs/paraview/fracdem_view.py RUN --save-state FILE.pvsm writes the view as a state
    file for the GUI (how docs/paraview/fracdem.pvsm is made: docs/paraview/make_state.sh).

What it builds, step by step as in docs/paraview.md (a part a run does not have is left out):
  1. PVD Reader on scene.pvd: one multiblock per frame, blocks by name: particles, bonds,
     breaks, walls, polygons.
  2. Extract Block of the particles: Point Gaussian, shader "Plain circle", scaled by the point
     array radius, so every particle is a disk of its own radius; light grey. For polygon
     particles the polygons block as a grey surface instead.
  3. Extract Block of the bonds: line cells coloured by the cell array strain with the
     diverging map "Cool to Warm", symmetric about 0. (Frames that still draw broken bonds,
     written with broken_bonds: true or by fracdem before 0.2, are cut by Threshold broken = 0
     and the broken ones drawn in black.)
  4. Extract Block of the breaks: a point where each bond broke, coloured by break_cause with
     the causes' own names and colours.
  5. Extract Block of the walls: dark grey lines.
  6. Colour legends only for what is drawn (bond strain when there are bonds, break cause when
     there are breaks), in a band beside the specimen that the camera leaves free; a label
     with the frame's time or strain; a 2D view on the last time step.
"""

import os
import sys

from paraview.simple import (
    AnnotateGlobalData,
    AnnotateTimeFilter,
    ColorBy,
    ExtractBlock,
    GetActiveViewOrCreate,
    GetAnimationScene,
    GetColorTransferFunction,
    GetScalarBar,
    Hide,
    PVDReader,
    Render,
    SaveAnimation,
    SaveScreenshot,
    SaveState,
    Show,
    Threshold,
)

# The causes of the laws fracdem ships (framework/include/fracdem/break_causes.hpp): code,
# name, colour. A run's own legend (field data break_cause_names, break_cause_colors) wins.
CAUSES = [(1, "strain", (214, 39, 40)), (2, "rotation", (31, 119, 180)), (3, "both", (148, 103, 189)),
          (4, "other", (127, 127, 127)), (5, "peeling", (255, 127, 14)), (6, "wall_tension", (44, 160, 44)),
          (7, "wall_bending", (23, 190, 207)), (8, "pullout", (140, 86, 75)), (9, "fiber_rupture", (0, 0, 0))]


def options():
    """Command line (or defaults in the GUI) as a dict."""
    o = {"run": os.environ.get("FRACDEM_RUN", os.path.join("runs", "transverse_ply")), "png": None,
         "movie": None, "size": [1600, 600], "label": "both", "state": None}
    args = [a for a in getattr(sys, "argv", [])[1:] if a]
    k = 0
    while k < len(args):
        a = args[k]
        if a in ("--png", "--movie", "--label", "--save-state"):
            o[{"--save-state": "state"}.get(a, a[2:])], k = args[k + 1], k + 2
        elif a == "--size":
            o["size"], k = [int(args[k + 1]), int(args[k + 2])], k + 3
        else:
            o["run"], k = a, k + 1
    if o["label"] not in ("time", "strain", "both", "none"):
        raise SystemExit("fracdem_view: --label time, strain, both or none, not %s" % o["label"])
    return o


def block(source, name):
    """Extract Block of the block called `name` (ParaView >= 5.10 selects blocks by path)."""
    e = ExtractBlock(registrationName=name, Input=source)
    e.Selectors = ["/Root/" + name]
    return e


def between(source, array, lo, hi, name):
    t = Threshold(registrationName=name, Input=source)
    t.Scalars = ["CELLS", array]
    t.LowerThreshold = lo
    t.UpperThreshold = hi
    return t


def solid(rep, rgb):
    ColorBy(rep, ("POINTS", None))
    rep.AmbientColor = rep.DiffuseColor = list(rgb)


def parts_of(pvd):
    """The part names scene.pvd lists (over all frames)."""
    import xml.etree.ElementTree as ET

    names = set()
    for ds in ET.parse(pvd).getroot().iter("DataSet"):
        names.add(ds.get("name") or {"0": "particles", "1": "bonds", "2": "polygons"}.get(ds.get("part", "0"), ""))
    return names


def has_array(source, association, name):
    info = source.GetCellDataInformation() if association == "CELLS" else source.GetPointDataInformation()
    return info.GetArray(name) is not None


def field_arrays(source):
    info = source.GetFieldDataInformation()
    return {info.GetArray(k).GetName() for k in range(info.GetNumberOfArrays())}


def cause_legend(breaks):
    """[(code, name, rgb 0..255)] from the run's field data, else the shipped causes."""
    try:
        from paraview import servermanager

        breaks.UpdatePipeline(GetAnimationScene().AnimationTime)
        data = servermanager.Fetch(breaks)
        blocks = [data] if not data.IsA("vtkMultiBlockDataSet") else [data.GetBlock(k) for k in range(data.GetNumberOfBlocks())]
        for d in blocks:
            fd = d.GetFieldData() if d else None
            names = fd.GetAbstractArray("break_cause_names") if fd else None
            colors = fd.GetArray("break_cause_colors") if fd else None
            if names and colors:
                return [(c, names.GetValue(c), colors.GetTuple3(c)) for c in range(1, names.GetNumberOfValues())
                        if names.GetValue(c)]
    except Exception:  # noqa: BLE001 (a legend is a nicety: fall back to the shipped causes)
        pass
    return CAUSES


def categorical(lut, legend):
    lut.InterpretValuesAsCategories = 1
    lut.AnnotationsInitialized = 1
    ann, rgb = [], []
    for code, name, col in legend:
        ann += [str(code), name]
        rgb += [c / 255.0 for c in col]
    lut.Annotations = ann
    lut.IndexedColors = rgb


def bar_style(bar, title, horizontal):
    bar.Title = title
    bar.ComponentTitle = ""
    bar.TitleColor = bar.LabelColor = [0, 0, 0]
    bar.TitleFontSize = bar.LabelFontSize = 14
    bar.Orientation = "Horizontal" if horizontal else "Vertical"
    bar.WindowLocation = "Any Location"


def build(run, size, label="both", state=False):
    """The view of `run`; state=True builds every part (for the state file), whatever the run has."""
    pvd = os.path.join(run, "scene.pvd")
    if not os.path.exists(pvd):
        raise SystemExit("fracdem_view: %s does not exist; run a scene with a vtk output first" % pvd)
    parts = {"particles", "bonds", "breaks", "walls", "polygons"} if state else parts_of(pvd)
    reader = PVDReader(registrationName="scene.pvd", FileName=pvd)
    reader.UpdatePipelineInformation()
    view = GetActiveViewOrCreate("RenderView")
    view.ViewSize = size
    view.Background = [1, 1, 1]
    try:  # 5.10+: the background does not follow the colour palette unless told to
        view.UseColorPaletteForBackground = 0
    except AttributeError:
        pass
    view.OrientationAxesVisibility = 0
    view.InteractionMode = "2D"
    Hide(reader, view)
    scene = GetAnimationScene()  # after the view: before it, an X display is opened twice
    scene.UpdateAnimationUsingDataTimeSteps()
    times = reader.TimestepValues  # a number for a one-frame run, else a sequence
    times = list(times) if hasattr(times, "__len__") else [times]
    scene.AnimationTime = times[-1]

    if "polygons" in parts:
        shapes = Show(block(reader, "polygons"), view)
        shapes.SetRepresentationType("Surface")
        solid(shapes, [0.82, 0.82, 0.82])
    if "particles" in parts and (state or "polygons" not in parts):
        disks = Show(block(reader, "particles"), view)
        disks.SetRepresentationType("Point Gaussian")
        disks.ShaderPreset = "Plain circle"
        disks.ScaleByArray = 1
        disks.SetScaleArray = ["POINTS", "radius"]
        disks.UseScaleFunction = 0
        disks.GaussianRadius = 1.0
        solid(disks, [0.85, 0.85, 0.85])

    legends = []  # (lookup table, title) of what is drawn
    if "bonds" in parts:
        bonds = block(reader, "bonds")
        bonds.UpdatePipeline(times[-1])
        old = not state and has_array(bonds, "CELLS", "broken")  # frames with broken bonds in them
        shown = between(bonds, "broken", 0, 0, "intact bonds") if old else bonds
        intact = Show(shown, view)
        intact.SetRepresentationType("Surface")
        intact.LineWidth = 2.0
        ColorBy(intact, ("CELLS", "strain"))
        lut = GetColorTransferFunction("strain")
        lut.ApplyPreset("Cool to Warm", True)
        # The script: symmetric about 0, fixed; the state file, for runs of any strain: the range
        # of each frame (Rescale to Custom Range makes it symmetric).
        lut.AutomaticRescaleRangeMode = "Clamp and update every timestep" if state else "Never"
        shown.UpdatePipeline(times[-1])
        info = shown.GetCellDataInformation().GetArray("strain")
        lo, hi = info.GetRange() if info else (-1.0, 1.0)
        s = max(abs(lo), abs(hi)) or 1.0
        if not state:
            lut.RescaleTransferFunction(-s, s)  # symmetric about 0, from the last frame
        if state or (info and shown.GetDataInformation().GetNumberOfCells() > 0):
            legends.append((intact, lut, "bond strain"))
        else:
            intact.SetScalarBarVisibility(view, False)
        if old:
            crack = Show(between(bonds, "broken", 1, 1, "broken bonds"), view)
            solid(crack, [0, 0, 0])
            crack.LineWidth = 3.0
    if "breaks" in parts:
        breaks = block(reader, "breaks")
        breaks.UpdatePipeline(times[-1])
        pts = Show(breaks, view)
        pts.SetRepresentationType("Points")
        pts.PointSize = 6.0
        pts.RenderPointsAsSpheres = 1
        ColorBy(pts, ("POINTS", "break_cause"))
        lut = GetColorTransferFunction("break_cause")
        if state:
            categorical(lut, CAUSES)
        else:  # only the causes the last frame has, with the run's own names and colours
            info = breaks.GetPointDataInformation().GetArray("break_cause")
            lo, hi = info.GetRange() if info else (1, 0)
            categorical(lut, [c for c in cause_legend(breaks) if lo <= c[0] <= hi] or CAUSES)
        if state or breaks.GetDataInformation().GetNumberOfPoints() > 0:
            legends.append((pts, lut, "break cause"))
        else:
            pts.SetScalarBarVisibility(view, False)
    if "walls" in parts:
        walls = Show(block(reader, "walls"), view)
        walls.SetRepresentationType("Surface")
        walls.LineWidth = 3.0
        solid(walls, [0.3, 0.3, 0.3])

    # Fit the specimen into the part of the view the legends and the label leave free (ResetCamera
    # fits its bounding sphere, which leaves a long specimen as a thin line): a wide specimen
    # gets the legends in a band below it, a tall one in a column to its right.
    Render(view)  # the first Render of a view resets its camera: before the camera is set
    reader.UpdatePipeline(times[-1])
    x0, x1, y0, y1, _, _ = reader.GetDataInformation().GetBounds()
    if x1 < x0:  # nothing in the last frame
        x0, x1, y0, y1 = 0.0, 1.0, 0.0, 1.0
    wx, wy = max(x1 - x0, 1e-9), max(y1 - y0, 1e-9)
    w, h = size
    below = wx / wy > w / h
    free = ((0.03, 0.97), (0.24 if legends else 0.04, 0.90)) if below else \
        ((0.03, 0.80 if legends else 0.97), (0.05, 0.90))
    (fx0, fx1), (fy0, fy1) = free
    px = min((fx1 - fx0) * w / wx, (fy1 - fy0) * h / wy)  # pixels per unit length
    cx = 0.5 * (x0 + x1) - (0.5 * (fx0 + fx1) - 0.5) * w / px
    cy = 0.5 * (y0 + y1) - (0.5 * (fy0 + fy1) - 0.5) * h / px
    view.CameraParallelProjection = 1
    view.CameraFocalPoint = [cx, cy, 0]
    view.CameraPosition = [cx, cy, 10 * max(wx, wy)]
    view.CameraViewUp = [0, 1, 0]
    view.CameraParallelScale = 0.5 * h / px
    for k, (rep, lut, title) in enumerate(legends):
        bar = GetScalarBar(lut, view)
        many = title == "break cause" and len(lut.Annotations) > 8  # a list, not a row
        bar_style(bar, title, below and not many)
        if many:  # the state file's nine causes: a column at the right edge
            bar.Position = [0.90, 0.12]
            bar.ScalarBarLength = 0.75
        elif below:
            bar.Position = [0.06 + 0.5 * k, 0.04 if title == "bond strain" else 0.09]
            bar.ScalarBarLength = 0.38 if title == "bond strain" else min(0.38, 0.08 * len(lut.Annotations) / 2)
        else:
            bar.Position = [0.83 + 0.08 * k, 0.12]
            bar.ScalarBarLength = 0.7
        rep.SetScalarBarVisibility(view, True)

    if label != "none":
        text(reader, view, label, state)
    Render(view)
    return view


def text(reader, view, label, state):
    """The frame's time and/or strain in the upper left corner (field data time and strain,
    or the scene.pvd time for frames without field data)."""
    source = block(reader, "particles")
    have = {"time", "strain"} if state else field_arrays(source)
    wanted = {"time": ["time"], "strain": ["strain"], "both": ["time", "strain"]}[label]
    rows = [a for a in wanted if a in have]
    if not rows:
        rows = [None]
    for k, a in enumerate(rows):
        if a is None:
            t = AnnotateTimeFilter(registrationName="label pvd time", Input=reader)
            t.Format = "t = {time:.6g}"
        else:
            t = AnnotateGlobalData(registrationName="label " + a, Input=source)
            t.SelectArrays = [a]
            t.Prefix = {"time": "t = ", "strain": "strain = "}[a]
            t.Format = "%.6g" if a == "time" else "%.5g"
        d = Show(t, view)
        d.WindowLocation = "Any Location"
        d.Position = [0.01, 0.95 - 0.045 * k]
        d.FontSize = 16
        d.Color = [0, 0, 0]


def main():
    o = options()
    view = build(o["run"], o["size"], o["label"], state=bool(o["state"]))
    if o["state"]:
        SaveState(o["state"])
        print("fracdem_view: wrote %s" % o["state"])
    if o["png"]:
        SaveScreenshot(o["png"], view, ImageResolution=o["size"])
        print("fracdem_view: wrote %s" % o["png"])
    if o["movie"]:
        folder = os.path.dirname(os.path.abspath(o["movie"]))
        os.makedirs(folder, exist_ok=True)
        n = len(GetAnimationScene().TimeKeeper.TimestepValues)
        SaveAnimation(o["movie"], view, ImageResolution=o["size"], FrameWindow=[0, max(n - 1, 0)])
        print("fracdem_view: wrote the frames %s" % o["movie"])


main()
