"""ParaView view of a fracdem run: particles as disks, bonds coloured by strain, the crack in black.

Three ways to use it (ParaView 5.10 or later; Debian 12 has 5.11):
  - In the ParaView GUI: View -> Python Shell -> Run Script, choose this file. It opens
    runs/transverse_ply/scene.pvd (what scripts/run writes for the default scene) relative
    to ParaView's working folder, or the run named by the environment variable FRACDEM_RUN.
  - From a shell, to look at it:      paraview --script=docs/paraview/fracdem_view.py
  - Without a window, to save images: pvpython docs/paraview/fracdem_view.py RUN [--png FILE]
                                          [--movie FILE.png] [--size W H]
    --png saves the last frame; --movie saves every frame as FILE.0000.png, FILE.0001.png, ...
    (an image series; avi needs ParaView's FFMPEG build).

What it builds, step by step as in docs/paraview.md:
  1. PVD Reader on scene.pvd: one multiblock per frame, blocks particles and bonds (and
     polygons for polygon particles).
  2. Extract Block of the particles: Point Gaussian, shader "Plain circle", scaled by the point
     array radius, so every particle is a disk of its own radius; light grey.
  3. Extract Block of the bonds, Threshold broken = 0: the intact bonds, coloured by the cell
     array strain with the diverging map "Cool to Warm", symmetric about 0.
  4. Threshold broken = 1 of the bonds: the broken bonds in black, thicker: the crack pattern.
  5. For polygon particles, the polygons block as a grey surface instead of the disks.
  6. A 2D view on the last time step; the time controls then animate the run.
"""

import os
import sys

from paraview.simple import (
    ColorBy,
    ExtractBlock,
    GetActiveViewOrCreate,
    GetAnimationScene,
    GetColorTransferFunction,
    GetScalarBar,
    Hide,
    PVDReader,
    Render,
    ResetCamera,
    SaveAnimation,
    SaveScreenshot,
    Show,
    Threshold,
)


def options():
    """(run folder, png, movie, size) from the command line, or the defaults in the GUI."""
    run = os.environ.get("FRACDEM_RUN", os.path.join("runs", "transverse_ply"))
    png = movie = None
    size = [1600, 500]
    args = [a for a in getattr(sys, "argv", [])[1:] if a]
    k = 0
    while k < len(args):
        a = args[k]
        if a == "--png":
            png, k = args[k + 1], k + 2
        elif a == "--movie":
            movie, k = args[k + 1], k + 2
        elif a == "--size":
            size, k = [int(args[k + 1]), int(args[k + 2])], k + 3
        else:
            run, k = a, k + 1
    return run, png, movie, size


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


def build(run, size):
    pvd = os.path.join(run, "scene.pvd")
    if not os.path.exists(pvd):
        raise SystemExit("fracdem_view: %s does not exist; run a scene with a vtk output first" % pvd)
    with open(pvd) as f:
        has_polygons = 'name="polygons"' in f.read()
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

    if has_polygons:
        shapes = Show(block(reader, "polygons"), view)
        ColorBy(shapes, ("POINTS", None))
        shapes.AmbientColor = shapes.DiffuseColor = [0.82, 0.82, 0.82]
    else:
        disks = Show(block(reader, "particles"), view)
        disks.SetRepresentationType("Point Gaussian")
        disks.ShaderPreset = "Plain circle"
        disks.ScaleByArray = 1
        disks.SetScaleArray = ["POINTS", "radius"]
        disks.UseScaleFunction = 0
        disks.GaussianRadius = 1.0
        ColorBy(disks, ("POINTS", None))
        disks.AmbientColor = disks.DiffuseColor = [0.85, 0.85, 0.85]

    bonds = block(reader, "bonds")
    intact = Show(between(bonds, "broken", 0, 0, "intact bonds"), view)
    intact.SetRepresentationType("Surface")
    intact.LineWidth = 2.0
    ColorBy(intact, ("CELLS", "strain"))
    lut = GetColorTransferFunction("strain")
    lut.ApplyPreset("Cool to Warm", True)
    lut.AutomaticRescaleRangeMode = "Never"
    bar = GetScalarBar(lut, view)
    bar.Title = "bond strain"
    bar.ComponentTitle = ""
    bar.TitleColor = bar.LabelColor = [0, 0, 0]
    bar.Orientation = "Horizontal"
    bar.WindowLocation = "Upper Right Corner"
    intact.SetScalarBarVisibility(view, True)

    crack = Show(between(bonds, "broken", 1, 1, "broken bonds"), view)
    ColorBy(crack, ("POINTS", None))
    crack.AmbientColor = crack.DiffuseColor = [0, 0, 0]
    crack.LineWidth = 3.0

    scene = GetAnimationScene()
    scene.UpdateAnimationUsingDataTimeSteps()
    times = reader.TimestepValues  # a number for a one-frame run, else a sequence
    times = list(times) if hasattr(times, "__len__") else [times]
    scene.AnimationTime = times[-1]
    # Colour range symmetric about 0, from the intact bonds of the last frame.
    info = intact.Input.GetCellDataInformation().GetArray("strain")
    lo, hi = info.GetRange() if info else (-1.0, 1.0)
    s = max(abs(lo), abs(hi)) or 1.0
    lut.RescaleTransferFunction(-s, s)
    # Fit the specimen to the view's width or height (ResetCamera fits its bounding sphere,
    # which leaves a long specimen as a thin line).
    x0, x1, y0, y1, _, _ = reader.GetDataInformation().GetBounds()
    cx, cy = 0.5 * (x0 + x1), 0.5 * (y0 + y1)
    w, h = size
    ResetCamera(view)
    view.CameraParallelProjection = 1
    view.CameraFocalPoint = [cx, cy, 0]
    view.CameraPosition = [cx, cy, 10 * max(x1 - x0, y1 - y0)]
    view.CameraViewUp = [0, 1, 0]
    view.CameraParallelScale = 0.55 * max(y1 - y0, (x1 - x0) * h / w)
    Render(view)
    return view


def main():
    run, png, movie, size = options()
    view = build(run, size)
    if png:
        SaveScreenshot(png, view, ImageResolution=size)
        print("fracdem_view: wrote %s" % png)
    if movie:
        folder = os.path.dirname(os.path.abspath(movie))
        os.makedirs(folder, exist_ok=True)
        SaveAnimation(movie, view, ImageResolution=size, FrameWindow=[0, len(GetAnimationScene().TimeKeeper.TimestepValues) - 1])
        print("fracdem_view: wrote the frames %s" % movie)


main()
