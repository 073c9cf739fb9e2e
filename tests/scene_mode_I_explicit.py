#!/usr/bin/env python3
"""Mode-I tension with the explicit solver (issue 14), on the coarse mesh of prm/mode_I.prm.

Usage: scene_mode_I_explicit.py <ljcz> <prm/mode_I.prm>

The references are computed here from the inputs of the run (t.Inputs): the peak traction
is the tensile strength sigma_t, the cohesive dissipation G_I x width x thickness. The
energy balance W = E_elastic + E_interface + D_cohesive + D_friction + E_kinetic + D_damping
takes W from the history (a row every time step, the trapezoidal sum of grip force times
grip displacement, as the scheme's own work), the other terms from its last row.

- Undamped at 5 cm/s (the peak is reached after about 2 periods of the slowest mode, the
  velocity rising smoothly over the first): peak, dissipation and balance within 2 %, the
  kinetic energy bounded by the work put in at every row (0.9 x the critical step).
- Local (CDEM) damping, alpha = 0.8, to just past the peak: the balance within 2 % with the
  damping work a tenth of it or more, so that the damping term is what closes it.
- 1.5 x the critical step: the run stops (exit code 2) with the message naming the safety
  factor entry, and history.csv and summary.json hold finite numbers only.
"""

import math
import sys
import tempfile

import ljcz_testing as t

TOLERANCE = 2e-2
ENERGY_TERMS = ("energy_elastic", "energy_interface", "dissipation_cohesive", "dissipation_friction",
                "energy_kinetic", "dissipation_damping")


def explicit(velocity, damping="none", coefficient=0., factor=0.9, stop_fraction=0.):
    # No field frames but the last: under Output interval = automatic the frame of a new
    # peak is rewritten at each row that rises above it, which with a row every time step
    # is most rows of the loading (5600 frames in the local-damping run's 12000 rows, 16 s
    # of its 17 s).
    # The checks read history.csv and summary.json only, which the frames leave unchanged.
    return ("set Output interval = 0\n"
            "subsection Solver\n set Type = explicit\n subsection Explicit\n"
            "  set Loading velocity = %g\n  set Damping = %s\n  set Damping coefficient = %g\n"
            "  set Time step safety factor = %g\n  set History interval = 1\n end\nend\n"
            "subsection Path following\n set Stop force fraction = %g\nend\n"
            % (velocity, damping, coefficient, factor, stop_fraction))


def balance_error(header, rows):
    """The balance error at the last row, the work summed from the rows; the last row."""
    work = t.external_work(header, rows, [("grip_displacement", "grip_force")])
    last = dict(zip(header, rows[-1]))
    accounted = sum(last[name] for name in ENERGY_TERMS)
    return abs(work - accounted) / abs(work), last


def main():
    ljcz, base = sys.argv[1], sys.argv[2]
    inputs = t.Inputs(ljcz, base)
    law = t.LawInputs(inputs)
    area = inputs.number("Geometry/Width") * inputs.number("Geometry/Thickness")
    sigma_t, fracture_energy = law.sigma_t, law.G_I
    checks = t.Checks()
    with tempfile.TemporaryDirectory(prefix="ljcz-explicit-") as tmp:
        prm, output = t.write_prm(base, tmp, "undamped", explicit(5e-2))
        result = t.run(ljcz, prm)
        checks.check(result.returncode == 0, "undamped: exit code %d (%s)" % (result.returncode,
                                                                            result.stderr.strip()))
        summary, header, rows = t.read_outputs(output)
        checks.check(summary["solver"] == "explicit" and "separation" in summary["message"],
                     "undamped: ends by complete separation: %s" % summary["message"])
        checks.check(header[:len(t.HISTORY_COLUMNS)] == t.HISTORY_COLUMNS
                     and header[-2:] == ["energy_kinetic", "dissipation_damping"],
                     "history.csv: the columns of doc/outputs.md, kinetic and damping energy last")
        checks.check(t.all_finite(rows), "undamped: history.csv holds finite numbers only")
        error = summary["peak_force"] / area / sigma_t - 1.
        checks.check(abs(error) <= TOLERANCE, "undamped: peak traction vs sigma_t %.3e (limit 2e-2)" % error)
        error, last = balance_error(header, rows)
        checks.check(error <= TOLERANCE, "undamped: energy balance error %.3e (limit 2e-2)" % error)
        error = last["dissipation_cohesive"] / (fracture_energy * area) - 1.
        checks.check(abs(error) <= TOLERANCE,
                     "undamped: cohesive dissipation vs G_I x area %.3e (limit 2e-2)" % error)
        kinetic, work = header.index("energy_kinetic"), header.index("work_external")
        bounded = all(row[kinetic] <= row[work] + 1e-12 * fracture_energy * area for row in rows)
        checks.check(bounded, "0.9 x the critical step: kinetic energy <= work put in at every row")

        prm, output = t.write_prm(base, tmp, "local", explicit(2e-2, "local", 0.8, 0.9, 0.9))
        result = t.run(ljcz, prm)
        checks.check(result.returncode == 0, "local damping: exit code %d (%s)" % (result.returncode,
                                                                                 result.stderr.strip()))
        summary, header, rows = t.read_outputs(output)
        error, last = balance_error(header, rows)
        share = last["dissipation_damping"] / last["work_external"]
        checks.check(share >= 0.1, "local damping: damping work %.3f of the work put in (>= 0.1)" % share)
        checks.check(error <= TOLERANCE, "local damping: energy balance error %.3e (limit 2e-2)" % error)

        prm, output = t.write_prm(base, tmp, "unstable", explicit(5e-2, factor=1.5))
        result = t.run(ljcz, prm)
        checks.check(result.returncode == 2, "1.5 x the critical step: exit code %d (2: stopped)"
                     % result.returncode)
        summary, header, rows = t.read_outputs(output)
        message = summary["message"]
        checks.check(not summary["converged"] and "unstable" in message
                     and "Time step safety factor" in message, "1.5 x: the message says why: " + message)
        checks.check("unstable" in result.stdout, "1.5 x: the closing line says so")
        checks.check(t.all_finite(rows), "1.5 x: history.csv holds finite numbers only")
        numbers = [value for value in summary.values() if isinstance(value, float)]
        checks.check(all(math.isfinite(value) for value in numbers), "1.5 x: summary.json holds finite numbers")
    return checks.report()


if __name__ == "__main__":
    sys.exit(main())
