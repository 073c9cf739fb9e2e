#!/usr/bin/env python3
"""The UCS cylinder's full curve with the explicit solver (prm/ucs_explicit.prm), coarse.

Usage: scene_ucs_explicit.py <ljcz> <repository root>

prm/ucs_explicit.prm on meshes/ucs_cylinder_20mm.msh, the platen at VELOCITY instead of the
shipped 0.1 m/s (a quarter of the time steps: 9 s on one core against 29 s; the peak
0.85 % higher), through the peak until the force has fallen to half of it (the prm's Stop
force fraction):
- exit 0, ended by the stop fraction (the last row at or below half of summary.json's peak
  force, the peak row before it), no NaN in history.csv;
- the energy balance at the last row: work_external (the solver's sum over every time
  step) against elastic + interface + kinetic energy + cohesive and friction dissipation +
  damping work, within TOLERANCE (scene_mode_I_explicit.py's: the central-difference scheme
  with the step at 0.9 of its critical value; measured 1.4e-3);
- quasi-static up to the peak: the kinetic energy at the peak row below 1 % of the work
  (measured 0.07 %; a platen too fast for the cylinder would carry its inertia into the
  peak);
- the peak stress within 5 % of REFERENCE_PEAK, committed from a run of this mesh at this
  velocity (recomputed when the law or the inputs change on purpose, as scene_ucs.py's);
- summary.json's peak_stress at least the largest row's (the solver notes the peak at every
  time step, between the rows, 500 steps apart), and at most what the cells' E adds to it
  over the strain to the next or the previous row; its effective_youngs_modulus the chord modulus computed here from the rows (least-squares
  slope of stress on strain over the rows before the peak at 10-40 % of it) to 1e-9.
"""

import math
import os
import sys
import tempfile

import ljcz_testing as t

VELOCITY = 0.4
# Peak axial stress of the 20 mm mesh at VELOCITY with prm/ucs.prm's 14.6 MPa Shear
# strength, Pa (41.308 MPa; 40.961 MPa at 0.1 m/s).
REFERENCE_PEAK = 41.31e6
AREA = math.pi * 0.04 ** 2
HEIGHT = 0.16
TOLERANCE = 2e-2
ENERGY_TERMS = ("energy_elastic", "energy_interface", "dissipation_cohesive", "dissipation_friction",
                "energy_kinetic", "dissipation_damping")


def main():
    ljcz, root = sys.argv[1:]
    checks = t.Checks()
    with tempfile.TemporaryDirectory(prefix="ljcz-ucs-explicit-") as tmp:
        settings = ("subsection Mesh\n set File = %s\nend\n"
                    "subsection Solver\n subsection Explicit\n  set Loading velocity = %g\n end\nend\n"
                    % (os.path.join(root, "meshes", "ucs_cylinder_20mm.msh"), VELOCITY))
        # ucs_explicit.prm includes prm/ucs.prm by a path relative to the top directory.
        prm, output = t.write_prm(os.path.join(root, "prm", "ucs_explicit.prm"), tmp, "run", settings)
        result = t.run(ljcz, prm, cwd=root)
        if not checks.check(result.returncode == 0, "exit %d %s" % (result.returncode, result.stderr.strip()[-400:])):
            return checks.report()
        summary, header, rows = t.read_outputs(output)
        checks.check(t.all_finite(rows), "no NaN in history.csv (%d rows)" % len(rows))
        force = [abs(f) for f in t.column(header, rows, "platen_force")]
        k = max(range(len(rows)), key=lambda i: force[i])
        checks.check(0 < k < len(rows) - 1 and force[-1] <= 0.5 * summary["peak_force"],
                     "down to half the peak: the last row at %.3f of the peak force (peak row %d of %d)"
                     % (force[-1] / summary["peak_force"], k, len(rows)))

        last = dict(zip(header, rows[-1]))
        accounted = sum(last[name] for name in ENERGY_TERMS)
        balance = abs(last["work_external"] - accounted) / abs(last["work_external"])
        checks.check(balance <= TOLERANCE, "energy balance at the end %.2e (limit %g; work %.4g J, kinetic %.3g J)"
                     % (balance, TOLERANCE, last["work_external"], last["energy_kinetic"]))
        at_peak = dict(zip(header, rows[k]))
        ratio = at_peak["energy_kinetic"] / at_peak["work_external"]
        checks.check(ratio <= 1e-2, "kinetic energy at the peak row %.2e of the work (limit 1e-2)" % ratio)

        figures = summary["figures"]
        peak = figures["peak_stress"]["value"]
        error = peak / REFERENCE_PEAK - 1.
        checks.check(abs(error) <= 5e-2, "peak %.4g MPa against the reference %.4g MPa: %+.2e (limit 5e-2)"
                     % (peak / 1e6, REFERENCE_PEAK / 1e6, error))
        # Between two rows the stress rises at most as fast as the cells' E would carry it
        # (the faces only add compliance).
        row_peak = force[k] / AREA
        # (ucs_explicit.prm takes its material from prm/ucs.prm, by `include`.)
        E = t.Inputs(ljcz, os.path.join(root, "prm", "ucs.prm")).number("Elastic material/Young's modulus")
        strain = [abs(u) / HEIGHT for u in t.column(header, rows, "platen_displacement")]
        bound = row_peak
        if 0 < k < len(rows) - 1:
            bound += E * max(strain[k + 1] - strain[k], strain[k] - strain[k - 1])
        checks.check(row_peak <= peak * (1. + 1e-12) and peak <= bound,
                     "summary.json peak_stress %.6g Pa, between the largest row's %.6g Pa and the "
                     "most E allows between rows, %.6g Pa" % (peak, row_peak, bound))
        modulus, n_chord = t.chord_modulus([f / AREA for f in force], strain)
        if checks.check(modulus is not None, "%d rows at 10-40 %% of the peak" % n_chord):
            value = figures.get("effective_youngs_modulus", {}).get("value", float("nan"))
            checks.check(abs(value / modulus - 1.) <= 1e-9,
                         "summary.json effective_youngs_modulus %.9g Pa, the chord modulus of the rows %.9g Pa"
                         % (value, modulus))
    return checks.report()


if __name__ == "__main__":
    sys.exit(main())
