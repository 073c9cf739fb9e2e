#!/usr/bin/env python3
"""Stability battery on stiff and extreme inputs (issue: arc-length and numerical stability).

Usage: stability_battery.py <ljcz> [table.md]

Every case is the Mode-I block (prm defaults, 10 x 20 cells, h = 0.01 m, E/h = 1e12 Pa/m)
under automatic path following, with one input pushed to an extreme. Each case must run
to its end (summary.json's message says how it ended; k0/(E/h) = 10 once stopped past its
limit point, where Newton cycled between the branches of a point at its history's kink),
and write only finite numbers. Where the physics is known it is checked too: a run that
separates completely dissipated G x area (1 %); the compressed block carries the force its
prescribed shortening implies; the rotated block gives the unrotated peak. A table of
steps, Newton iterations, energy balance and outcome is printed (and written to the
optional second argument): it is the report the issue asks for.
"""

import math
import sys
import tempfile

import ljcz_testing as t


def law(sigma_t=1e6, energy=100.):
    return ("subsection Cohesive law\n subsection Lennard-Jones\n  set Tensile strength = %g\n"
            "  set Mode I fracture energy = %g\n end\nend\n" % (sigma_t, energy))


AUTOMATIC = "subsection Path following\n set Control = automatic\nend\n"

# name, settings, G of the expected dissipation (None: not checked)
CASES = [
    ("k0/(E/h) = 1e-3 (G_I = 1e4)", law(1e6, 1e4) + "subsection Loading\n set Final load factor = 1\nend\n"
     "subsection Path following\n set Maximum increment = 1e-3\nend\n", 1e4),
    ("k0/(E/h) = 1e-1 (defaults)", "", 100.),
    ("k0/(E/h) = 1e1 (sigma_t = 1e7)", law(1e7, 100.), 100.),
    ("k0/(E/h) = 1e3 (sigma_t = 1e8)", law(1e8, 100.), None),
    ("G_I = 1", law(1e6, 1.), 1.),
    ("G_I = 1e4", law(1e6, 1e4) + "subsection Loading\n set Final load factor = 1\nend\n"
     "subsection Path following\n set Maximum increment = 1e-3\nend\n", 1e4),
    ("nu = 0", "subsection Elastic material\n set Poisson's ratio = 0\nend\n", 100.),
    ("nu = 0.49", "subsection Elastic material\n set Poisson's ratio = 0.49\nend\n", 100.),
    ("aspect ratio 10", "subsection Geometry\n set Cells along width = 2\n set Cells along height = 40\nend\n", 100.),
    ("aspect ratio 50", "subsection Geometry\n set Cells along width = 2\n set Cells along height = 200\nend\n", 100.),
    ("compression to -100 sigma_t", "subsection Loading\n set Final load factor = -2.2e-3\nend\n"
     "subsection Path following\n set Maximum increment = 2e-4\nend\n", None),
    ("first step 100x too large", "subsection Path following\n set Initial increment = 1e-4\n"
     " set Maximum increment = 1e-4\nend\n", 100.),
    ("pure shear from rest", "subsection Loading\n set Grip motion = 1, 0\nend\n", 1000.),
    ("interface inclined 30 deg", "subsection Geometry\n set Rotation angle = 30\nend\n", 100.),
]


def main():
    ljcz = sys.argv[1]
    checks = t.Checks()
    table = ["| case | outcome | steps | Newton iterations | energy balance | peak traction [Pa] | message |",
             "|---|---|---|---|---|---|---|"]
    peaks = {}
    with tempfile.TemporaryDirectory(prefix="ljcz-stability-") as tmp:
        for number, (name, settings, energy) in enumerate(CASES):
            prm, output = t.write_prm(None, tmp, "case-%02d" % number,
                                      "set Scene = mode I tension\n" + AUTOMATIC + settings)
            result = t.run(ljcz, prm)
            ok = checks.check(result.returncode in (0, 2), "%s: exit code %d %s" % (
                name, result.returncode, result.stderr.strip()[-200:]))
            if not ok:
                table.append("| %s | crashed (exit %d) | | | | | |" % (name, result.returncode))
                continue
            summary, header, rows = t.read_outputs(output)
            checks.check(t.all_finite(rows), "%s: finite history" % name)
            checks.check(bool(summary["message"]), "%s: says why it ended: %s" % (name, summary["message"]))
            checks.check(summary["converged"], "%s: ran to its end: %s" % (name, summary["message"]))
            # Steps are held to Path following/Energy tolerance (0.05) of their own energies
            # (displacement control, and overshooting steps under the energy constraint):
            # the whole path must keep to it too (k0/(E/h) = 1e3 once reached 0.31).
            checks.check(summary["energy_balance_error"] <= 0.05, "%s: energy balance error %.2e"
                         % (name, summary["energy_balance_error"]))
            peaks[name] = summary["peak_traction"]
            if energy is not None and summary["crack_ratio"] == 1.:
                expected = energy * summary["cohesive_area"]
                error = abs(summary["dissipation_cohesive"] - expected) / expected
                checks.check(error <= 1e-2, "%s: dissipation %.4g J vs G x area %.4g J" % (
                    name, summary["dissipation_cohesive"], expected))
            if name.startswith("compression"):
                # Bulk strain 2.2e-3 / 0.2 m (minus the interface closure) at E = 10 GPa, nu = 0.25
                # clamped: about 1.1e8 Pa; at least 100 sigma_t must have been reached.
                checks.check(summary["peak_traction"] >= 100e6, "%s: reached %.3g Pa of compression" % (
                    name, summary["peak_traction"]))
            table.append("| %s | %s | %d | %d | %.2e | %.4g | %s |" % (
                name, "finished" if summary["converged"] else "stopped", summary["steps"],
                summary["newton_iterations"], summary["energy_balance_error"], summary["peak_traction"],
                summary["message"]))
        reference = peaks.get("k0/(E/h) = 1e-1 (defaults)")
        rotated = peaks.get("interface inclined 30 deg")
        if reference and rotated:
            checks.check(abs(rotated - reference) <= 1e-6 * reference,
                         "inclined interface: peak %.8g vs %.8g aligned" % (rotated, reference))
    print("\n".join(table))
    if len(sys.argv) > 2:
        with open(sys.argv[2], "w") as handle:
            handle.write("\n".join(table) + "\n")
    return checks.report()


if __name__ == "__main__":
    sys.exit(main())
