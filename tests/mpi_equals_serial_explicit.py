#!/usr/bin/env python3
"""The explicit solver on two MPI ranks gives the history of one (issue 14).

Usage: mpi_equals_serial_explicit.py <ljcz> <prm/mode_I.prm>

Undamped Mode-I tension at 5 cm/s to just past the peak (2270 time steps). The time step,
the velocity ramp and every reduction are made partition independent (the frequency
estimates rounded to six digits, the sums in extended precision); what is left is the
round-off of the bulk matrix-vector product and of the ghost additions, whose summation
order follows the partition. Every history column (wall time aside) agrees within 1e-12 of
its largest value, but the elastic energy 0.5 u.Ku: the round-off of each entry of Ku is
eps |K||u|, and |u|.|K||u| / u.Ku, the condition of that sum, is about 10 on this block,
hence 1e-11 for that column. The rows are those of the same time steps.

Local (CDEM) damping is left out on purpose: its force -alpha |f| sign(v) jumps where a
velocity changes sign, which turns a round-off difference into one of order alpha |f|.
"""

import sys
import tempfile

import ljcz_testing as t

TOLERANCE = 1e-12
ELASTIC_ENERGY_TOLERANCE = 1e-11
SETTINGS = ("subsection Solver\n set Type = explicit\n subsection Explicit\n"
            "  set Loading velocity = 5e-2\n  set Damping = none\n  set History interval = 100\n"
            " end\nend\nsubsection Path following\n set Stop force fraction = 0.9\nend\n")


def main():
    ljcz, base = sys.argv[1], sys.argv[2]
    checks = t.Checks()
    results = {}
    with tempfile.TemporaryDirectory(prefix="ljcz-mpi-explicit-") as tmp:
        for ranks in (1, 2):
            name = "explicit-np%d" % ranks
            prm, output = t.write_prm(base, tmp, name, SETTINGS)
            result = t.run(ljcz, prm, ranks)
            checks.check(result.returncode == 0, "%s: exit code %d %s" % (name, result.returncode,
                                                                        result.stderr.strip()[-300:]))
            results[ranks] = t.read_outputs(output)
            checks.check(results[ranks][0]["mpi_ranks"] == ranks, "%s ran on %d ranks" % (name, ranks))
    (serial, header, a), (parallel, _, b) = results[1], results[2]
    checks.check(serial["time_step"] == parallel["time_step"],
                 "the same time step %.6e s" % serial["time_step"])
    if checks.check(len(a) == len(b) and all(x[0] == y[0] for x, y in zip(a, b)),
                    "the same rows: %d and %d" % (len(a), len(b))):
        for column, name in enumerate(header):
            if name == "wall_seconds":
                continue
            scale = max(abs(row[column]) for row in a) or 1.
            difference = max(abs(x[column] - y[column]) for x, y in zip(a, b)) / scale
            limit = ELASTIC_ENERGY_TOLERANCE if name == "energy_elastic" else TOLERANCE
            checks.check(difference <= limit, "np 2 vs 1, %s: %.2e (limit %.0e)" % (name, difference, limit))
    return checks.report()


if __name__ == "__main__":
    sys.exit(main())
