#!/usr/bin/env python3
"""A specimen its supports leave free to move: the run ends, and says why.

Usage: free_specimen.py <ljcz> <repository root>

prm/mode_I_mesh.prm (the Mode-I block of meshes/mode_I_block.msh) with both grips on
rollers (Components = y), so nothing holds the block in x, under Strategy = sparse direct.
The tangent is singular up to round-off from the first step; MUMPS pivots through it for a
while and then reports it singular (INFOG(1) = -10; at step 35 when this was written).
Expected: the run stops by itself, exit 2 (stopped early: not 1, which is bad input or an
error), with finite numbers in history.csv and summary.json's message saying why, well
inside the timeout. When this was written, the singular factorisation first ended the run
with an error (exit 1); once it failed only the Newton iteration, the energy check halved
the step below round-off without end (increments of 0 m); now the step fails at Path
following/Minimum increment and the cutbacks end the run (2.5 s, 120 steps).
"""

import os
import sys
import tempfile

import ljcz_testing as t

ROLLERS = """subsection Mesh
  set File = %s
end
subsection Boundary condition 1
  set Components = y
  set Value      = 0, 0
end
subsection Boundary condition 2
  set Components = y
  set Value      = 0, 1
end
subsection Linear solver
  set Strategy = sparse direct
end
"""


def main():
    ljcz, root = sys.argv[1:]
    checks = t.Checks()
    with tempfile.TemporaryDirectory() as tmp:
        prm, output = t.write_prm(os.path.join(root, "prm", "mode_I_mesh.prm"), tmp, "rollers",
                                  ROLLERS % os.path.join(root, "meshes", "mode_I_block.msh"))
        result = t.run(ljcz, prm, timeout=120)
        checks.check(result.returncode == 2, "stopped early, exit %d %s"
                     % (result.returncode, result.stderr.strip()[-300:]))
        if os.path.exists(os.path.join(output, "summary.json")):
            summary, header, rows = t.read_outputs(output)
            checks.check(t.all_finite(rows), "finite history (%d rows)" % len(rows))
            checks.check(not summary["converged"] and bool(summary["message"]),
                         "summary.json says why: %s" % summary["message"][:160])
        else:
            checks.check(False, "summary.json written")
    return checks.report()


if __name__ == "__main__":
    sys.exit(main())
