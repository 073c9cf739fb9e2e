#!/usr/bin/env python3
"""Uniaxial compression of the cylinder with every face cohesive (prm/ucs.prm), coarse.

Usage: scene_ucs.py <ljcz> <repository root> <run directory>
       scene_ucs.py --parallel <ljcz> <repository root> <run directory>

prm/ucs.prm on meshes/ucs_cylinder_20mm.msh (meshes/ucs_cylinder.geo at 20 mm), with a
Shear strength of 12 MPa (SHEAR_STRENGTH says why), run past
its peak serially into <run directory>/np1 (ctest: scene_ucs, one core), then with
--parallel on 2 MPI ranks to that run's peak (ctest: scene_ucs_mpi, two cores, after
scene_ucs, whose run it reads):
- the run gets through the peak (the force falls after it, to 90 % of the peak), no NaN in
  history.csv, and every step past the peak dissipates at least a tenth of the energy its
  load releases (the faces fail; the cylinder does not unload elastically, which the
  default energy measure let it do);
- the energy balance (work summed from history.csv against elastic + interface energy +
  dissipations) within the path following's Energy tolerance;
- the peak stress within 5 % of REFERENCE_PEAK, committed from a run of this mesh (it is
  recomputed when the law or the inputs change on purpose: the mesh is too coarse for the
  figure to mean anything against the experiment, the check catches unintended changes);
- 2 ranks equal 1 rank up to the peak (the parallel run stops there): every history
  column within 1e-8 of its largest value (100 times the prm's Newton tolerance), the same
  steps, each within one Newton iteration, in every row before the peak step. The peak
  step itself is not compared: it is the first step of the run reached after failed
  attempts (energy steps whose Newton solve cycles, cut back twice), and which attempt
  converges, and where, hangs on the round-off of the failed ones, which the 2-rank sparse
  solve does not repeat. Measured in 1 of 3-4 runs: the 2-rank run's peak step took 10 iterations to
  another load (0.5867 against 0.5983 mm of platen travel), every earlier row within 1.1e-11
  and the same iterations.

Cost in the suite on 2 quiet cores: 37-43 s the serial run (it holds one slot, while MUMPS
runs on OpenBLAS's two threads), 12-13 s the parallel one; the serial one 20-23 s alone. With
scene_mesh the longest tests, hence the label `long`. MUMPS keeps OpenBLAS's threads: under
OPENBLAS_NUM_THREADS=1 the runs agree to 1e-11 until the step before the
peak, and at the peak step the 2-rank run takes another Newton path (11 iterations against
5, friction dissipation 2.4e-2 apart).
"""

import math
import os
import shutil
import sys

import ljcz_testing as t

# The test's Shear strength: 12 MPa, not prm/ucs.prm's calibrated 14.6 MPa (15.2 MPa before
# the explicit calibration, where this was measured). At 15.2 MPa the
# 20 mm run meets failed attempts (energy steps whose Newton solve cycles) from 6 steps
# before its peak, where 2 ranks and 1 part ways (the 2-rank run stopped 2 steps short of the
# serial peak row), and it costs 95 s in the suite against 12 s; its peak is 41.58 MPa at
# 4.144 per mille (41.76 at 4.167 with OpenBLAS's two threads: the peak is sampled after
# failed attempts). At 12 MPa the first failed attempts come at the peak step.
SHEAR_STRENGTH = 12e6
# Peak axial stress of the 20 mm mesh at SHEAR_STRENGTH, Pa (35.610 MPa at 3.739 per mille;
# benchmarks/ucs_mesh_study.py prints it). 35.589 MPa before displacement steps started from
# a prediction, 35.510 MPa before they started from a fresh tangent: the same curve, its
# peak sampled by other steps.
REFERENCE_PEAK = 35.61e6
AREA = math.pi * 0.04 ** 2
HEIGHT = 0.16
TOLERANCE = 1e-8


def peak_row(header, rows):
    force = t.column(header, rows, "platen_force")
    return max(range(len(rows)), key=lambda k: force[k])


def run(checks, ljcz, root, directory, ranks, extra=""):
    """prm/ucs.prm on the 20 mm mesh in directory/np<ranks>; its outputs, or None if it failed."""
    settings = ("subsection Mesh\n set File = %s\nend\n"
                "subsection Path following\n set Stop force fraction = 0.9\nend\n"
                "subsection Cohesive law\n subsection Lennard-Jones\n"
                "  set Shear strength = %g\n end\nend\n"
                % (os.path.join(root, "meshes", "ucs_cylinder_20mm.msh"), SHEAR_STRENGTH))
    prm, output = t.write_prm(os.path.join(root, "prm", "ucs.prm"), directory, "np%d" % ranks,
                              settings + extra)
    if os.path.exists(output):
        shutil.rmtree(output)
    result = t.run(ljcz, prm, ranks, timeout=1800)
    # The parallel run stops at its step limit (exit 2: stopped, not converged).
    if not checks.check(result.returncode in (0, 2) if extra else result.returncode == 0,
                        "%d ranks: exit %d %s" % (ranks, result.returncode, result.stderr.strip()[-400:])):
        return None
    return t.read_outputs(output)


def serial(checks, ljcz, root, directory):
    results = run(checks, ljcz, root, directory, 1)
    if results is None:
        return
    summary, header, rows = results
    checks.check(t.all_finite(rows), "no NaN in history.csv")
    k = peak_row(header, rows)
    force = t.column(header, rows, "platen_force")
    checks.check(k < len(rows) - 1 and force[-1] < force[k], "past the peak (row %d of %d)" % (k, len(rows)))
    peak = force[k] / AREA
    strain = t.column(header, rows, "platen_displacement")[k] / HEIGHT
    print("peak %.4g MPa at %.4g per mille, %d steps" % (peak / 1e6, 1e3 * strain, len(rows)))
    # summary.json's specimen figures, from history.csv and the cylinder's nominal
    # section and height (not the prm's Specimen entries): the same arithmetic on the
    # same numbers, to round-off.
    # The effective modulus is the chord modulus: the least-squares slope of stress on strain
    # over the rows before the peak at 10-40 % of it.
    figures = summary["figures"]
    modulus, n_chord = t.chord_modulus([abs(f) / AREA for f in force],
                                       [abs(u) / HEIGHT for u in t.column(header, rows, "platen_displacement")])
    checks.check(modulus is not None, "%d rows at 10-40 %% of the peak" % n_chord)
    for name, expected in (("peak_stress", abs(force[k]) / AREA), ("strain_at_peak", abs(strain)),
                           ("effective_youngs_modulus", modulus or float("nan"))):
        value = figures[name]["value"]
        checks.check(abs(value / expected - 1.) <= 1e-9, "summary.json %s %.9g, from history.csv %.9g"
                     % (name, value, expected))
    checks.check(figures["peak_stress"].get("reference") == 40.03e6,
                 "peak_stress against the experiment's 40.03 MPa")
    # Only that the prm asks for the plane: its fit is checked against an interface of
    # known angle in scene_mesh; on this mesh the damage is diffuse and the angle means
    # nothing (doc/ucs.md).
    present = all(name in figures for name in ("fracture_plane_angle", "fracture_plane_thickness"))
    checks.check(present, "summary.json has the fracture plane (%s)"
                 % (", ".join("%s %.4g" % (n, figures[n]["value"])
                              for n in ("fracture_plane_angle", "fracture_plane_thickness"))
                    if present else "missing"))
    # Past the peak the force falls because faces fail, not because the cylinder unloads
    # elastically: every step past the peak whose load releases energy, (F0 du - u0 dF) / 2
    # from history.csv, dissipates (cohesive plus friction) at least a tenth of it. Along
    # the secant a failing step dissipates what it releases up to first order (measured:
    # 0.28-0.74 of it); under the release measure the cylinder unloaded from the third
    # step past the peak on, dissipating 0.0025 of the release (doc/ucs.md).
    displacement = t.column(header, rows, "platen_displacement")
    dissipated = [a + b for a, b in zip(t.column(header, rows, "dissipation_cohesive"),
                                        t.column(header, rows, "dissipation_friction"))]
    ratios = []
    for i in range(k + 1, len(rows)):
        release = 0.5 * (force[i - 1] * (displacement[i] - displacement[i - 1])
                         - displacement[i - 1] * (force[i] - force[i - 1]))
        if release > 0.:
            ratios.append((dissipated[i] - dissipated[i - 1]) / release)
    checks.check(ratios and min(ratios) >= 0.1,
                 "every step past the peak dissipates at least 0.1 of what it releases "
                 "(%d steps, least %.3g)" % (len(ratios), min(ratios) if ratios else 0.))
    inputs = t.Inputs(ljcz, os.path.join(root, "prm", "ucs.prm"))
    tolerance = inputs.number("Path following/Energy tolerance")
    balance = t.energy_balance_error(header, rows, [("platen_displacement", "platen_force")])
    checks.check(balance <= tolerance, "energy balance error %.2e (limit %g)" % (balance, tolerance))
    if REFERENCE_PEAK is not None:
        checks.check(abs(peak / REFERENCE_PEAK - 1.) <= 0.05,
                     "peak %.5g Pa against the reference %.5g Pa (limit 5 %%)" % (peak, REFERENCE_PEAK))


def parallel(checks, ljcz, root, directory):
    """2 ranks against the serial run left in directory/np1, up to its peak."""
    _, header, rows = t.read_outputs(os.path.join(directory, "np1"))
    k = peak_row(header, rows)
    peak_step = int(rows[k][header.index("step")])
    results = run(checks, ljcz, root, directory, 2,
                  "subsection Path following\n set Maximum steps = %d\nend\n" % peak_step)
    if results is None:
        return
    _, header2, rows2 = results
    if checks.check(len(rows2) == k + 1, "2 ranks reach the peak row (%d rows)" % len(rows2)):
        worst, where = t.largest_relative_difference(header, rows[:k], rows2[:k],
                                                     ("wall_seconds", "newton_iterations"))
        checks.check(worst <= TOLERANCE, "2 ranks vs 1 before the peak step: %.2e (%s; limit %g)"
                     % (worst, where, TOLERANCE))
        # A count, not a figure: where faces switch between stick and slip, the last
        # iterate of a step lands on either side of the residual tolerance depending on
        # rounding (the peak step took 5 iterations on one rank and 6 on two, every
        # figure equal to 2e-9), so a step may take one iteration more or less.
        iterations = [t.column(header, r[:k], "newton_iterations") for r in (rows, rows2)]
        spread = max(abs(a - b) for a, b in zip(*iterations))
        checks.check(spread <= 1, "Newton iterations per step on 2 ranks within one of 1 rank's "
                     "(largest difference %d)" % spread)


def main():
    arguments = sys.argv[1:]
    part = parallel if arguments[0] == "--parallel" else serial
    ljcz, root, directory = arguments[1:] if part is parallel else arguments
    checks = t.Checks()
    os.makedirs(directory, exist_ok=True)
    part(checks, ljcz, root, directory)
    return checks.report()


if __name__ == "__main__":
    sys.exit(main())
