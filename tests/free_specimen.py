#!/usr/bin/env python3
"""A specimen its supports leave free to move: the run ends by itself, and either says why
or has the supported specimen's answer.

Usage: free_specimen.py <ljcz> <repository root>

prm/mode_I_mesh.prm (the Mode-I block of meshes/mode_I_block.msh) with both grips on
rollers (Components = y), so nothing holds the block in x, under Strategy = sparse direct.
The tangent is singular from the first step: a translation in x, which the load does not
excite. MUMPS pivots through it; at some step it may report the matrix singular
(INFOG(1) = -10), or it may carry the run to its end. Which of the two happens is decided
by round-off: with the laws of 384fea5 a step that MUMPS refused failed at Path
following/Minimum increment and the cutbacks stopped the run (120 steps); after the 2D
laws dropped two divisions (the same tractions and tangents to their last bits) the run
goes to its end.

Expected, well inside the timeout, never exit 1 (bad input or an error), with finite
numbers in history.csv:
- exit 2 (stopped early) with summary.json's message saying why; or
- exit 0 with the answer of the supported block: peak traction within 0.2 % of the tensile
  strength and cohesive dissipation within 0.5 % of G_I x area (the limits of
  scene_mesh.py for the same block), references computed here from the prm's inputs and the
  interface's length in the .msh. A solve that the translation corrupted would miss them.

Before, the singular factorisation ended the run with an error (exit 1); once it failed
only the Newton iteration, the energy check halved the step below round-off without end
(increments of 0 m).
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
    mesh = os.path.join(root, "meshes", "mode_I_block.msh")
    with tempfile.TemporaryDirectory() as tmp:
        prm, output = t.write_prm(os.path.join(root, "prm", "mode_I_mesh.prm"), tmp, "rollers",
                                  ROLLERS % mesh)
        result = t.run(ljcz, prm, timeout=120)
        checks.check(result.returncode in (0, 2), "ends by itself, exit %d (0 or 2) %s"
                     % (result.returncode, result.stderr.strip()[-300:]))
        if not os.path.exists(os.path.join(output, "summary.json")):
            checks.check(False, "summary.json written")
            return checks.report()
        summary, header, rows = t.read_outputs(output)
        checks.check(t.all_finite(rows), "finite history (%d rows)" % len(rows))
        if result.returncode == 2:
            checks.check(not summary["converged"] and bool(summary["message"]),
                         "stopped early, summary.json says why: %s" % summary["message"][:160])
        elif result.returncode == 0:
            inputs = t.Inputs(ljcz, prm)
            law = t.LawInputs(inputs)
            xs = [x for x, _, _ in t.gmsh_group_nodes(mesh, "interface")]
            area = (max(xs) - min(xs)) * inputs.number("Mesh/Thickness")
            peak = max(abs(f) for f in t.column(header, rows, "force")) / area
            error = peak / law.sigma_t - 1.
            checks.check(abs(error) <= 2e-3, "went to its end: peak traction %.6g Pa vs sigma_t "
                         "%.6g Pa: %.2e (limit 2e-3)" % (peak, law.sigma_t, error))
            dissipated = t.column(header, rows, "dissipation_cohesive")[-1]
            error = dissipated / (law.G_I * area) - 1.
            checks.check(abs(error) <= 5e-3, "went to its end: dissipation %.6g J vs G_I x area "
                         "%.6g J: %.2e (limit 5e-3)" % (dissipated, law.G_I * area, error))
    return checks.report()


if __name__ == "__main__":
    sys.exit(main())
