#!/usr/bin/env python3
"""A 3D series is written compressed, at least 3 times smaller than uncompressed, same values.

Usage: field_compression.py <ljcz> <prm/mode_I.prm>

Runs a small 3D Mode-I block twice, with Field output/Compression at its default and =
none (ljcz's interface files in ASCII, deal.II's solution files as plain base64: deal.II
9.4 writes no ASCII VTU). Checks: both series have the same frames; every piece parses;
the default series is at least 3 times smaller; its arrays hold the same values (the
solution's Float32 exactly, the interface's to the 10 digits of the ASCII files).
"""

import os
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import ljcz_testing as lt  # noqa: E402
import vtk_files  # noqa: E402

BLOCK_3D = """
set Dimension = 3
subsection Geometry
  set Thickness               = 0.05
  set Cells along width       = 4
  set Cells along height      = 8
  set Cells along thickness   = 2
end
"""
ASCII_DIGITS = 1e-9  # setprecision(10) of the ASCII interface files


def read_series(output):
    """{name: (frames, [[pieces] per frame])} for solution and interface."""
    series = {}
    for name in ("solution", "interface"):
        frames = vtk_files.read_pvd(os.path.join(output, name + ".pvd"))
        series[name] = (frames, [vtk_files.read_frame(os.path.join(output, f)) for _, f in frames])
    return series


def largest_difference(first, second, relative):
    """Over every array of every piece: the largest difference, relative to the array's
    largest magnitude when `relative`."""
    worst = 0.
    for frame_a, frame_b in zip(first, second):
        for a, b in zip(frame_a, frame_b):
            for key, values in a.arrays.items():
                other = b.arrays[key]
                if len(values) != len(other):
                    return float("inf")
                scale = (max((abs(v) for v in values), default=0.) or 1.) if relative else 1.
                worst = max(worst, max((abs(x - y) for x, y in zip(values, other)), default=0.)
                            / scale)
    return worst


def main(ljcz, base_prm):
    checks = lt.Checks()
    with tempfile.TemporaryDirectory() as directory:
        outputs = {}
        for label, setting in (("default", ""),
                               ("none", "subsection Field output\n set Compression = none\nend\n")):
            prm, outputs[label] = lt.write_prm(base_prm, directory, "mode_I_3d_" + label,
                                               BLOCK_3D + setting)
            result = lt.run(ljcz, prm)
            checks.check(result.returncode == 0,
                         "3D run, compression %s, finishes (%s)" % (label, result.stderr[-300:]))
        if checks.failures:
            return checks.report()

        compressed, plain = read_series(outputs["default"]), read_series(outputs["none"])
        for name in ("solution", "interface"):
            frames, pieces = compressed[name]
            checks.check(frames == plain[name][0] and len(frames) > 1,
                         "%s: the same %d frames either way" % (name, len(frames)))
            checks.check(all(p.consistent() and p.finite()
                             for series in (pieces, plain[name][1]) for frame in series
                             for p in frame),
                         "%s: every piece parses, sizes consistent, values finite" % name)
        solution = largest_difference(compressed["solution"][1], plain["solution"][1], False)
        checks.check(solution == 0., "solution: the same Float32 values (largest difference %g)"
                     % solution)
        interface = largest_difference(compressed["interface"][1], plain["interface"][1], True)
        checks.check(interface <= ASCII_DIGITS,
                     "interface: the same values to the ASCII digits (worst relative %.1e)"
                     % interface)

        small, large = (vtk_files.series_bytes(outputs[label]) for label in ("default", "none"))
        checks.check(3 * small <= large, "compressed series %d bytes, uncompressed %d: %.2f times"
                     " smaller (>= 3)" % (small, large, large / small))
    return checks.report()


if __name__ == "__main__":
    if len(sys.argv) != 3:
        print(__doc__)
        sys.exit(1)
    sys.exit(main(sys.argv[1], sys.argv[2]))
