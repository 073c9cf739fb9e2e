#!/usr/bin/env python3
"""Two MPI ranks give the results of one (solver.md, "Linear algebra and parallelism").

Usage: mpi_equals_serial.py <ljcz> <prm/mode_I.prm>

The Mode-I scene on 1 and 2 ranks, with the condensed and the sparse direct strategy:
every history column (wall time aside) agrees within 1e-8 of its largest value, the
Newton tolerance; the step sequence and iteration counts are identical. The condensed
and sparse strategies agree with each other to the same tolerance.
"""

import sys
import tempfile

import ljcz_testing as t

TOLERANCE = 1e-8


def compare(checks, label, first, second):
    (_, header, a), (_, _, b) = first, second
    if not checks.check(len(a) == len(b), "%s: %d and %d rows" % (label, len(a), len(b))):
        return
    worst, where = 0., ""
    for column, name in enumerate(header):
        if name == "wall_seconds":
            continue
        scale = max(abs(row[column]) for row in a) or 1.
        difference = max(abs(x[column] - y[column]) for x, y in zip(a, b)) / scale
        if difference > worst:
            worst, where = difference, name
    checks.check(worst <= TOLERANCE, "%s: largest relative difference %.2e (%s)" % (label, worst, where))


def main():
    ljcz, base = sys.argv[1], sys.argv[2]
    checks = t.Checks()
    results = {}
    with tempfile.TemporaryDirectory(prefix="ljcz-mpi-") as tmp:
        for strategy in ("condensed", "sparse direct"):
            for ranks in (1, 2):
                name = "%s-np%d" % (strategy.replace(" ", "-"), ranks)
                prm, output = t.write_prm(base, tmp, name,
                                          "subsection Linear solver\n  set Strategy = %s\nend" % strategy)
                result = t.run(ljcz, prm, ranks)
                checks.check(result.returncode == 0, "%s exit code %d %s" % (name, result.returncode,
                                                                           result.stderr.strip()[-300:]))
                results[name] = t.read_outputs(output)
                checks.check(results[name][0]["mpi_ranks"] == ranks, "%s ran on %d ranks" % (name, ranks))
        compare(checks, "condensed, np 2 vs 1", results["condensed-np1"], results["condensed-np2"])
        compare(checks, "sparse, np 2 vs 1", results["sparse-direct-np1"], results["sparse-direct-np2"])
        compare(checks, "condensed vs sparse", results["condensed-np1"], results["sparse-direct-np1"])
    return checks.report()


if __name__ == "__main__":
    sys.exit(main())
