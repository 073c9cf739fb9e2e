#!/usr/bin/python3
"""Semi-circular bend (prm/scb.prm) with cohesive faces on every interior face of the band
around the ligament ("Cohesive interfaces = all in band") against the shipped ligament-only
run: what the band gives and what it costs.

    /usr/bin/python3 benchmarks/scb_band.py

Runs meshes/scb.geo at element sizes 1 and 0.5 mm (coarse, middle):
- "ligament": prm/scb.prm as shipped (cohesive faces on the symmetry axis only);
- "band": the band with the Lennard-Jones law's Shear stiffness at rest = 1 and
  Path following/Control = automatic (the dissipation control past the peak), with the
  direct solvers KLU and MUMPS; on the coarse mesh also under the prm's two-point (CMOD)
  control.
Per run: cells, dofs, cohesive faces, whether it finished, steps, Newton iterations,
factorisations of the whole tangent and their seconds (ljcz's closing line), wall and CPU
seconds of the process, peak force, pin displacement at the peak, process zone at the peak,
the energy balance error (work summed from history.csv), and the crack path at the end: the
faces that softened (damage > 0), their lowest point (the start) and their largest distance
from the symmetry axis. Writes results/scb_band.csv and results/scb_band.png (force
against pin displacement, ligament and band on both meshes).
"""

import csv
import os
import re
import resource
import sys
import tempfile

import bench_tools as b

sys.path.insert(0, os.path.join(b.ROOT, "tests"))
import ljcz_testing  # noqa: E402
import vtk_files  # noqa: E402

SIZES = [("coarse", 1e-3), ("middle", 5e-4)]
BAND = ("subsection Mesh\n set Cohesive interfaces = all in band\nend\n"
        "subsection Cohesive law\n subsection Lennard-Jones\n  set Shear stiffness at rest = 1\n end\nend\n")


def prm(size, band, control, solver):
    text = open(os.path.join(b.ROOT, "prm", "scb.prm")).read()
    text += "\nsubsection Mesh\n set File = %s\n set Element size = %g\nend\n" % (
        os.path.join(b.ROOT, "meshes", "scb.geo"), size)
    if band:
        text += BAND
    text += "subsection Path following\n set Control = %s\nend\n" % control
    text += "subsection Linear solver\n set Direct solver = %s\nend\n" % solver
    return text


def history(output):
    with open(os.path.join(output, "history.csv")) as handle:
        reader = csv.reader(handle)
        header = next(reader)
        rows = [[float(v) for v in row] for row in reader]
    return header, rows


def crack_path(output):
    """(softened faces, lowest y, largest |x|) of the faces with damage > 0 at the end."""
    softened = []
    for piece in vtk_files.read_frame(os.path.join(output, "interface-0000.pvtu")):
        points = piece.arrays[("Points", "Points")]
        ends = piece.arrays[("Cells", "connectivity")]
        damage = piece.arrays[("CellData", "damage")]
        for face in range(piece.n_cells):
            if damage[face] > 0.:
                a, c = ends[2 * face], ends[2 * face + 1]
                softened.append((0.5 * (points[3 * a] + points[3 * c]),
                                 0.5 * (points[3 * a + 1] + points[3 * c + 1])))
    if not softened:
        return 0, float("nan"), float("nan")
    return len(softened), min(y for _, y in softened), max(abs(x) for x, _ in softened)


def main():
    header = ["mesh", "element_size_m", "cohesive", "control", "direct_solver", "cells", "dofs",
              "cohesive_faces", "finished", "steps", "newton_iterations", "factorisations",
              "factorisation_seconds", "wall_seconds", "cpu_seconds", "peak_force_N",
              "displacement_at_peak_m", "fpz_length_at_peak_m", "energy_balance_error",
              "softened_faces", "crack_start_y_m", "crack_largest_abs_x_m"]
    cases = []
    for mesh, size in SIZES:
        cases.append((mesh, size, False, "two-point", "Amesos_Mumps"))
        cases.append((mesh, size, True, "automatic", "Amesos_Klu"))
        cases.append((mesh, size, True, "automatic", "Amesos_Mumps"))
    cases.append(("coarse", 1e-3, True, "two-point", "Amesos_Klu"))
    study, curves = [], []
    with tempfile.TemporaryDirectory(prefix="ljcz-scb-band-") as tmp:
        for mesh, size, band, control, solver in cases:
            name = "%s_%s_%s_%s" % (mesh, "band" if band else "ligament", control, solver)
            print("running", name, flush=True)
            before = resource.getrusage(resource.RUSAGE_CHILDREN)
            summary, seconds, stdout = b.run(prm(size, band, control, solver), tmp, name)
            after = resource.getrusage(resource.RUSAGE_CHILDREN)
            cpu = (after.ru_utime + after.ru_stime) - (before.ru_utime + before.ru_stime)
            output = os.path.join(tmp, name)
            rows_header, rows = history(output)
            faces = re.search(r"(\d+) cohesive faces", stdout)
            factorised = re.search(r"Sparse system: (\d+) factorisations, ([0-9.e+-]+) s", stdout)
            softened, start_y, largest_x = crack_path(output)
            figures = summary["figures"]
            study.append([mesh, size, "band" if band else "ligament", control, solver,
                          summary["n_cells"], summary["n_dofs"], int(faces.group(1)),
                          int(summary["converged"]), len(rows),
                          int(sum(row[rows_header.index("newton_iterations")] for row in rows)),
                          int(factorised.group(1)) if factorised else 0,
                          float(factorised.group(2)) if factorised else 0.,
                          seconds, cpu, figures["peak_force"]["value"],
                          figures["displacement_at_peak"]["value"],
                          figures["fpz_length_at_peak"]["value"],
                          ljcz_testing.energy_balance_error(
                              rows_header, rows, [("pin_displacement", "pin_force")]), softened, start_y, largest_x])
            print(b.table(header, [study[-1]]), flush=True)
            if control == "automatic" and solver == "Amesos_Klu" or not band:
                curves.append((name, [abs(r[rows_header.index("pin_displacement")]) for r in rows],
                               [abs(r[rows_header.index("pin_force")]) for r in rows]))
    print(b.table(header, [[("%.4g" % v) if isinstance(v, float) else v for v in row] for row in study]))
    b.write_csv("scb_band.csv", header, study)

    plt = b.pyplot()
    if plt:
        figure, axes = plt.subplots(figsize=(6, 4))
        for name, displacement, force in curves:
            axes.plot([1e3 * u for u in displacement], force, label=name.split("_Amesos")[0])
        axes.set_xlabel("pin displacement [mm]")
        axes.set_ylabel("pin force [N] (20 mm thick)")
        axes.set_title("SCB: cohesive ligament against a cohesive band")
        axes.legend(fontsize=7)
        b.save_plot(plt, figure, "scb_band.png")


if __name__ == "__main__":
    main()
