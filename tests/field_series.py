#!/usr/bin/env python3
"""The default Mode-I run writes a time series for ParaView, and its frames hold the run.

Usage: field_series.py <ljcz> <prm/mode_I.prm>

Checks, on prm/mode_I.prm as shipped (Output interval = automatic):
- solution.pvd and interface.pvd list more than 10 frames, numbered 0, 1, ... in order,
  at increasing times that are times of history.csv's steps, the peak's and the last
  step's among them;
- every piece parses and its arrays have the sizes its points and cells need;
- each frame is its step: the interface tractions integrate to the step's force (the
  upper half's equilibrium, to Newton's tolerance summed over the dofs; face averages of
  the two Lobatto points are the face integrals), the broken area is the crack ratio, and
  the grips are apart by the step's elongation (Float32 storage).
"""

import math
import os
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import ljcz_testing as lt  # noqa: E402
import vtk_files  # noqa: E402

RESIDUAL_TOLERANCE = 1e-8  # Nonlinear solver/Residual tolerance, the default
FLOAT32_TOLERANCE = 1e-6   # a few ulps of a Float32 (2^-23 = 1.2e-7)
HEIGHT = 0.2               # prm/mode_I.prm: Geometry/Height, the grips at y = 0 and y = HEIGHT


def frame_rows(frames, rows, header):
    """The history row of each frame, by time (the .pvd has 12 digits)."""
    times = [row[header.index("time")] for row in rows]
    matched = []
    for time, _ in frames:
        best = min(range(len(rows)), key=lambda i: abs(times[i] - time))
        matched.append(best if abs(times[best] - time) <= 1e-11 * max(abs(time), 1.) else None)
    return matched


def interface_totals(pieces):
    """Integral of the normal traction, broken and total length over the cohesive faces."""
    force = broken = length = 0.
    for piece in pieces:
        points = piece.arrays[("Points", "Points")]
        traction = piece.arrays[("CellData", "normal_traction")]
        flags = piece.arrays[("CellData", "broken")]
        for cell in range(piece.n_cells):
            face = math.dist(points[6 * cell:6 * cell + 3], points[6 * cell + 3:6 * cell + 6])
            force += traction[cell] * face
            broken += flags[cell] * face
            length += face
    return force, broken, length


def grip_separation(pieces):
    """Top minus bottom y-displacement, as a range over the grip points."""
    top, bottom = [], []
    for piece in pieces:
        points = piece.arrays[("Points", "Points")]
        displacement = piece.arrays[("PointData", "displacement")]
        n = piece.components[("PointData", "displacement")]
        for i in range(piece.n_points):
            y = points[3 * i + 1]
            if abs(y - HEIGHT) < FLOAT32_TOLERANCE * HEIGHT:
                top.append(displacement[n * i + 1])
            elif abs(y) < FLOAT32_TOLERANCE * HEIGHT:
                bottom.append(displacement[n * i + 1])
    return min(top) - max(bottom), max(top) - min(bottom)


def main(ljcz, base_prm):
    checks = lt.Checks()
    with tempfile.TemporaryDirectory() as directory:
        prm, output = lt.write_prm(base_prm, directory, "mode_I")
        result = lt.run(ljcz, prm)
        if not checks.check(result.returncode == 0, "the run finishes (%s)" % result.stderr[-300:]):
            return checks.report()
        summary, header, rows = lt.read_outputs(output)
        force_column = header.index("force")
        peak_row = max(range(len(rows)), key=lambda i: abs(rows[i][force_column]))

        for name in ("solution", "interface"):
            frames = vtk_files.read_pvd(os.path.join(output, name + ".pvd"))
            checks.check(len(frames) > 10, "%s.pvd lists %d frames (> 10)" % (name, len(frames)))
            checks.check([file for _, file in frames] ==
                         ["%s-%04d.pvtu" % (name, i) for i in range(len(frames))],
                         "%s.pvd names its frames 0, 1, ... in order" % name)
            times = [time for time, _ in frames]
            checks.check(all(a < b for a, b in zip(times, times[1:])),
                         "%s.pvd: the times increase" % name)
            matched = frame_rows(frames, rows, header)
            checks.check(None not in matched, "%s: every frame is at a step's time" % name)
            checks.check(peak_row in matched, "%s: the peak (step %d) has a frame" % (name, peak_row))
            checks.check(matched[-1] == len(rows) - 1, "%s: the last frame is the last step" % name)
            pieces = [vtk_files.read_frame(os.path.join(output, file)) for _, file in frames]
            checks.check(all(p.consistent() and p.finite() for frame in pieces for p in frame),
                         "%s: every piece parses, sizes consistent, values finite" % name)
            if None in matched:
                continue

            worst_force = worst_crack = worst_grip = 0.
            for frame, row in zip(pieces, matched):
                step = rows[row]
                if name == "interface":
                    force, broken, length = interface_totals(frame)
                    worst_force = max(worst_force, abs(force - step[force_column]))
                    worst_crack = max(worst_crack,
                                      abs(broken / length - step[header.index("crack_ratio")]))
                else:
                    elongation = step[header.index("displacement")]
                    low, high = grip_separation(frame)
                    worst_grip = max(worst_grip, abs(low - elongation) / elongation,
                                     abs(high - elongation) / elongation)
            if name == "interface":
                peak = abs(rows[peak_row][force_column])
                allowed = math.sqrt(summary["n_dofs"]) * RESIDUAL_TOLERANCE * peak
                checks.check(worst_force <= allowed,
                             "interface: tractions integrate to the step's force (worst %.2e N, "
                             "allowed %.2e N)" % (worst_force, allowed))
                checks.check(worst_crack <= 1e-12,
                             "interface: broken area / area = crack ratio (worst %.1e)" % worst_crack)
            else:
                checks.check(worst_grip <= FLOAT32_TOLERANCE,
                             "solution: the grips are apart by the elongation (worst relative "
                             "%.1e)" % worst_grip)
    return checks.report()


if __name__ == "__main__":
    if len(sys.argv) != 3:
        print(__doc__)
        sys.exit(1)
    sys.exit(main(sys.argv[1], sys.argv[2]))
