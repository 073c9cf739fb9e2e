#!/usr/bin/python3
"""Fracture pattern of the UCS cylinder (prm/ucs.prm): where the faces failed, and its plane.

    /usr/bin/python3 benchmarks/ucs_fracture_pattern.py [--size 0.02] [--output DIR] [--png NAME]

Runs prm/ucs.prm on the mesh of --size (20 mm: the committed meshes/ucs_cylinder_20mm.msh;
other sizes are meshed by gmsh from meshes/ucs_cylinder.geo) to 50 % past its peak, or
takes the finished run in --output, and draws from its last interface frame (VTU) the
cohesive faces past their peak traction coloured by damage, with the plane that
summary.json's fracture_plane_angle comes from, beside the stress and the crack ratio
against the strain (history.csv). It fits that plane again here, from the VTU's faces
(centroids weighted by area; the run fits its quadrature points), and prints both.

Writes results/ucs_fracture_pattern.png, or results/NAME (when matplotlib is available), and
prints the figures.
"""

import argparse
import csv
import json
import math
import os
import sys
import tempfile

import bench_tools as b
from ucs_mesh_study import AREA, HEIGHT

# The VTU reader of the tests (Python standard library only).
sys.path.insert(0, os.path.join(b.ROOT, "tests"))
import vtk_files  # noqa: E402


def run(size, directory):
    mesh = (os.path.join(b.ROOT, "meshes", "ucs_cylinder_20mm.msh") if size == 0.02
            else os.path.join(b.ROOT, "meshes", "ucs_cylinder.geo"))
    text = open(os.path.join(b.ROOT, "prm", "ucs.prm")).read()
    text += "\nsubsection Mesh\n set File = %s\n set Element size = %g\nend\n" % (mesh, size)
    name = "h%g" % (size * 1e3)
    b.run(text, directory, name)
    return os.path.join(directory, name)


def failed_faces(output):
    """Corners (3 x 3), centroids, areas and damage of the interface faces past their peak."""
    frames = vtk_files.read_pvd(os.path.join(output, "interface.pvd"))
    faces = []
    for piece in vtk_files.read_frame(os.path.join(output, frames[-1][1])):
        points = piece.arrays[("Points", "Points")]
        corners = piece.arrays[("Cells", "connectivity")]
        damage = piece.arrays[("CellData", "damage")]
        for c in range(piece.n_cells):
            if damage[c] <= 0.:
                continue
            triangle = [points[3 * i:3 * i + 3] for i in corners[3 * c:3 * c + 3]]
            u = [triangle[1][d] - triangle[0][d] for d in range(3)]
            v = [triangle[2][d] - triangle[0][d] for d in range(3)]
            normal = [u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]]
            area = 0.5 * math.sqrt(sum(n * n for n in normal))
            centroid = [sum(p[d] for p in triangle) / 3. for d in range(3)]
            faces.append((triangle, centroid, area, damage[c]))
    return faces


def fit_plane(faces):
    """Area-weighted least-squares plane: centroid, unit normal, RMS distance."""
    import numpy
    weights = numpy.array([f[2] for f in faces])
    points = numpy.array([f[1] for f in faces])
    centre = (weights[:, None] * points).sum(0) / weights.sum()
    offsets = points - centre
    moment = (weights[:, None, None] * offsets[:, :, None] * offsets[:, None, :]).sum(0) / weights.sum()
    normal = numpy.linalg.eigh(moment)[1][:, 0]
    rms = math.sqrt((weights * (offsets @ normal) ** 2).sum() / weights.sum())
    return centre, normal, rms


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--size", type=float, default=0.02)
    parser.add_argument("--output", default="")
    parser.add_argument("--png", default="ucs_fracture_pattern.png")
    args = parser.parse_args()
    output = args.output or run(args.size, tempfile.mkdtemp(prefix="ljcz-ucs-pattern-"))
    summary = json.load(open(os.path.join(output, "summary.json")))
    with open(os.path.join(output, "history.csv")) as handle:
        rows = list(csv.DictReader(handle))
    strain = [abs(float(r["platen_displacement"])) / HEIGHT for r in rows]
    stress = [abs(float(r["platen_force"])) / AREA for r in rows]
    crack = [float(r["crack_ratio"]) for r in rows]
    faces = failed_faces(output)
    figures = summary["figures"]
    print("%d cohesive faces past their peak of %d (at %.0f %% of the peak stress, crack ratio %.3g)"
          % (len(faces), summary["n_cohesive_faces"], 100. * stress[-1] / max(stress), crack[-1]))
    if "fracture_plane_angle" in figures:
        print("summary.json: fracture plane %.2f degrees from the horizontal, %.2f mm RMS off it"
              % (figures["fracture_plane_angle"]["value"], 1e3 * figures["fracture_plane_thickness"]["value"]))
    if len(faces) < 3:
        print("too few failed faces for a plane")
        return
    centre, normal, rms = fit_plane(faces)
    angle = math.degrees(math.acos(min(1., abs(normal[2]))))
    print("fitted here (face centroids): %.2f degrees, %.2f mm RMS, through (%.1f, %.1f, %.1f) mm"
          % (angle, 1e3 * rms, *(1e3 * centre)))

    plt = b.pyplot()
    if plt is None:
        return
    from mpl_toolkits.mplot3d.art3d import Poly3DCollection
    import numpy
    figure = plt.figure(figsize=(11, 5))
    axes = figure.add_subplot(1, 2, 1, projection="3d")
    colours = plt.cm.inferno_r([min(1., f[3] / max(f[3] for f in faces)) for f in faces])
    axes.add_collection3d(Poly3DCollection([f[0] for f in faces], facecolors=colours, edgecolor="k",
                                           linewidths=0.2))
    # The fitted plane, clipped to a square of the cylinder's diameter around its centroid.
    e1 = numpy.cross(normal, [1., 0., 0.] if abs(normal[0]) < 0.9 else [0., 1., 0.])
    e1 /= numpy.linalg.norm(e1)
    e2 = numpy.cross(normal, e1)
    square = [centre + 0.04 * (a * e1 + c * e2) for a, c in ((-1, -1), (1, -1), (1, 1), (-1, 1))]
    axes.add_collection3d(Poly3DCollection([square], facecolors=(0.2, 0.4, 0.9, 0.25)))
    axes.set_xlim(-0.04, 0.04)
    axes.set_ylim(-0.04, 0.04)
    axes.set_zlim(0., HEIGHT)
    axes.set_box_aspect((1, 1, 2))
    axes.set_xlabel("x (m)")
    axes.set_ylabel("y (m)")
    axes.set_zlabel("z (m)")
    axes.set_title("%d faces past their peak (colour: damage, max %.2f)\nplane %.1f deg, %.0f mm RMS"
                   % (len(faces), max(f[3] for f in faces), angle, 1e3 * rms), fontsize=9)
    curve = figure.add_subplot(1, 2, 2)
    curve.plot([1e3 * e for e in strain], [s / 1e6 for s in stress], "k.-", label="axial stress")
    curve.set_xlabel("axial strain (per mille)")
    curve.set_ylabel("axial stress (MPa)")
    ratio = curve.twinx()
    ratio.plot([1e3 * e for e in strain], crack, "r-", label="crack ratio")
    ratio.set_ylabel("crack ratio (broken area / interface area)", color="r")
    ratio.set_ylim(0., 1.)
    # A finished run given by --output was not meshed at --size: its cells say what it is.
    mesh = ("element size %g mm" % (1e3 * args.size) if not args.output
            else "%d cells" % summary["n_cells"])
    curve.set_title("%s, %d %s steps" % (mesh, summary["steps"], summary.get("solver", "implicit")),
                    fontsize=9)
    b.save_plot(plt, figure, args.png)


if __name__ == "__main__":
    main()
