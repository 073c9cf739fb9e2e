#!/usr/bin/env python3
"""Arc-length through a snap-back against the analytic bar path (issue: path following).

Usage: scene_snapback.py <ljcz> <prm/mode_I_snapback.prm>

With nu = 0 the Mode-I block is a bar in uniform uniaxial stress: its equilibrium path
is u = T(delta) L / E + delta, F = T(delta) A. The test computes T with its own
implementation of the LJ normal law (lj-cohesive-law.md sections 2-3: rest window
c = -1/8, exact calibration), not the solver's, and checks that every computed
(u, F) lies on that path, that points past
the turning point (u decreasing) were computed, and that the run went down below 5 %
of the peak force. Three bars: the shipped one (L = 0.2 m, E = 1.5 GPa) and two harder
ones (L = 2 m; E = 0.5 GPa), whose snap-back is much more violent; and the shipped one
under indirect displacement control: the opening of the widest-open point, and a two-point
measure (a CMOD) straddling the interface, with both linear-solver strategies. The bar
fixes that measure too: points e above and below the interface measure
delta + 2 e T / E = u - (L - 2 e) F / (A E), to the same tolerance.

Tolerance: the issue asks for 0.5 % of the peak u and F. The bar is uniform, the DG bulk
is exact for it and Newton stops at 1e-8 of the force scale, so the points lie on the
path to about 1e-8; the nearest-point search resolves 1e-10. 1e-6 keeps a margin and
still catches any error of the path following itself.
"""

TOLERANCE = 1e-6

import math
import sys
import tempfile

import ljcz_testing as t

# --- the LJ normal law, independently -----------------------------------------------
def w(r):
    return 4. * (r ** -12 - r ** -6)


def antiderivative_w(r):
    return 4. * (r ** -5 / 5. - r ** -11 / 11.)


A_ROOT = (1. + math.sqrt(0.5)) / 2.   # roots of x^2 - x = -1/8
B_ROOT = (1. - math.sqrt(0.5)) / 2.
LOW, HIGH = A_ROOT ** (-1. / 6.), B_ROOT ** (-1. / 6.)
WIDTH = HIGH - LOW
R_E, R_D = 2. ** (1. / 6.), 5.


def g(x):
    return (w(HIGH + x) - w(LOW + x)) / WIDTH


def big_w(x):
    return (antiderivative_w(HIGH + x) - antiderivative_w(LOW + x)) / WIDTH


def maximise(function, lo, hi):
    """Golden-section search of a unimodal function."""
    ratio = (math.sqrt(5.) - 1.) / 2.
    for _ in range(200):
        a, b = hi - ratio * (hi - lo), lo + ratio * (hi - lo)
        if function(a) < function(b):
            lo = a
        else:
            hi = b
    return 0.5 * (lo + hi)


X_STAR = maximise(g, 0., 1.)
X_CUT = R_D - R_E


def traction(delta, sigma_t, energy):
    """T_n(delta) of the exact calibration: peak sigma_t, area G_I to the cut-off."""
    K = sigma_t / g(X_STAR)
    l = energy * g(X_STAR) / (sigma_t * (big_w(X_CUT) - big_w(0.)))
    return K * g(delta / l) if delta < X_CUT * l else 0., l


def path_distance(u, F, sigma_t, energy, length, modulus, area):
    """max(|du| / u_peak, |dF| / F_peak) to the nearest point of the analytic path."""
    _, l = traction(0., sigma_t, energy)
    delta_peak = X_STAR * l
    u_peak = sigma_t * length / modulus + delta_peak
    F_peak = sigma_t * area

    def distance(delta):
        T, _ = traction(delta, sigma_t, energy)
        return max(abs(u - (T * length / modulus + delta)) / u_peak, abs(F - T * area) / F_peak)

    end = X_CUT * l
    samples = 4000
    best = min(range(samples + 1), key=lambda i: distance(end * i / samples))
    lo, hi = end * max(best - 1, 0) / samples, end * min(best + 1, samples) / samples
    found = maximise(lambda d: -distance(d), lo, hi)
    return min(distance(found), distance(end * best / samples))


def two_point_settings(strategy, offset):
    """Control on the opening between (0.0375, 0.1 - offset) and (0.0375, 0.1 + offset),
    cell centres of the 4 x 8 mesh off its cell faces."""
    return ("subsection Linear solver\n set Strategy = %s\nend\n"
            "subsection Path following\n set Control = two-point\n"
            " subsection Two-point measure\n  set Name = cmod\n"
            "  set First point = 0.0375, %.17g\n  set Second point = 0.0375, %.17g\n end\nend"
            % (strategy, 0.1 - offset, 0.1 + offset))


def check_measure(checks, name, header, rows, offset, length, modulus, area):
    u, F, cmod = (header.index(column) for column in ("displacement", "force", "cmod"))
    scale = max(abs(row[cmod]) for row in rows)
    worst = max(abs(row[cmod] - (row[u] - (length - 2. * offset) * row[F] / (area * modulus)))
                for row in rows) / scale
    checks.check(worst <= TOLERANCE, "%s: cmod column against the bar, largest error %.2e of its "
                 "largest value (limit %.0e)" % (name, worst, TOLERANCE))


def check_bar(checks, ljcz, base, tmp, name, settings, length, modulus):
    sigma_t, energy, area = 1e6, 100., 0.1
    prm, output = t.write_prm(base, tmp, name, settings)
    result = t.run(ljcz, prm)
    checks.check(result.returncode == 0, "%s: exit code %d %s" % (name, result.returncode,
                                                                 result.stderr.strip()[-200:]))
    summary, header, rows = t.read_outputs(output)
    u_column, F_column = header.index("displacement"), header.index("force")
    points = [(row[u_column], row[F_column]) for row in rows[1:]]
    worst = max(path_distance(u, F, sigma_t, energy, length, modulus, area) for u, F in points)
    checks.check(worst <= TOLERANCE, "%s: %d points, largest distance to the analytic path %.2e (limit %.0e)"
                 % (name, len(points), worst, TOLERANCE))
    peak_index = max(range(len(points)), key=lambda i: points[i][1])
    receding = sum(1 for i in range(peak_index + 1, len(points)) if points[i][0] < points[i - 1][0])
    checks.check(receding > 0, "%s: %d points past the turning point (u decreasing)" % (name, receding))
    checks.check(points[-1][1] < 0.05 * points[peak_index][1] and "fell below" in summary["message"],
                 "%s: run down to %.3f of the peak force (%s)" % (name, points[-1][1] / points[peak_index][1],
                                                                  summary["message"]))
    return header, rows


def main():
    ljcz, base = sys.argv[1], sys.argv[2]
    checks = t.Checks()
    with tempfile.TemporaryDirectory(prefix="ljcz-snapback-") as tmp:
        check_bar(checks, ljcz, base, tmp, "L-0.2m-E-1.5GPa", "", 0.2, 1.5e9)
        check_bar(checks, ljcz, base, tmp, "L-2m-E-1.5GPa",
                  "subsection Geometry\n set Height = 2\n set Interface height = 1\nend", 2., 1.5e9)
        check_bar(checks, ljcz, base, tmp, "L-0.2m-E-0.5GPa",
                  "subsection Elastic material\n set Young's modulus = 0.5e9\nend", 0.2, 0.5e9)
        check_bar(checks, ljcz, base, tmp, "L-0.2m-opening-control",
                  "subsection Path following\n set Control = opening\nend", 0.2, 1.5e9)
        offset = 0.0125
        for strategy in ("condensed", "sparse direct"):
            name = "L-0.2m-two-point-control-" + strategy.replace(" ", "-")
            header, rows = check_bar(checks, ljcz, base, tmp, name, two_point_settings(strategy, offset),
                                     0.2, 1.5e9)
            check_measure(checks, name, header, rows, offset, 0.2, 1.5e9, 0.1)
    return checks.report()


if __name__ == "__main__":
    sys.exit(main())
