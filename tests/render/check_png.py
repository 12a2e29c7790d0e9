"""Checks that a PNG rendered from a fracdem run shows a specimen: usage
   /usr/bin/python3 check_png.py FILE WIDTH HEIGHT [--crack]
WIDTH or HEIGHT 0 accepts any. Fails (exit 1, with the reason) when the image has another size,
is nearly blank (under 2 % of the pixels differ from the background), shows no colour of the
strain map (red or blue), or, with --crack, no black pixels of broken bonds."""
import sys

from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOImage import vtkPNGReader


def main():
    path, width, height = sys.argv[1], int(sys.argv[2]), int(sys.argv[3])
    crack = "--crack" in sys.argv[4:]
    r = vtkPNGReader()
    r.SetFileName(path)
    r.Update()
    img = r.GetOutput()
    w, h, _ = img.GetDimensions()
    px = vtk_to_numpy(img.GetPointData().GetScalars()).astype(int)[:, :3]
    fails = []
    if (width and w != width) or (height and h != height):
        fails.append(f"size {w} x {h}, expected {width or 'any'} x {height or 'any'}")
    drawn = (px.min(axis=1) < 235).mean()
    if drawn < 0.02:
        fails.append(f"only {100 * drawn:.2f} % of the pixels are drawn")
    red = ((px[:, 0] > 150) & (px[:, 0] - px[:, 2] > 60)).mean()
    blue = ((px[:, 2] > 150) & (px[:, 2] - px[:, 0] > 60)).mean()
    if red + blue < 1e-4:
        fails.append("no pixel of the strain colour map (red or blue)")
    black = (px.max(axis=1) < 40).mean()
    if crack and black < 1e-4:
        fails.append("no black pixel: the broken bonds are not drawn")
    print(f"{path}: {w} x {h}, drawn {100 * drawn:.1f} %, red {100 * red:.2f} %, blue {100 * blue:.2f} %, "
          f"black {100 * black:.2f} %")
    if fails:
        print("check_png: " + "; ".join(fails))
        sys.exit(1)


main()
