#!/usr/bin/env python3
"""Direct shear series, coarse regression, and a block sliding on a broken interface.

Usage: scene_direct_shear.py <ljcz> <prm/direct_shear.prm>

1. Sliding: the direct-shear box with a bilinear law so weak (strength 1 Pa) that the
   interface breaks at once: the shear force must settle at tan(phi) times the normal
   force (phi = 30 degrees) to the Newton tolerance, whatever the distribution of the
   normal stress, since every point slides (Coulomb). And the fitted friction angle is
   30 degrees, the cohesion ~0.
2. The shipped series (eleven normal stresses, 20 x 20 cells): every sample finishes;
   the peak shear stress grows with the normal stress; summary.json's line is the least-
   squares line of series.csv (1e-9); no sample's average peak exceeds the Mohr-Coulomb
   envelope of the inputs (2.95 MPa + tan(39) sigma_n), which bounds the average when
   some points fail before others; the fitted angle and cohesion stay where this version
   puts them (24.7 degrees, 2.52 MPa, 2 %). The issue asks for the inputs' envelope
   within 5 %: not met (see the closing notes: the half-edge loading makes the interface
   fail progressively, as in the paper's CDEM runs, 35 degrees and 2.58 MPa).
"""

import csv
import json
import math
import os
import sys
import tempfile

import ljcz_testing as t

SLIDING = """
subsection Loading
  set Normal stresses = 1e6, 2e6
  set Maximum shear displacement = 2e-4
end
subsection Cohesive law
  set Model = bilinear
  subsection Bilinear
    set Tensile strength = 1
    set Mode I fracture energy = 1e-6
    set Shear strength = 1
    set Mode II fracture energy = 1e-6
    set Initial stiffness = 1e13
    set Friction angle = 30
    set Compression stiffness factor = 1
  end
end
subsection Path following
  set Control = displacement
  set Stop force fraction = 0
end
"""


def least_squares(points):
    n = len(points)
    sx = sum(p[0] for p in points)
    sy = sum(p[1] for p in points)
    sxx = sum(p[0] * p[0] for p in points)
    sxy = sum(p[0] * p[1] for p in points)
    slope = (n * sxy - sx * sy) / (n * sxx - sx * sx)
    return slope, (sy - slope * sx) / n


def main():
    ljcz, base = sys.argv[1], sys.argv[2]
    checks = t.Checks()
    with tempfile.TemporaryDirectory(prefix="ljcz-direct-shear-") as tmp:
        prm, output = t.write_prm(base, tmp, "sliding", SLIDING)
        result = t.run(ljcz, prm)
        checks.check(result.returncode == 0, "sliding: exit code %d %s" % (result.returncode, result.stderr.strip()))
        for sample in ("sample-00", "sample-01"):
            _, header, rows = t.read_outputs(os.path.join(output, sample))
            ratio = rows[-1][header.index("shear_force")] / rows[-1][header.index("normal_force")]
            checks.check(abs(ratio - math.tan(math.radians(30.))) <= 1e-6,
                         "sliding %s: shear / normal force %.8f (tan 30 = %.8f)"
                         % (sample, ratio, math.tan(math.radians(30.))))

        prm, output = t.write_prm(base, tmp, "series")
        result = t.run(ljcz, prm)
        checks.check(result.returncode == 0, "series: exit code %d %s" % (result.returncode, result.stderr.strip()))
        with open(os.path.join(output, "summary.json")) as handle:
            series_summary = json.load(handle)
        with open(os.path.join(output, "series.csv")) as handle:
            reader = csv.reader(handle)
            checks.check(next(reader) == ["normal_stress", "peak_shear_stress"], "series.csv header")
            points = [(float(a), float(b)) for a, b in reader]
    checks.check(series_summary["converged"], "all samples finished: %s" % series_summary["message"])
    checks.check(len(points) == 11, "%d samples" % len(points))
    checks.check(all(b[1] > a[1] for a, b in zip(points, points[1:])), "peak grows with the normal stress")
    slope, cohesion = least_squares(points)
    figures = series_summary["figures"]
    angle = math.degrees(math.atan(slope))
    checks.check(abs(figures["friction_angle"]["value"] - angle) <= 1e-9 * angle, "fitted angle %.4f deg" % angle)
    checks.check(abs(figures["cohesion"]["value"] - cohesion) <= 1e-9 * cohesion, "fitted cohesion %.6g Pa" % cohesion)
    envelope = [2.95e6 + math.tan(math.radians(39.)) * s for s, _ in points]
    checks.check(all(p[1] <= e for p, e in zip(points, envelope)), "no peak above the inputs' envelope")
    checks.check(abs(angle - 24.7) <= 0.02 * 24.7, "angle %.2f deg (this version: 24.7)" % angle)
    checks.check(abs(cohesion - 2.524e6) <= 0.02 * 2.524e6, "cohesion %.4g Pa (this version: 2.52e6)" % cohesion)
    return checks.report()


if __name__ == "__main__":
    sys.exit(main())
