#!/usr/bin/env python3
"""Newton holding the points' sides (Nonlinear solver/Hold branches from iteration) finds the
states that Newton free to switch sides finds.

Usage: held_branches.py <ljcz> <repository root>

prm/direct_shear.prm (Cho et al.'s series: eleven normal stresses, friction sliding in contact
and the shear curve softening, the strength coupled to tension) twice: as shipped, and with
every point's sides held from the first Newton iteration of each step on, Branch tolerance 0
(a state is accepted only where every point is on the side its jump selects).
- The held run completes every sample (exit 0). While a point held sliding kept the
  traction bound t / |t| deep inside its cone, the run did not get through its first step:
  the traction turned over where the trial stress t passed zero, and Newton never converged
  (exit 2).
- Both runs take steps of one size (Target iterations above Maximum iterations: no step
  grows or shrinks with Newton's iteration counts, which holding changes), so they take the
  same steps until one of them cuts one back, near each peak. Up to there they solve the
  same equations at the same loads, each to a residual of Residual tolerance (1e-8) of its
  force scale, so every history column agrees within 100 times that of its largest value,
  as the MPI-against-serial tests ask. Measured when this was written: at most 2.1e-11 (the
  friction dissipation), over 564 rows.
- Those rows are not only elastic: friction has dissipated in some of them and the cohesive
  faces in some (measured: 413 and 6), so the comparison crosses both kinds of kink.
"""

import os
import sys
import tempfile

import ljcz_testing as t

# Steps of one size, whatever Newton's iteration counts: both runs then take the same steps
# until one of them has to cut one back.
STEPS = """subsection Path following
  set Initial increment = 2e-6
  set Maximum increment = 2e-6
  set Target iterations = 100
end
"""
HOLD = """subsection Nonlinear solver
  set Hold branches from iteration = 1
  set Branch tolerance             = 0
end
"""
SAMPLES = 11
TOLERANCE = 100 * 1e-8


def samples(output):
    return [t.read_outputs(os.path.join(output, "sample-%02d" % k)) for k in range(SAMPLES)]


def main():
    ljcz, root = sys.argv[1:]
    checks = t.Checks()
    base = os.path.join(root, "prm", "direct_shear.prm")
    with tempfile.TemporaryDirectory() as tmp:
        runs = {}
        for name, settings in (("free", STEPS), ("held", STEPS + HOLD)):
            prm, output = t.write_prm(base, tmp, name, settings)
            result = t.run(ljcz, prm, timeout=300)
            checks.check(result.returncode == 0, "%s run completes, exit %d %s"
                         % (name, result.returncode, result.stderr.strip()[-300:]))
            if result.returncode != 0:
                return checks.report()
            runs[name] = samples(output)

        compared = friction_rows = cohesive_rows = 0
        worst, where = 0., ""
        for (_, header, free), (_, _, held) in zip(runs["free"], runs["held"]):
            load = header.index("load_factor")
            same = 0
            while (same < min(len(free), len(held)) and free[same][load] == held[same][load]):
                same += 1
            difference, column = t.largest_relative_difference(
                header, free[:same], held[:same], ignore=("wall_seconds", "newton_iterations"))
            if difference > worst:
                worst, where = difference, column
            compared += same
            friction = header.index("dissipation_friction")
            cohesive = header.index("dissipation_cohesive")
            friction_rows += sum(1 for row in free[:same] if row[friction] > 0.)
            cohesive_rows += sum(1 for row in free[:same] if row[cohesive] > 0.)
        checks.check(worst <= TOLERANCE, "rows at the same loads agree: largest difference %.2e "
                     "(%s) <= %.0e of each column's largest value, over %d rows"
                     % (worst, where, TOLERANCE, compared))
        checks.check(friction_rows > 0 and cohesive_rows > 0,
                     "the rows compared cross the kinks: friction dissipated in %d, the "
                     "cohesive faces in %d" % (friction_rows, cohesive_rows))
    return checks.report()


if __name__ == "__main__":
    sys.exit(main())
