"""Writes a small run folder in the layout of fracdem's vtk output, with every part the views
of docs/paraview/ draw: particles, bonds, breaks and walls, in two frames (no break in the
first). It stands for a real run where one is not at hand: docs/paraview/fracdem.pvsm is
saved from it (docs/paraview/make_state.sh), and the render tests use it besides a real run.
Usage: /usr/bin/python3 sample_run.py FOLDER
Array names as in docs/paraview.md: particles (vertex cells; id, radius, displacement,
velocity, force, coordination, group), bonds (line cells; id, bond_law, strain, axial_force),
breaks (vertex cells; step, time, strain, break_cause, bond_law, bond_strain, axial_force, id;
field data break_cause_names, break_cause_colors), walls (line cells; wall, force); every
frame has the field data TimeValue, time, step, strain."""
import math
import os
import sys

from vtkmodules.vtkCommonCore import vtkDoubleArray, vtkIntArray, vtkPoints, vtkStringArray, vtkUnsignedCharArray
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData
from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter

CAUSES = [("", (0, 0, 0)), ("strain", (214, 39, 40)), ("rotation", (31, 119, 180)), ("both", (148, 103, 189))]


def array(cls, name, values, comps=1):
    a = cls()
    a.SetName(name)
    a.SetNumberOfComponents(comps)
    for v in values:
        if comps == 1:
            a.InsertNextValue(v)
        else:
            a.InsertNextTuple(v)
    return a


def frame_data(data, step, time, strain):
    fd = data.GetFieldData()
    fd.AddArray(array(vtkDoubleArray, "TimeValue", [time]))
    fd.AddArray(array(vtkDoubleArray, "time", [time]))
    fd.AddArray(array(vtkIntArray, "step", [step]))
    fd.AddArray(array(vtkDoubleArray, "strain", [strain]))


def poly(points, cells, kind):
    g = vtkPolyData()
    p = vtkPoints()
    for x, y in points:
        p.InsertNextPoint(x, y, 0.0)
    g.SetPoints(p)
    ca = vtkCellArray()
    for c in cells:
        ca.InsertNextCell(len(c), c)
    if kind == "verts":
        g.SetVerts(ca)
    else:
        g.SetLines(ca)
    return g


def write(g, path):
    w = vtkXMLPolyDataWriter()
    w.SetFileName(path)
    w.SetInputData(g)
    w.Write()


def main():
    out = sys.argv[1]
    os.makedirs(out, exist_ok=True)
    nx, ny = 24, 8
    index = []
    for k, (step, strain) in enumerate([(0, 0.0), (400, 0.02)]):
        time = step * 0.005
        pts, rad, disp = [], [], []
        for j in range(ny):
            for i in range(nx):
                dx = strain * i + (0.5 if (k and i >= nx // 2) else 0.0)
                pts.append((i + dx, j))
                rad.append(0.45)
                disp.append((dx, 0.0, 0.0))
        n = len(pts)
        particles = poly(pts, [[i] for i in range(n)], "verts")
        pd = particles.GetPointData()
        pd.AddArray(array(vtkIntArray, "id", range(n)))
        pd.AddArray(array(vtkDoubleArray, "radius", rad))
        pd.AddArray(array(vtkDoubleArray, "displacement", disp, 3))
        pd.AddArray(array(vtkDoubleArray, "velocity", [(0, 0, 0)] * n, 3))
        pd.AddArray(array(vtkDoubleArray, "force", [(0, 0, 0)] * n, 3))
        pd.AddArray(array(vtkIntArray, "coordination", [4] * n))
        pd.AddArray(array(vtkIntArray, "group", [0] * n))
        frame_data(particles, step, time, strain)
        bonds, bstrain, breaks = [], [], []
        for j in range(ny):
            for i in range(nx):
                a = j * nx + i
                if i + 1 < nx:
                    if k and i + 1 == nx // 2:
                        breaks.append(((pts[a][0] + pts[a + 1][0]) / 2, j))
                        continue
                    bonds.append([a, a + 1])
                    bstrain.append(strain * (1 + 0.5 * math.sin(a)))
                if j + 1 < ny:
                    bonds.append([a, a + nx])
                    bstrain.append(-0.3 * strain * (1 + 0.5 * math.cos(a)))
        b = poly(pts, bonds, "lines")
        cd = b.GetCellData()
        cd.AddArray(array(vtkIntArray, "id", range(len(bonds))))
        cd.AddArray(array(vtkIntArray, "bond_law", [0] * len(bonds)))
        cd.AddArray(array(vtkDoubleArray, "strain", bstrain))
        cd.AddArray(array(vtkDoubleArray, "axial_force", [100 * s for s in bstrain]))
        frame_data(b, step, time, strain)
        names = vtkStringArray()
        names.SetName("bond_law_names")
        names.InsertNextValue("central_spring")
        b.GetFieldData().AddArray(names)
        parts = [("particles", particles), ("bonds", b)]
        if breaks:
            br = poly(breaks, [[i] for i in range(len(breaks))], "verts")
            bd = br.GetPointData()
            m = len(breaks)
            bd.AddArray(array(vtkIntArray, "step", [step] * m))
            bd.AddArray(array(vtkDoubleArray, "time", [time] * m))
            bd.AddArray(array(vtkDoubleArray, "strain", [strain] * m))
            bd.AddArray(array(vtkUnsignedCharArray, "break_cause", [1 + (q % 3) for q in range(m)]))
            bd.AddArray(array(vtkIntArray, "bond_law", [0] * m))
            bd.AddArray(array(vtkDoubleArray, "bond_strain", [0.01] * m))
            bd.AddArray(array(vtkDoubleArray, "axial_force", [1.0] * m))
            bd.AddArray(array(vtkIntArray, "id", range(m)))
            frame_data(br, step, time, strain)
            cn = vtkStringArray()
            cn.SetName("break_cause_names")
            cc = vtkUnsignedCharArray()
            cc.SetName("break_cause_colors")
            cc.SetNumberOfComponents(3)
            for name, rgb in CAUSES:
                cn.InsertNextValue(name)
                cc.InsertNextTuple(rgb)
            br.GetFieldData().AddArray(cn)
            br.GetFieldData().AddArray(cc)
            parts.append(("breaks", br))
        x1 = max(p[0] for p in pts) + 0.5
        w = poly([(-0.5, -1.0), (-0.5, ny), (x1, -1.0), (x1, ny)], [[0, 1], [2, 3]], "lines")
        w.GetCellData().AddArray(array(vtkIntArray, "wall", [0, 1]))
        w.GetCellData().AddArray(array(vtkDoubleArray, "force", [(-1, 0, 0), (1, 0, 0)], 3))
        frame_data(w, step, time, strain)
        parts.append(("walls", w))
        for part, (name, g) in enumerate(parts):
            f = "%s_%012d.vtp" % (name, step)
            write(g, os.path.join(out, f))
            index.append('    <DataSet timestep="%.17g" part="%d" name="%s" file="%s"/>' % (time, part, name, f))
    with open(os.path.join(out, "scene.pvd"), "w") as f:
        f.write('<?xml version="1.0"?>\n<VTKFile type="Collection" version="0.1">\n  <Collection>\n')
        f.write("\n".join(index) + "\n  </Collection>\n</VTKFile>\n")
    print("sample_run: wrote %s/scene.pvd" % out)


main()
