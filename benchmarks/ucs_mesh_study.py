#!/usr/bin/python3
"""Uniaxial compression of the cylinder (prm/ucs.prm): mesh study, timings, calibration.

    /usr/bin/python3 benchmarks/ucs_mesh_study.py [--sizes 0.02 0.012 ...] [--ranks 1]
        [--strain 6e-3] [--stop 0.5] [--max-steps N] [--strategy "sparse direct"]
        [--calibrate [--guesses T1 T2]] [--append] [--explicit VELOCITY] [--seeds 1 2 ...]

For each element size (meshes/ucs_cylinder.geo meshed by gmsh): cells, dofs, cohesive
faces, peak axial stress and its error against the experiment (40.03 MPa) and the paper's
CDEM run (39.2 MPa), the strain at the peak (per mille of the 160 mm height) against 4.05
and 4.30, the effective Young's modulus (summary.json's: the chord modulus, the least-squares
slope of stress on strain between 10 % and 40 % of the peak) beside the cells' E, steps, Newton
iterations, the wall time of the process and where it went (summary.json's TimerOutput
sections). The run stops at --strain (the platen's travel over the height) or when the
stress has fallen to --stop of the peak.

--explicit VELOCITY: the explicit solver (Solver/Type = explicit, undamped, the platen
driven at VELOCITY m/s) instead of the implicit one: no Newton iterations or
factorisations. Its files are named ..._explicit.

--seeds: more than one mesh of each size, gmsh's Mesh.RandomSeed (meshes/ucs_cylinder.geo's
mesh_seed; 1 is the mesh every other run uses). How far apart the peaks of meshes of one
size lie says how much of the spread between sizes is the mesh's chance. Its files are
named ..._realisations, with a plot of every peak against the element size.

--calibrate: the Shear strength (the one calibrated input, prm/ucs.prm) on the 8 mm mesh
by the secant method on the peak stress, to the experiment's 40.03 MPa within 0.5 %, from
--guesses (default 12 and 16 MPa).

Writes results/ucs_mesh_study.csv, results/ucs_curves.csv (stress-strain per mesh) and
results/ucs_stress_strain.png (when matplotlib is available). --append keeps the rows and
curves of the other element sizes already there (the finer meshes run one at a time) and
plots them all.
"""

import argparse
import csv
import math
import os
import re
import subprocess
import tempfile

import bench_tools as b

AREA = math.pi * 0.04 ** 2
HEIGHT = 0.16
EXPERIMENT = (40.03e6, 4.05e-3)
PAPER = (39.2e6, 4.30e-3)


def explicit_settings(velocity, extra=""):
    """prm/ucs_explicit.prm's solver settings (undamped, a history row every 500 time
    steps) with the platen at `velocity` m/s, and `extra` entries of subsection Explicit."""
    return ("subsection Solver\n set Type = explicit\n subsection Explicit\n"
            "  set Loading velocity = %g\n  set Damping = none\n  set History interval = 500\n%s"
            " end\nend\n" % (velocity, extra))


GEOMETRY = os.path.join(b.ROOT, "meshes", "ucs_cylinder.geo")


def mesh_file(size, seed, directory, name):
    """The mesh to run: the .geo itself (ljcz meshes it) for seed 1, else the .msh gmsh writes
    for that seed."""
    if seed == 1:
        return GEOMETRY
    mesh = os.path.join(directory, name + ".msh")
    subprocess.run(["gmsh", "-3", "-format", "msh41", "-setnumber", "element_size", "%g" % size,
                    "-setnumber", "mesh_seed", str(seed), GEOMETRY, "-o", mesh],
                   check=True, stdout=subprocess.DEVNULL)
    return mesh


def prm(mesh, size, strain, stop, max_steps, strategy, shear_strength=None, velocity=None):
    text = open(os.path.join(b.ROOT, "prm", "ucs.prm")).read()
    text += "\nsubsection Mesh\n set File = %s\n set Element size = %g\nend\n" % (mesh, size)
    text += "subsection Stage 1\n set Target load factor = %g\nend\n" % (strain * HEIGHT)
    text += ("subsection Path following\n set Stop force fraction = %g\n set Maximum steps = %d\nend\n"
             % (stop, max_steps))
    if strategy:
        text += "subsection Linear solver\n set Strategy = %s\nend\n" % strategy
    if shear_strength is not None:
        text += ("subsection Cohesive law\n subsection Lennard-Jones\n  set Shear strength = %g\n"
                 " end\nend\n" % shear_strength)
    if velocity is not None:
        text += explicit_settings(velocity)
    return text


def youngs_modulus():
    text = open(os.path.join(b.ROOT, "prm", "ucs.prm")).read()
    return float(re.search(r"set Young's modulus\s*=\s*(\S+)", text).group(1))


def run(size, args, directory, shear_strength=None, seed=1):
    name = "h%g%s%s" % (size * 1e3, "" if shear_strength is None else "-t%g" % (shear_strength / 1e6),
                        "" if seed == 1 else "-seed%d" % seed)
    usage = {}
    mesh = mesh_file(size, seed, directory, name)
    summary, seconds, stdout = b.run(prm(mesh, size, args.strain, args.stop, args.max_steps, args.strategy,
                                         shear_strength, args.explicit), directory, name, args.ranks,
                                     usage)
    with open(os.path.join(directory, name, "history.csv")) as handle:
        reader = csv.reader(handle)
        header = next(reader)
        rows = [[float(v) for v in row] for row in reader]
    column = lambda key: [row[header.index(key)] for row in rows]
    stress = [f / AREA for f in column("platen_force")]
    strain = [u / HEIGHT for u in column("platen_displacement")]
    k = max(range(len(rows)), key=lambda i: stress[i])
    # summary.json's: the explicit solver notes its peak at every time step, between the rows.
    peak = summary["peak_force"] / AREA
    strain_at_peak = abs(summary["displacement_at_peak"]) / HEIGHT
    direct = re.search(r"Sparse system: (\d+) factorisations, (\S+) s; cohesive faces (\S+) s", stdout)
    factorisations, factorisation_seconds, face_seconds = (
        (int(direct.group(1)), float(direct.group(2)), float(direct.group(3))) if direct else (0, 0., 0.))
    figures = summary.get("figures", {})
    E_eff = figures.get("effective_youngs_modulus", {}).get("value", float("nan"))
    plane = figures.get("fracture_plane_angle", {}).get("value", float("nan"))
    thickness = figures.get("fracture_plane_thickness", {}).get("value", float("nan"))
    result = dict(size=size, seed=seed, cells=summary["n_cells"], dofs=summary["n_dofs"],
                  faces=summary["n_cohesive_faces"], peak=peak, strain_at_peak=strain_at_peak,
                  past_peak=k < len(rows) - 1 and stress[-1] < stress[k],
                  final_fraction=stress[-1] / peak if peak > 0. else 0.,
                  E_eff=E_eff, steps=summary["steps"], memory=usage["max_rss_mb"],
                  plane=plane, thickness=thickness,
                  newton=summary["newton_iterations"], wall=seconds,
                  timings=summary.get("timings", {}), crack_ratio=summary["crack_ratio"],
                  balance=summary["energy_balance_error"], curve=(strain, stress),
                  message=summary["message"], factorisations=factorisations,
                  factorisation_seconds=factorisation_seconds, face_seconds=face_seconds)
    print("h = %4.1f mm, seed %d: %6d cells %7d dofs %6d faces | peak %6.2f MPa (%+.1f %% exp, %+.1f %% paper) "
          "at %.3f per mille | E_eff %.2f GPa | %d steps %d Newton | %.0f s, %.0f MB | down to %.0f %% "
          "of the peak, crack ratio %.3g, fracture plane %.1f degrees (%.1f mm thick) | %s"
          % (size * 1e3, seed, result["cells"], result["dofs"], result["faces"], peak / 1e6,
             100. * (peak / EXPERIMENT[0] - 1.), 100. * (peak / PAPER[0] - 1.),
             1e3 * strain_at_peak, result["E_eff"] / 1e9, result["steps"], result["newton"], seconds,
             result["memory"], 100. * result["final_fraction"], result["crack_ratio"], plane,
             1e3 * thickness, ", ".join("%s %.1f s" % item for item in result["timings"].items())))
    print("           %d factorisations %.1f s, cohesive faces %.1f s" % (factorisations, factorisation_seconds,
                                                                        face_seconds))
    return result


def calibrate(args, directory):
    """Secant iterations on the Shear strength for the 8 mm peak."""
    guesses, peaks = list(args.guesses), []
    for strength in guesses:
        peaks.append(run(0.008, args, directory, strength)["peak"])
    while abs(peaks[-1] / EXPERIMENT[0] - 1.) > 0.005 and len(guesses) < 6:
        slope = (peaks[-1] - peaks[-2]) / (guesses[-1] - guesses[-2])
        guesses.append(guesses[-1] + (EXPERIMENT[0] - peaks[-1]) / slope)
        peaks.append(run(0.008, args, directory, guesses[-1])["peak"])
    for strength, peak in zip(guesses, peaks):
        print("Shear strength %.4g MPa -> peak %.3f MPa" % (strength / 1e6, peak / 1e6))


def plot(curves, suffix):
    """results/ucs_stress_strain<suffix>.png from the rows of ucs_curves<suffix>.csv."""
    plt = b.pyplot()
    if plt is None:
        return
    figure, axes = plt.subplots(figsize=(6, 4))
    for size in sorted({float(c[0]) for c in curves}, reverse=True):
        curve = [c for c in curves if float(c[0]) == size]
        axes.plot([1e3 * float(c[1]) for c in curve], [float(c[2]) / 1e6 for c in curve],
                  label="%g mm" % size)
    axes.plot([1e3 * EXPERIMENT[1]], [EXPERIMENT[0] / 1e6], "k*", label="experiment peak")
    axes.plot([1e3 * PAPER[1]], [PAPER[0] / 1e6], "ks", label="paper (CDEM) peak")
    axes.set_xlabel("axial strain (per mille)")
    axes.set_ylabel("axial stress (MPa)")
    axes.legend()
    b.save_plot(plt, figure, "ucs_stress_strain%s.png" % suffix)


def plot_realisations(results, suffix):
    """results/ucs_peaks<suffix>.png: every mesh's peak against its element size, with the
    experiment's and the +-2 % band."""
    plt = b.pyplot()
    if plt is None:
        return
    figure, axes = plt.subplots(figsize=(6, 4))
    for seed in sorted({r["seed"] for r in results}):
        mine = [r for r in results if r["seed"] == seed]
        axes.plot([1e3 * r["size"] for r in mine], [r["peak"] / 1e6 for r in mine], "o",
                  label="mesh seed %d" % seed)
    axes.axhline(EXPERIMENT[0] / 1e6, color="k", label="experiment")
    axes.axhspan(0.98 * EXPERIMENT[0] / 1e6, 1.02 * EXPERIMENT[0] / 1e6, color="0.9",
                 label="experiment +-2 %")
    axes.set_xlabel("element size (mm)")
    axes.set_ylabel("peak axial stress (MPa)")
    axes.legend()
    b.save_plot(plt, figure, "ucs_peaks%s.png" % suffix)


def merged(name, header, rows):
    """`rows` (first column the element size in mm) and the rows of results/`name` for the
    other sizes, coarsest first, under the union of both headers (a column one side lacks
    left empty)."""
    path = os.path.join(b.RESULTS, name)
    if not os.path.exists(path):
        return header, rows
    with open(path) as handle:
        reader = csv.reader(handle)
        old_header = next(reader)
        old_rows = list(reader)
    sizes = {float(row[0]) for row in rows}
    union = old_header + [key for key in header if key not in old_header]
    pick = lambda keys, row: [row[keys.index(key)] if key in keys else "" for key in union]
    kept = ([pick(old_header, row) for row in old_rows if float(row[0]) not in sizes]
            + [pick(header, row) for row in rows])
    return union, sorted(kept, key=lambda row: -float(row[0]))


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--sizes", type=float, nargs="+", default=[0.02, 0.012, 0.01, 0.008])
    parser.add_argument("--ranks", type=int, default=1)
    parser.add_argument("--strain", type=float, default=6e-3)
    parser.add_argument("--stop", type=float, default=0.5)
    parser.add_argument("--max-steps", type=int, default=2000)
    parser.add_argument("--strategy", default="")
    parser.add_argument("--calibrate", action="store_true")
    parser.add_argument("--guesses", type=float, nargs=2, default=[12e6, 16e6],
                        help="the first two Shear strengths of --calibrate, Pa")
    parser.add_argument("--append", action="store_true")
    parser.add_argument("--explicit", type=float, metavar="VELOCITY")
    parser.add_argument("--seeds", type=int, nargs="+", default=[1])
    args = parser.parse_args()
    directory = tempfile.mkdtemp(prefix="ljcz-ucs-")
    if args.calibrate:
        calibrate(args, directory)
        return
    E = youngs_modulus()
    results = []
    # Written after every run: a long study stopped half way keeps the sizes it finished.
    for size in args.sizes:
        for seed in args.seeds:
            results.append(run(size, args, directory, seed=seed))
            write_results(results, args, E)


def write_results(results, args, E):
    sections = sorted({key for r in results for key in r["timings"]})
    header = (["element_size_mm", "mesh_seed", "cells", "dofs", "cohesive_faces", "peak_stress_MPa",
               "error_vs_experiment", "error_vs_paper", "strain_at_peak_per_mille", "past_peak",
               "effective_youngs_modulus_GPa", "E_eff_over_E", "steps", "newton_iterations",
               "wall_seconds", "ranks", "crack_ratio", "energy_balance_error", "factorisations",
               "seconds_factorisation", "seconds_cohesive_faces", "final_stress_fraction",
               "fracture_plane_angle_degrees", "fracture_plane_thickness_mm", "max_rss_mb"]
              + ["seconds_" + s.replace(" ", "_") for s in sections])
    rows = [[r["size"] * 1e3, r["seed"], r["cells"], r["dofs"], r["faces"], "%.4f" % (r["peak"] / 1e6),
             "%.4f" % (r["peak"] / EXPERIMENT[0] - 1.), "%.4f" % (r["peak"] / PAPER[0] - 1.),
             "%.4f" % (1e3 * r["strain_at_peak"]), r["past_peak"], "%.4f" % (r["E_eff"] / 1e9),
             "%.4f" % (r["E_eff"] / E), r["steps"], r["newton"], "%.1f" % r["wall"], args.ranks,
             "%.4g" % r["crack_ratio"], "%.3g" % r["balance"], r["factorisations"],
             "%.2f" % r["factorisation_seconds"], "%.2f" % r["face_seconds"],
             "%.4f" % r["final_fraction"], "%.2f" % r["plane"], "%.2f" % (1e3 * r["thickness"]),
             "%.0f" % r["memory"]]
            + ["%.2f" % r["timings"].get(s, 0.) for s in sections] for r in results]
    print(b.table(header, rows))
    realisations = args.seeds != [1]
    curve_header = ["element_size_mm"] + (["mesh_seed"] if realisations else []) + ["strain",
                                                                                   "stress_Pa"]
    curves = [[r["size"] * 1e3] + ([r["seed"]] if realisations else []) + ["%.6g" % e, "%.6g" % s]
              for r in results for e, s in zip(*r["curve"])]
    suffix = ("_explicit" if args.explicit else "") + ("_realisations" if realisations else "")
    if args.append:
        header, rows = merged("ucs_mesh_study%s.csv" % suffix, header, rows)
        _, curves = merged("ucs_curves%s.csv" % suffix, curve_header, curves)
    b.write_csv("ucs_mesh_study%s.csv" % suffix, header, rows)
    b.write_csv("ucs_curves%s.csv" % suffix, curve_header, curves)
    if realisations:
        plot_realisations(results, suffix)
    else:
        plot(curves, suffix)


if __name__ == "__main__":
    main()
