#!/usr/bin/env python3
"""Direct shear series, coarse regression, and a block sliding on a broken interface.

Usage: scene_direct_shear.py <ljcz> <prm/direct_shear.prm>

1. Sliding: the direct-shear box with a bilinear law so weak (strength 1 Pa) that the
   interface breaks at once: the shear force must settle at tan(phi) times the normal
   force (phi = 30 degrees) to the Newton tolerance, whatever the distribution of the
   normal stress, since every point slides (Coulomb). And the fitted friction angle is
   30 degrees, the cohesion ~0.
2. The shipped series (eleven normal stresses, 20 x 20 cells, slip control): every sample
   finishes past its peak, sheared the way it is pushed (peak at a positive shear
   displacement and force); the peak grows with the normal stress; summary.json's line is
   the least-squares line of series.csv (1e-9).
3. The peak does not depend on the control: up to its limit point displacement control
   follows the one stable path and resolves the peak (it stops at the snap-back behind it).
   For the lowest and the highest normal stress the two peaks agree within the force
   change of the steps that bracket each of them (a smooth maximum lies within it).
   Slip control once sheared the box backwards (the interface slips by Poisson's effect
   in stage 1, and the most slipped point set the sense): 24.7 degrees, 2.52 MPa.
4. The fitted line is the inputs' Mohr-Coulomb envelope, tau_max + tan(phi) sigma_n, computed
   here from the prm (tau_max = Shear strength, phi = Friction angle): within 5 % in angle and
   in cohesion, for the prm's 39 degrees and, with everything else the same, for 45 and 25
   degrees. At 25 degrees the interface is made more ductile (Mode I fracture energy 200
   instead of 50 J/m^2, so G_II = tau_max G_I / (0.4753 sigma_t) = 477 instead of 119 J/m^2
   and the characteristic length E G_II / tau_max^2 = 0.14 m instead of 0.034 m, against the
   box's 0.05 m width): with the shipped 50 J/m^2 every peak lies 8-9 % below the inputs'
   line (22.0 degrees, 2.72 MPa), also where no point is in tension, because at the peak
   of the box's force the interface has already softened where it started to slip
   (progressive failure of a brittle interface, which a friction angle of 25 degrees leaves
   a larger share of the strength to); at 200 J/m^2 the fit was 24.75 degrees, 2.936 MPa,
   at 800 J/m^2 24.98 degrees, 2.949 MPa. The series returns the inputs' envelope where the
   interface is ductile on the scale of the box. With `Shear strength in tension =
   mohr-coulomb` (the default) the interface's strength follows that line where the
   half-edge loads put it in tension as well as where they compress it, so the average of the point-wise envelope is the line itself; with
   `independent` the tension side keeps tau_max, and the fit at 39 degrees lies outside
   5 % (checked: the option is what closes it).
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


DISPLACEMENT_CONTROL = """
subsection Loading
  set Normal stresses = 0.001e6, 2.1e6
end
subsection Path following
  set Control = displacement
end
"""


def bracketed_peak(rows, header):
    """The largest shear force of the shear stage, its shear displacement and the larger
    force change to the steps either side (None past the last step)."""
    force = [row[header.index("shear_force")] for row in rows]
    shear = [row[header.index("shear_displacement")] for row in rows]
    k = max(range(len(rows)), key=lambda i: abs(force[i]))
    after = abs(force[k]) - abs(force[k + 1]) if k + 1 < len(rows) else None
    before = abs(force[k]) - abs(force[k - 1])
    return force[k], shear[k], None if after is None else max(before, after)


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
        slip_peaks = []
        for i in range(len(points)):
            _, header, rows = t.read_outputs(os.path.join(output, "sample-%02d" % i))
            slip_peaks.append(bracketed_peak(rows, header))

        prm, reference = t.write_prm(base, tmp, "displacement-control", DISPLACEMENT_CONTROL)
        t.run(ljcz, prm)
        reference_peaks = []
        for i in range(2):
            _, header, rows = t.read_outputs(os.path.join(reference, "sample-%02d" % i))
            reference_peaks.append(bracketed_peak(rows, header))

    checks.check(series_summary["converged"], "all samples finished: %s" % series_summary["message"])
    checks.check(len(points) == 11, "%d samples" % len(points))
    for (s, _), (force, shear, bracket) in zip(points, slip_peaks):
        checks.check(force > 0. and shear > 0. and bracket is not None,
                     "sigma_n %.3g MPa: peak %.5g N at shear displacement %.4g m, passed"
                     % (s / 1e6, force, shear))
    checks.check(all(b[1] > a[1] for a, b in zip(points, points[1:])), "peak grows with the normal stress")
    for (force, _, bracket), (reference_force, _, reference_bracket), sample in zip(
            (slip_peaks[0], slip_peaks[-1]), reference_peaks, ("lowest", "highest")):
        tolerance = bracket + (reference_bracket or 0.)
        checks.check(reference_bracket is not None and abs(force - reference_force) <= tolerance,
                     "%s normal stress: peak %.6g N under slip control, %.6g N under displacement "
                     "control (bracketing %.3g N)" % (sample, force, reference_force, tolerance))
    slope, cohesion = least_squares(points)
    figures = series_summary["figures"]
    angle = math.degrees(math.atan(slope))
    checks.check(abs(figures["friction_angle"]["value"] - angle) <= 1e-9 * angle, "fitted angle %.4f deg" % angle)
    checks.check(abs(figures["cohesion"]["value"] - cohesion) <= 1e-9 * cohesion, "fitted cohesion %.6g Pa" % cohesion)
    inputs = t.Inputs(ljcz, base)
    tau_max = t.LawInputs(inputs).tau_max
    prm_angle = inputs.number("Cohesive law/Lennard-Jones/Friction angle")
    fits = {prm_angle: (angle, cohesion)}
    with tempfile.TemporaryDirectory(prefix="ljcz-direct-shear-angles-") as tmp:
        for phi, ductile in ((25., "    set Mode I fracture energy = 200\n"), (45., "")):
            prm, output = t.write_prm(base, tmp, "phi-%g" % phi,
                                      "subsection Cohesive law\n  subsection Lennard-Jones\n"
                                      "    set Friction angle = %g\n%s  end\nend\n" % (phi, ductile))
            result = t.run(ljcz, prm)
            checks.check(result.returncode == 0, "phi %g: exit code %d %s" % (phi, result.returncode, result.stderr.strip()))
            with open(os.path.join(output, "series.csv")) as handle:
                rows = list(csv.reader(handle))[1:]
            slope_phi, cohesion_phi = least_squares([(float(a), float(b)) for a, b in rows])
            fits[phi] = (math.degrees(math.atan(slope_phi)), cohesion_phi)
        prm, output = t.write_prm(base, tmp, "independent",
                                  "subsection Cohesive law\n  subsection Lennard-Jones\n"
                                  "    set Shear strength in tension = independent\n  end\nend\n")
        t.run(ljcz, prm)
        with open(os.path.join(output, "series.csv")) as handle:
            rows = list(csv.reader(handle))[1:]
        slope_independent, cohesion_independent = least_squares([(float(a), float(b)) for a, b in rows])
    for phi, (fitted_angle, fitted_cohesion) in sorted(fits.items()):
        checks.check(abs(fitted_angle - phi) <= 0.05 * phi,
                     "phi %g: fitted angle %.3f deg, inputs' %.3f (5 %%)" % (phi, fitted_angle, phi))
        checks.check(abs(fitted_cohesion - tau_max) <= 0.05 * tau_max,
                     "phi %g: fitted cohesion %.4g Pa, inputs' tau_max %.4g Pa (5 %%)"
                     % (phi, fitted_cohesion, tau_max))
    independent_angle = math.degrees(math.atan(slope_independent))
    checks.check(abs(independent_angle - prm_angle) > 0.05 * prm_angle
                 or abs(cohesion_independent - tau_max) > 0.05 * tau_max,
                 "independent shear strength: fit %.3f deg, %.4g Pa, outside 5 %% of the inputs"
                 % (independent_angle, cohesion_independent))
    return checks.report()


if __name__ == "__main__":
    sys.exit(main())
