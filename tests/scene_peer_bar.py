#!/usr/bin/env python3
"""The peer code's bar (benchmarks.md section 1) against its exact path; condensed = sparse.

Usage: scene_peer_bar.py <ljcz> <prm/peer_bar_bilinear.prm>

16 x 32 cells, bilinear law, 120 steps to u = 1.2. The bar (nu = 0, rollers) is in uniform
uniaxial stress, so sigma(u) is exact: u = H sigma / E + delta, sigma = T(delta), i.e.
    sigma = u / (H/E + 1/k0)                                   before the peak,
    sigma = s (dc - u) / ((dc - d0) - s H / E), at least 0      after it.
Checks: max |sigma - exact| < 1e-8 (the issue's bound; Newton stops at 1e-10 of the
force scale, so about 1e-10 is expected), cohesive dissipation 0.5 to 1e-9, exactly 120
steps; and the condensed and the sparse direct strategy agree to 1e-10 relative on
every history column (wall time aside).
"""

import sys
import tempfile

import ljcz_testing as t

H, E, K0, STRENGTH, DC = 2., 6., 100., 1., 1.
D0 = STRENGTH / K0


def exact(u):
    if u <= STRENGTH * (H / E + 1. / K0):
        return u / (H / E + 1. / K0)
    return max(STRENGTH * (DC - u) / ((DC - D0) - STRENGTH * H / E), 0.)


def main():
    ljcz, base = sys.argv[1], sys.argv[2]
    checks = t.Checks()
    outputs = {}
    with tempfile.TemporaryDirectory(prefix="ljcz-peer-") as tmp:
        for strategy in ("condensed", "sparse direct"):
            prm, output = t.write_prm(base, tmp, strategy.replace(" ", "-"),
                                      "subsection Linear solver\n set Strategy = %s\nend" % strategy)
            result = t.run(ljcz, prm)
            checks.check(result.returncode == 0, "%s: exit code %d %s" % (strategy, result.returncode,
                                                                          result.stderr.strip()))
            outputs[strategy] = t.read_outputs(output)

    summary, header, rows = outputs["condensed"]
    u, force = header.index("displacement"), header.index("force")
    worst = max(abs(row[force] / 1. - exact(row[u])) for row in rows)   # area W x thickness = 1
    checks.check(worst < 1e-8, "max |sigma - exact| = %.2e (limit 1e-8)" % worst)
    checks.check(abs(summary["dissipation_cohesive"] - 0.5) <= 1e-9 * 0.5,
                 "dissipation %.12g (exact 0.5)" % summary["dissipation_cohesive"])
    checks.check(summary["steps"] == 120, "%d steps (120)" % summary["steps"])

    _, _, sparse_rows = outputs["sparse direct"]
    checks.check(len(sparse_rows) == len(rows), "same number of steps for both strategies")
    worst, where = t.largest_relative_difference(header, rows, sparse_rows)
    checks.check(worst <= 1e-10, "condensed vs sparse: largest relative difference %.2e (%s), limit 1e-10"
                 % (worst, where))
    return checks.report()


if __name__ == "__main__":
    sys.exit(main())
