#!/usr/bin/env python3
"""Linear solver/Factorisation reuse: the same path as a factorisation of every tangent.

Usage: factorisation_reuse.py <ljcz> <repository root> <run directory>

prm/ucs.prm on meshes/ucs_cylinder_20mm.msh (every face cohesive, friction in contact: a
tangent that changes at every Newton iteration and is not symmetric where faces slide), up
to 0.5 mm of platen travel, three quarters of the way to its peak, twice:
- Factorisation reuse = 0: every tangent factorised (MUMPS);
- = 20: GMRES preconditioned with the last factorisation, which converges for most
  tangents: the run must factorise fewer tangents and report the solves it made so. It
  must also factorise more than the first tangent: where many points switch branches
  GMRES does not converge in 20 iterations, and the fallback (factorise that tangent)
  runs too (measured: 12 factorisations and 153 solves on earlier factors, against 130).
The run with reuse must give the first's history.csv: the same rows, every column (the
wall time aside) within TOLERANCE of its largest value (measured: 2.5e-13). The solves with
reuse meet Iterative tolerance (1e-10 of the right-hand side), and Newton's residual
tolerance decides convergence in both; so two runs differ by what that tolerance leaves of a
converged state, amplified by the tangent's conditioning: 100 times the prm's Residual
tolerance (1e-10), as in mpi_equals_serial.

Cost: about 6 s a run alone (MUMPS on OpenBLAS's two threads).
"""

import os
import re
import shutil
import sys

import ljcz_testing as t

TOLERANCE = 1e-8
TRAVEL = 5e-4


def run(checks, ljcz, root, directory, reuse):
    """The run with `reuse`: (history header, rows, factorisations, reused solves) or None."""
    settings = ("subsection Mesh\n set File = %s\nend\n"
                "subsection Stage 1\n set Target load factor = %g\nend\n"
                "subsection Linear solver\n set Factorisation reuse = %d\nend\n"
                % (os.path.join(root, "meshes", "ucs_cylinder_20mm.msh"), TRAVEL, reuse))
    prm, output = t.write_prm(os.path.join(root, "prm", "ucs.prm"), directory,
                              "reuse%d" % reuse, settings)
    if os.path.exists(output):
        shutil.rmtree(output)
    result = t.run(ljcz, prm, timeout=600)
    if not checks.check(result.returncode == 0, "reuse %d: exit %d %s"
                        % (reuse, result.returncode, result.stderr.strip()[-400:])):
        return None
    factorised = re.search(r"Sparse system: (\d+) factorisations", result.stdout)
    reused = re.search(r"Factorisation reuse: (\d+) solves by GMRES on earlier factors, (\d+) "
                       r"iterations", result.stdout)
    _, header, rows = t.read_outputs(output)
    n_factorised = int(factorised.group(1)) if factorised else -1
    n_reused = int(reused.group(1)) if reused else 0
    print("reuse %2d: %d rows, %d factorisations, %d solves on earlier factors%s"
          % (reuse, len(rows), n_factorised, n_reused,
             " (%s GMRES iterations)" % reused.group(2) if reused else ""))
    return header, rows, n_factorised, n_reused


def main():
    ljcz, root, directory = sys.argv[1:4]
    os.makedirs(directory, exist_ok=True)
    checks = t.Checks()
    every = run(checks, ljcz, root, directory, 0)
    if every is None:
        return checks.report()
    header, rows, factorised, reused = every
    checks.check(factorised > 0 and reused == 0,
                 "reuse 0: every solve on its own factorisation (%d, %d reused)" % (factorised, reused))
    reuse = 20
    other = run(checks, ljcz, root, directory, reuse)
    if other is None:
        return checks.report()
    other_header, other_rows, other_factorised, other_reused = other
    checks.check(other_reused > 0, "reuse %d: %d solves on earlier factors" % (reuse, other_reused))
    checks.check(1 < other_factorised < factorised,
                 "reuse %d: %d factorisations, fewer than %d and more than the first (the fallback "
                 "ran)" % (reuse, other_factorised, factorised))
    if checks.check(other_header == header and len(other_rows) == len(rows),
                    "reuse %d: the same columns and steps (%d rows against %d)"
                    % (reuse, len(other_rows), len(rows))):
        worst, where = t.largest_relative_difference(header, rows, other_rows)
        checks.check(worst <= TOLERANCE, "reuse %d: every column within %.0e of the factorising "
                     "run's (largest %.2e, %s)" % (reuse, TOLERANCE, worst, where))
    return checks.report()


if __name__ == "__main__":
    sys.exit(main())
