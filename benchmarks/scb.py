#!/usr/bin/python3
"""Semi-circular bend (prm/scb.prm): mesh study and the peak's dependence on G_I.

    /usr/bin/python3 benchmarks/scb.py

1. Mesh study: meshes/scb.geo meshed by gmsh at element sizes 1, 0.5 and 0.25 mm (the
   size along the ligament; the bulk is coarser away from it): cells, dofs, first peak
   force, pin displacement at the peak, process-zone length at the peak, wall time of
   the process, and the peak's change between consecutive meshes.
2. The first peak for G_I = 40 ... 400 J/m^2 (G_II = 10 G_I) on the 0.5 mm mesh: how far
   the experiment's 1176 N is from what this geometry gives (a calibration on the peak
   needs it inside the range).
Writes results/scb_mesh_study.csv, results/scb_peak_vs_fracture_energy.csv and
results/scb.png (force against pin displacement on the three meshes).
"""

import csv
import os
import tempfile

import bench_tools as b

SIZES = [1e-3, 5e-4, 2.5e-4]
ENERGIES = [40., 100., 200., 400.]
EXPERIMENT_PEAK = 1176.


def prm(size, energy=None, target=None):
    text = open(os.path.join(b.ROOT, "prm", "scb.prm")).read()
    text += "\nsubsection Mesh\n set File = %s\n set Element size = %g\nend\n" % (
        os.path.join(b.ROOT, "meshes", "scb.geo"), size)
    if energy is not None:
        text += ("subsection Cohesive law\n subsection Lennard-Jones\n"
                 "  set Mode I fracture energy = %g\n  set Mode II fracture energy = %g\n end\nend\n"
                 % (energy, 10. * energy))
    if target is not None:
        text += "subsection Stage 1\n set Target load factor = %g\nend\n" % target
    return text


def first_peak(output):
    """The first local maximum of |pin force| along the history, with its pin displacement."""
    with open(os.path.join(output, "history.csv")) as handle:
        reader = csv.reader(handle)
        header = next(reader)
        rows = [[float(v) for v in row] for row in reader]
    force = [abs(row[header.index("pin_force")]) for row in rows]
    displacement = [abs(row[header.index("pin_displacement")]) for row in rows]
    for i in range(1, len(rows) - 1):
        if force[i] > force[i - 1] and force[i] >= force[i + 1]:
            return force[i], displacement[i], displacement, force
    return float("nan"), float("nan"), displacement, force


def main():
    with tempfile.TemporaryDirectory(prefix="ljcz-scb-") as tmp:
        study, curves = [], []
        for size in SIZES:
            name = "h%g" % size
            summary, seconds, _ = b.run(prm(size), tmp, name)
            peak, at, displacement, force = first_peak(os.path.join(tmp, name))
            zone = summary["figures"]["fpz_length_at_peak"]["value"]
            change = (peak / study[-1][3] - 1.) if study else float("nan")
            study.append([size, summary["n_cells"], summary["n_dofs"], peak, at, zone, seconds, change])
            curves.append((size, displacement, force))
        header = ["element_size_m", "cells", "dofs", "peak_force_N", "displacement_at_peak_m",
                  "fpz_length_at_peak_m", "wall_seconds", "peak_change_vs_previous"]
        print(b.table(header, [["%.4g" % v for v in row] for row in study]))
        b.write_csv("scb_mesh_study.csv", header, study)

        sweep = []
        for energy in ENERGIES:
            name = "G%g" % energy
            # Larger G_I peaks later: room for the peak and some softening.
            b.run(prm(5e-4, energy, 6e-5 * (energy / 40.) ** 0.5 * 2.), tmp, name)
            peak, at, _, _ = first_peak(os.path.join(tmp, name))
            sweep.append([energy, peak, at, peak / EXPERIMENT_PEAK - 1.])
        header = ["G_I_J_per_m2", "first_peak_force_N", "displacement_at_peak_m", "vs_experiment_1176N"]
        print(b.table(header, [["%.4g" % v for v in row] for row in sweep]))
        b.write_csv("scb_peak_vs_fracture_energy.csv", header, sweep)

    plt = b.pyplot()
    if plt:
        figure, axes = plt.subplots(figsize=(6, 4))
        for size, displacement, force in curves:
            axes.plot([1e3 * u for u in displacement], force, label="h = %g mm" % (1e3 * size))
        axes.set_xlabel("pin displacement [mm]")
        axes.set_ylabel("pin force [N] (20 mm thick)")
        axes.set_title("SCB, straight ligament, G_I = 40 J/m^2")
        axes.legend()
        b.save_plot(plt, figure, "scb.png")


if __name__ == "__main__":
    main()
