#!/usr/bin/env python3
"""Mode-I tension, coarse regression (scenes.md section 1; issue: DG solver and Mode-I scene).

Usage: scene_mode_I.py <ljcz> <prm/mode_I.prm>

Runs the shipped prm (10 x 20 cells) to complete separation and checks the physics:
- peak traction within 0.1 % of sigma_t (the issue asks 0.2 %): the step control
  resolves the peak to 1 % of its load factor, which costs about 1e-4 of the peak;
  the clamped grips (nu = 0.25) leave the traction at the peak uniform to 2e-5;
- cohesive dissipation within 0.5 % of G_I x area (exactly G_I per point at breakage;
  0.5 % covers the work of the traction jump at the cut-off);
- energy balance better than 1 % (trapezoidal external work, second order in the step);
- the run ends by complete separation, history.csv has the documented columns and
  only finite numbers, the ParaView files are there under the documented names;
- the same block in 3D (4 x 8 x 2 hexahedra, 5 cm deep): peak and dissipation as in 2D.
"""

import os

import sys
import tempfile

import ljcz_testing as t


def main():
    ljcz, base = sys.argv[1], sys.argv[2]
    checks = t.Checks()
    with tempfile.TemporaryDirectory(prefix="ljcz-mode-I-") as tmp:
        prm, output = t.write_prm(base, tmp, "mode-I")
        result = t.run(ljcz, prm)
        checks.check(result.returncode == 0, "exit code %d (%s)" % (result.returncode, result.stderr.strip()))
        summary, header, rows = t.read_outputs(output)
        figures = summary["figures"]

        checks.check(summary["converged"] and "separation" in summary["message"],
                     "ends by complete separation: %s" % summary["message"])
        checks.check(header[:len(t.HISTORY_COLUMNS)] == t.HISTORY_COLUMNS,
                     "history.csv starts with the columns of outputs.md")
        checks.check(t.all_finite(rows), "history.csv holds finite numbers only")
        error = figures["peak_traction"]["relative_error"]
        checks.check(abs(error) <= 1e-3, "peak traction vs sigma_t: %.3e (limit 1e-3)" % error)
        error = figures["dissipation_cohesive"]["relative_error"]
        checks.check(abs(error) <= 5e-3, "cohesive dissipation vs G_I x area: %.3e (limit 5e-3)" % error)
        error = figures["spring_dissipation"]["relative_error"]
        checks.check(abs(error) <= 5e-3, "middle spring vs 0.05 J: %.3e (limit 5e-3)" % error)
        balance = summary["energy_balance_error"]
        checks.check(balance <= 1e-2, "energy balance error %.3e (limit 1e-2)" % balance)
        checks.check(rows[-1][5] == 1.0, "crack ratio ends at 1")
        mean_iterations = summary["newton_iterations"] / summary["steps"]
        checks.check(mean_iterations <= 5., "%.2f Newton iterations per step (limit 5)" % mean_iterations)
        for name in ("solution.pvd", "solution-0000.pvtu", "interface.pvd", "interface-0000.pvtu"):
            checks.check(os.path.isfile(os.path.join(output, name)), "field output " + name)
        checks.check('file="solution-0000.pvtu"' in open(os.path.join(output, "solution.pvd")).read(),
                     "solution.pvd points at solution-0000.pvtu")

        prm, output = t.write_prm(base, tmp, "mode-I-3d", "set Dimension = 3\nsubsection Geometry\n"
                                  " set Thickness = 0.05\n set Cells along width = 4\n"
                                  " set Cells along height = 8\n set Cells along thickness = 2\nend")
        result = t.run(ljcz, prm)
        checks.check(result.returncode == 0, "3D: exit code %d (%s)" % (result.returncode, result.stderr.strip()))
        summary, _, rows = t.read_outputs(output)
        figures = summary["figures"]
        checks.check(summary["converged"], "3D: " + summary["message"])
        error = figures["peak_traction"]["relative_error"]
        checks.check(abs(error) <= 1e-3, "3D: peak traction vs sigma_t: %.3e (limit 1e-3)" % error)
        error = figures["dissipation_cohesive"]["relative_error"]
        checks.check(abs(error) <= 5e-3, "3D: cohesive dissipation vs G_I x area: %.3e" % error)
        checks.check(summary["energy_balance_error"] <= 1e-2, "3D: energy balance %.3e" % summary["energy_balance_error"])
    return checks.report()


if __name__ == "__main__":
    sys.exit(main())
