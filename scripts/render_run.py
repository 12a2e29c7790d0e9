"""Renders one frame of a fracdem run to a PNG with VTK's offscreen rendering.

Usage (through scripts/render-run, which supplies a virtual X display when none is set):
  /usr/bin/python3 scripts/render_run.py RUN_FOLDER [--out PNG] [--frame K] [--rows N]
      [--xrange X0 X1] [--width PIXELS] [--strain-range S]

It reads RUN_FOLDER/scene.pvd (the VTK output's index) and draws frame K (default: the last):
  - the particles as disks of their own radius (light grey), or the polygon shapes when the
    run wrote a polygons part;
  - the intact bonds as lines coloured by their strain, a diverging map centred at 0
    (blue compression, red tension), symmetric range S (default: the 99th percentile of |strain|);
  - the broken bonds in black: the crack pattern (frames that draw broken bonds), or a black
    dot at each break of the breaks part (frames that do not).
A long specimen (the transverse ply, 700 x 9) is cut into --rows strips stacked top to bottom,
each one its own viewport with the same scale, so the whole length stays readable.
The same view in ParaView: docs/paraview.md and docs/paraview/fracdem_view.py.
"""

import argparse
import math
import os
import sys
import xml.etree.ElementTree as ET

import vtkmodules.vtkRenderingOpenGL2  # noqa: F401  (registers the OpenGL back end)
import vtkmodules.vtkRenderingFreeType  # noqa: F401  (text)
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkCommonCore import vtkLookupTable
from vtkmodules.vtkCommonDataModel import vtkDataObject
from vtkmodules.vtkFiltersCore import vtkGlyph3D, vtkThreshold
from vtkmodules.vtkFiltersGeometry import vtkGeometryFilter
from vtkmodules.vtkFiltersSources import vtkRegularPolygonSource
from vtkmodules.vtkIOImage import vtkPNGWriter
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader
from vtkmodules.vtkRenderingAnnotation import vtkScalarBarActor
from vtkmodules.vtkRenderingCore import (
    vtkActor,
    vtkPolyDataMapper,
    vtkRenderer,
    vtkRenderWindow,
    vtkTextActor,
    vtkWindowToImageFilter,
)


def frames(run):
    """The frames of scene.pvd: [(time, {part name: file})], in time order."""
    pvd = os.path.join(run, "scene.pvd")
    if not os.path.exists(pvd):
        sys.exit(f"render-run: {pvd} does not exist; run a scene with a vtk output first")
    by_time = {}
    for ds in ET.parse(pvd).getroot().iter("DataSet"):
        t = float(ds.get("timestep"))
        name = ds.get("name") or {"0": "particles", "1": "bonds", "2": "polygons"}[ds.get("part", "0")]
        by_time.setdefault(t, {})[name] = os.path.join(run, ds.get("file"))
    return sorted(by_time.items())


def read(path):
    r = vtkXMLPolyDataReader()
    r.SetFileName(path)
    r.Update()
    return r.GetOutput()


def threshold(data, array, lo, hi):
    """The cells of `data` whose cell array `array` lies in [lo, hi], as polydata."""
    t = vtkThreshold()
    t.SetInputData(data)
    t.SetInputArrayToProcess(0, 0, 0, vtkDataObject.FIELD_ASSOCIATION_CELLS, array)
    t.SetLowerThreshold(lo)
    t.SetUpperThreshold(hi)
    t.SetThresholdFunction(vtkThreshold.THRESHOLD_BETWEEN)
    g = vtkGeometryFilter()
    g.SetInputConnection(t.GetOutputPort())
    g.Update()
    return g.GetOutput()


def strain_lookup(s):
    """Diverging blue-white-red map over [-s, s]."""
    lut = vtkLookupTable()
    lut.SetNumberOfTableValues(256)
    lut.SetRange(-s, s)
    for k in range(256):
        u = k / 255.0 * 2 - 1  # -1 .. 1
        if u < 0:
            c = (1 + 0.77 * u, 1 + 0.55 * u, 1.0)  # white to blue
        else:
            c = (1.0, 1 - 0.8 * u, 1 - 0.85 * u)  # white to red
        lut.SetTableValue(k, c[0], c[1], c[2], 1.0)
    lut.Build()
    return lut


def disk_actor(points, sides, radius, color, scale_by_radius=False, z=0.0):
    """A disk of `radius` at every point (times its active scalar, the radius, with scale_by_radius)."""
    disk = vtkRegularPolygonSource()
    disk.SetNumberOfSides(sides)
    disk.SetRadius(radius)
    disk.SetCenter(0, 0, z)
    glyph = vtkGlyph3D()
    glyph.SetInputData(points)
    glyph.SetSourceConnection(disk.GetOutputPort())
    if scale_by_radius:
        glyph.SetScaleModeToScaleByScalar()
        glyph.SetScaleFactor(1.0)
    else:
        glyph.SetScaleModeToDataScalingOff()
    glyph.OrientOff()
    m = vtkPolyDataMapper()
    m.SetInputConnection(glyph.GetOutputPort())
    m.ScalarVisibilityOff()
    a = vtkActor()
    a.SetMapper(m)
    a.GetProperty().SetColor(*color)
    return a


def actors(parts, strain_range):
    """The actors of one frame and the strain lookup table."""
    out = []
    particles = read(parts["particles"])
    if "polygons" in parts:
        m = vtkPolyDataMapper()
        m.SetInputData(read(parts["polygons"]))
        m.ScalarVisibilityOff()
        a = vtkActor()
        a.SetMapper(m)
        a.GetProperty().SetColor(0.82, 0.82, 0.82)
        out.append(a)
    else:
        particles.GetPointData().SetActiveScalars("radius")
        out.append(disk_actor(particles, 24, 1.0, (0.85, 0.85, 0.85), scale_by_radius=True))

    lut = None
    broken_count = 0
    if "bonds" in parts:
        bonds = read(parts["bonds"])
        strain = vtk_to_numpy(bonds.GetCellData().GetArray("strain"))
        flags = bonds.GetCellData().GetArray("broken")  # only in frames that draw broken bonds
        broken = vtk_to_numpy(flags) if flags is not None else (strain * 0).astype(int)
        broken_count = int((broken > 0).sum())
        intact = threshold(bonds, "broken", 0, 0) if flags is not None else bonds
        s = strain_range
        if s is None:
            live = abs(strain[broken == 0])
            s = float(sorted(live)[int(0.99 * (len(live) - 1))]) if len(live) else 1.0
            s = s if s > 0 else 1.0
        lut = strain_lookup(s)
        intact.GetCellData().SetActiveScalars("strain")
        m = vtkPolyDataMapper()
        m.SetInputData(intact)
        m.SetLookupTable(lut)
        m.SetScalarModeToUseCellData()
        m.SetScalarRange(-s, s)
        a = vtkActor()
        a.SetMapper(m)
        a.GetProperty().SetLineWidth(2.0)
        out.append(a)
        if broken_count:
            m = vtkPolyDataMapper()
            m.SetInputData(threshold(bonds, "broken", 1, 1))
            m.ScalarVisibilityOff()
            a = vtkActor()
            a.SetMapper(m)
            a.GetProperty().SetColor(0.0, 0.0, 0.0)
            a.GetProperty().SetLineWidth(3.0)
            out.append(a)
    r = vtk_to_numpy(particles.GetPointData().GetArray("radius"))
    if "breaks" in parts:  # a black dot where each bond broke (frames without broken bonds in them)
        breaks = read(parts["breaks"])
        if breaks.GetNumberOfPoints() and not broken_count:
            broken_count = breaks.GetNumberOfPoints()
            dot = 0.35 * (float(sorted(r)[len(r) // 2]) if len(r) else 1.0)
            out.append(disk_actor(breaks, 12, dot, (0.0, 0.0, 0.0), z=0.01))  # above the bonds
    bounds = particles.GetBounds()
    pad = float(r.max()) if len(r) else 0.0
    return out, lut, broken_count, (bounds[0] - pad, bounds[1] + pad, bounds[2] - pad, bounds[3] + pad)


def main():
    ap = argparse.ArgumentParser(description="Render a frame of a fracdem run to PNG (VTK offscreen).")
    ap.add_argument("run", help="run folder (holds scene.pvd)")
    ap.add_argument("--out", help="PNG file (default RUN/render.png)")
    ap.add_argument("--frame", type=int, default=-1, help="frame index in scene.pvd (default -1: the last)")
    ap.add_argument("--rows", type=int, default=1, help="strips the x extent is cut into, stacked")
    ap.add_argument("--xrange", type=float, nargs=2, metavar=("X0", "X1"), help="draw only this x range")
    ap.add_argument("--width", type=int, default=1600, help="image width in pixels")
    ap.add_argument("--strain-range", type=float, help="colour range of bond strain, symmetric about 0")
    a = ap.parse_args()

    fr = frames(a.run)
    if not fr:
        sys.exit(f"render-run: {a.run}/scene.pvd lists no frame")
    try:
        time, parts = fr[a.frame]
    except IndexError:
        sys.exit(f"render-run: --frame {a.frame}: scene.pvd has {len(fr)} frames")
    acts, lut, broken_count, (x0, x1, y0, y1) = actors(parts, a.strain_range)
    if a.xrange:
        x0, x1 = a.xrange
    rows = max(1, a.rows)
    strip = (x1 - x0) / rows
    height_world = y1 - y0
    # Pixels per unit length, the same in every strip; a band on top for the title and colour bar.
    scale = a.width / strip
    strip_px = max(24, int(math.ceil(height_world * scale * 1.08)))
    header_px = 70
    height = rows * strip_px + header_px

    win = vtkRenderWindow()
    win.SetOffScreenRendering(1)
    win.SetSize(a.width, height)
    for k in range(rows):
        ren = vtkRenderer()
        ren.SetBackground(1, 1, 1)
        top = 1 - (header_px + k * strip_px) / height
        ren.SetViewport(0, top - strip_px / height, 1, top)
        for act in acts:
            ren.AddActor(act)
        cam = ren.GetActiveCamera()
        cam.ParallelProjectionOn()
        cx, cy = x0 + (k + 0.5) * strip, 0.5 * (y0 + y1)
        cam.SetFocalPoint(cx, cy, 0)
        cam.SetPosition(cx, cy, 10 * (strip + height_world))
        cam.SetViewUp(0, 1, 0)
        ren.ResetCameraClippingRange()
        cam.SetParallelScale(0.5 * strip_px / scale)
        win.AddRenderer(ren)

    header = vtkRenderer()
    header.SetBackground(1, 1, 1)
    header.SetViewport(0, 1 - header_px / height, 1, 1)
    title = vtkTextActor()
    name = os.path.basename(os.path.normpath(a.run))
    title.SetInput(f"{name}: t = {time:.6g}, frame {fr.index((time, parts)) + 1} of {len(fr)}, "
                   f"{broken_count} broken bonds (black)")
    title.GetTextProperty().SetFontSize(20)
    title.GetTextProperty().SetColor(0, 0, 0)
    title.SetPosition(10, 25)
    header.AddActor2D(title)
    if lut is not None:
        bar = vtkScalarBarActor()
        bar.SetLookupTable(lut)
        bar.SetTitle("bond strain")
        bar.SetOrientationToHorizontal()
        bar.SetNumberOfLabels(3)
        bar.GetPositionCoordinate().SetCoordinateSystemToNormalizedViewport()
        bar.GetPositionCoordinate().SetValue(0.66, 0.05)
        bar.SetWidth(0.32)
        bar.SetHeight(0.9)
        for tp in (bar.GetTitleTextProperty(), bar.GetLabelTextProperty()):
            tp.SetColor(0, 0, 0)
            tp.ItalicOff()
            tp.ShadowOff()
        header.AddActor2D(bar)
    win.AddRenderer(header)
    win.Render()

    grab = vtkWindowToImageFilter()
    grab.SetInput(win)
    grab.ReadFrontBufferOff()
    grab.Update()
    out = a.out or os.path.join(a.run, "render.png")
    w = vtkPNGWriter()
    w.SetFileName(out)
    w.SetInputConnection(grab.GetOutputPort())
    w.Write()
    print(f"render-run: wrote {out} ({a.width} x {height} px, frame at t = {time:.6g})")


if __name__ == "__main__":
    main()
