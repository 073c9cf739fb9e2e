#!/usr/bin/env python3
"""Mode-II shear, coarse regression (scenes.md section 3; issue: contact and friction).

Usage: scene_mode_II.py <ljcz> <prm/mode_II.prm>

Runs the shipped prm (20 x 20 cells) through the pre-compression and the shear to
complete separation, and checks:
- cohesive (not frictional) dissipation per broken area = G_II = 1000 J/m^2 within 1 %
  (the issue's bound; the law releases exactly G_II per point in pure shear, the margin is
  the mixed-mode share where slip and opening break a point together);
- the paper's middle spring (5e-4 m^2) dissipates 0.5 J within 1 %;
- friction dissipated energy and is reported apart (> 0 with a 30 degree friction angle);
- the peak shear stress within 2 % of the Mohr-Coulomb envelope tau_max + mu sigma_n at
  the normal stress of the peak (the held platen lets the normal stress change);
- energy balance better than 1 %; the run ends by complete separation; the crack ratio
  only grows; history has the normal and shear columns.
"""

import sys
import tempfile

import ljcz_testing as t


def main():
    ljcz, base = sys.argv[1], sys.argv[2]
    checks = t.Checks()
    with tempfile.TemporaryDirectory(prefix="ljcz-mode-II-") as tmp:
        prm, output = t.write_prm(base, tmp, "mode-II")
        result = t.run(ljcz, prm)
        checks.check(result.returncode == 0, "exit code %d (%s)" % (result.returncode, result.stderr.strip()))
        summary, header, rows = t.read_outputs(output)
    figures = summary["figures"]
    checks.check(summary["converged"] and "separation" in summary["message"], summary["message"])
    error = figures["dissipation_cohesive_per_broken_area"]["relative_error"]
    checks.check(abs(error) <= 1e-2, "cohesive dissipation per broken area vs G_II: %.2e" % error)
    error = figures["spring_dissipation"]["relative_error"]
    checks.check(abs(error) <= 1e-2, "middle spring vs 0.5 J: %.2e" % error)
    checks.check(summary["dissipation_friction"] > 0., "frictional dissipation %.4g J, apart from the "
                 "cohesive %.4g J" % (summary["dissipation_friction"], summary["dissipation_cohesive"]))
    error = figures["peak_shear_stress"]["relative_error"]
    checks.check(abs(error) <= 2e-2, "peak shear stress vs Mohr-Coulomb at the peak: %.2e" % error)
    checks.check(summary["energy_balance_error"] <= 1e-2, "energy balance %.2e" % summary["energy_balance_error"])
    for name in ("normal_displacement", "normal_force", "shear_displacement", "shear_force"):
        checks.check(name in header, "history column %s" % name)
    crack = [row[header.index("crack_ratio")] for row in rows]
    checks.check(all(b >= a for a, b in zip(crack, crack[1:])), "crack ratio never decreases")
    checks.check(t.all_finite(rows), "finite history")
    return checks.report()


if __name__ == "__main__":
    sys.exit(main())
