#!/usr/bin/env python3
"""Viscous stabilisation takes displacement control through a snap-back (doc/solver.md,
"Viscous stabilisation").

Usage: stabilised_snapback.py <ljcz> <prm/mode_I_snapback.prm>

The snap-back bar of prm/mode_I_snapback.prm (nu = 0: uniform uniaxial stress, the
analytic path u = T(delta) L / E + delta, F = T(delta) A) under Control = displacement.
Without dashpots the run stops where u would have to decrease. With them the state jumps,
at the fold's displacement u_max, from the fold (delta_1, where dT/d delta = -E / L) to the
far branch (delta_2 > delta_1, u(delta_2) = u_max), the energy the jump releases going into
the dashpots:

    R = Pi(delta_1) - Pi(delta_2),   Pi(delta) = A (T^2 L / (2 E) + int_0^delta T),

computed here with the test's own LJ law (ljcz_testing.LennardJones) from the prm's inputs.
Two coefficients c, 3 /s and 0.3 /s, at Loading velocity v = 0.1 m/s, each checked for:
- the run goes down to 5 % of the peak force;
- every row off the jump lies on the analytic path within the dashpots' drag, c v M /
  F_peak (M the bar's mass: no dof moves faster than the grip, dx/du <= 1), plus the
  path distance's own resolution 1e-6;
- the rows of the jump keep to its displacement: within 0.1 % of u_max;
- the dashpots' work (history column dissipation_stabilisation) is R, up to what the
  drag takes along the path (at most c v M u_end) and the grip's work while the state jumps
  (at most F_peak times the grip's travel during the jump, read from the rows).
The smaller coefficient is the closer to R (the error is of first order in c v). Two ranks
give the rows of one to 1e-8 (the Newton tolerance), the dashpots on each rank's own dofs.
A run stopped by SIGTERM in the jump (where the committed state still carries the dashpots'
force, which the next step's work counts) and resumed from its checkpoint ends bit for bit as
the run that was not stopped.
"""

import os
import signal
import subprocess
import sys
import tempfile
import time

import ljcz_testing as t
from scene_snapback import path_distance

COEFFICIENTS = (3., 0.3)
LOADING_VELOCITY = 0.1
JUMP_TRAVEL = 1e-3
MPI_TOLERANCE = 1e-8
# A checkpoint and a frame after every step: the steps then take long enough (milliseconds)
# for the stop to land in the jump.
CHECKPOINTS = ("set Output interval = 1\n"
               "subsection Checkpoint\n set Steps = 1\n set Seconds = 0\nend\n")


def settings(coefficient):
    return ("subsection Path following\n set Control = displacement\n"
            " set Loading velocity = %.17g\n set Viscous stabilisation = %.17g\nend\n"
            % (LOADING_VELOCITY, coefficient))


def check_resume(checks, ljcz, prm, output, jump_row, reference):
    """Stop the run of `prm` by SIGTERM once history.csv has reached the jump, resume it, and
    compare its rows with `reference`'s."""
    history = os.path.join(output, "history.csv")

    def steps_written():
        if not os.path.exists(history):
            return 0
        with open(history) as handle:
            return max(handle.read().count("\n") - 2, 0)

    process = subprocess.Popen([ljcz, prm], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    while process.poll() is None and steps_written() < jump_row:
        time.sleep(0.001)
    process.send_signal(signal.SIGTERM)
    process.wait()
    stopped = steps_written()
    resumed = subprocess.run([ljcz, "--resume", output, prm], capture_output=True, text=True)
    checks.check(process.returncode == 2 and resumed.returncode == 0,
                 "stopped after step %d (exit code %d), resumed (exit code %d)"
                 % (stopped, process.returncode, resumed.returncode))
    _, header, rows = t.read_outputs(output)
    _, _, reference_rows = reference
    if checks.check(len(rows) == len(reference_rows), "resumed: %d rows, the run not stopped %d"
                    % (len(rows), len(reference_rows))):
        worst, where = t.largest_relative_difference(header, reference_rows, rows)
        checks.check(worst == 0., "resumed against the run not stopped: largest relative "
                     "difference %.2e (%s)" % (worst, where))


class Bar:
    """The analytic path of the bar and the jump from its fold."""

    def __init__(self, ljcz, prm):
        inputs = t.Inputs(ljcz, prm)
        law = t.LawInputs(inputs)
        self.lj, self.sigma_t = law.lennard_jones(), law.sigma_t
        self.length = inputs.number("Geometry/Height")
        self.modulus = inputs.number("Elastic material/Young's modulus")
        self.area = inputs.number("Geometry/Width") * inputs.number("Geometry/Thickness")
        self.mass = inputs.number("Elastic material/Density") * self.area * self.length
        lj = self.lj
        steepest = t.golden_max(lambda d: -self.slope(d), lj.peak_opening, lj.cutoff_opening)
        stiffness = self.modulus / self.length
        self.fold = t.bisect(lambda d: self.slope(d) + stiffness, lj.peak_opening, steepest)
        turning = t.bisect(lambda d: self.slope(d) + stiffness, steepest, lj.cutoff_opening)
        self.u_max = self.grip(self.fold)
        self.landing = t.bisect(lambda d: self.grip(d) - self.u_max, turning, lj.cutoff_opening)
        self.release = self.energy(self.fold) - self.energy(self.landing)
        self.peak_force = self.sigma_t * self.area

    def slope(self, opening):
        return self.lj.K / self.lj.l * t.lj_g_slope(opening / self.lj.l)

    def grip(self, opening):
        return self.lj.normal_traction(opening) * self.length / self.modulus + opening

    def energy(self, opening):
        T, lj = self.lj.normal_traction(opening), self.lj
        return self.area * (T * T * self.length / (2. * self.modulus)
                            + lj.K * lj.l * (t.lj_big_w(opening / lj.l) - t.lj_big_w(0.)))

    def distance(self, u, F):
        return path_distance(u, F, self.lj, self.sigma_t, self.length, self.modulus, self.area)


def check_run(checks, bar, coefficient, output, result):
    name = "c = %g /s" % coefficient
    checks.check(result.returncode == 0, "%s: exit code %d %s" % (name, result.returncode,
                                                                 result.stderr.strip()[-200:]))
    summary, header, rows = t.read_outputs(output)
    u, F = t.column(header, rows, "displacement"), t.column(header, rows, "force")
    peak = max(F)
    checks.check(F[-1] < 0.05 * peak and "fell below" in summary["message"],
                 "%s: down to %.3f of the peak force (%s)" % (name, F[-1] / peak, summary["message"]))

    drag = coefficient * LOADING_VELOCITY * bar.mass
    tolerance = drag / bar.peak_force + 1e-6
    off = [i for i in range(1, len(rows)) if bar.distance(u[i], F[i]) > tolerance]
    on = [bar.distance(u[i], F[i]) for i in range(1, len(rows)) if i not in off]
    checks.check(len(off) > 0 and off == list(range(off[0], off[-1] + 1)),
                 "%s: %d rows on the path, then %d of the jump, then the rest on the path"
                 % (name, len(on), len(off)))
    checks.check(max(on) <= tolerance, "%s: rows off the jump within %.2e of the path (limit "
                 "%.2e, the drag)" % (name, max(on), tolerance))
    travel = max(abs(u[i] - bar.u_max) for i in off) / bar.u_max if off else 0.
    checks.check(travel <= JUMP_TRAVEL, "%s: the jump's rows within %.2e of u_max (limit %.0e)"
                 % (name, travel, JUMP_TRAVEL))

    work = t.column(header, rows, "dissipation_stabilisation")[-1]
    grip_travel = u[off[-1] + 1] - u[off[0] - 1] if off and off[-1] + 1 < len(rows) else u[-1]
    bound = drag * u[-1] + bar.peak_force * grip_travel
    checks.check(abs(work - bar.release) <= bound,
                 "%s: the dashpots took %.5f J, the jump releases %.5f J (difference %.1e J, "
                 "limit %.1e J: drag along the path and the grip's work during the jump)"
                 % (name, work, bar.release, work - bar.release, bound))
    checks.check(summary.get("dissipation_stabilisation") == work and
                 summary.get("viscous_stabilisation") == coefficient,
                 "%s: summary.json's dissipation_stabilisation and viscous_stabilisation" % name)
    return header, rows, work


def main():
    ljcz, base = sys.argv[1], sys.argv[2]
    checks = t.Checks()
    bar = Bar(ljcz, base)
    with tempfile.TemporaryDirectory(prefix="ljcz-stabilised-") as tmp:
        prm, output = t.write_prm(base, tmp, "undamped", settings(0.))
        result = t.run(ljcz, prm)
        checks.check(result.returncode == 2 and "snap back" in result.stdout,
                     "without dashpots displacement control stops at the snap-back (exit code %d)"
                     % result.returncode)

        errors, runs = [], {}
        for coefficient in COEFFICIENTS:
            prm, output = t.write_prm(base, tmp, "c-%g" % coefficient,
                                      settings(coefficient) + CHECKPOINTS)
            runs[coefficient] = check_run(checks, bar, coefficient, output, t.run(ljcz, prm))
            errors.append(abs(runs[coefficient][2] - bar.release))
        checks.check(errors[1] < errors[0], "the dashpots' work nears the release as c falls: "
                     "errors %.2e J (c = %g) and %.2e J (c = %g)"
                     % (errors[0], COEFFICIENTS[0], errors[1], COEFFICIENTS[1]))

        coefficient = COEFFICIENTS[0]
        header, rows, _ = runs[coefficient]
        u = t.column(header, rows, "displacement")
        jump_row = next(i for i in range(1, len(rows)) if u[i] - u[i - 1] < 1e-3 * u[1])
        prm, output = t.write_prm(base, tmp, "c-%g-resumed" % coefficient,
                                  settings(coefficient) + CHECKPOINTS)
        check_resume(checks, ljcz, prm, output, jump_row + 3, (None, header, rows))

        prm, output = t.write_prm(base, tmp, "c-%g-np2" % coefficient, settings(coefficient))
        result = t.run(ljcz, prm, ranks=2)
        checks.check(result.returncode == 0, "2 ranks: exit code %d" % result.returncode)
        summary, header, rows = t.read_outputs(output)
        serial_header, serial_rows, _ = runs[coefficient]
        if checks.check(len(rows) == len(serial_rows) and summary["mpi_ranks"] == 2,
                        "2 ranks: %d rows, serial %d" % (len(rows), len(serial_rows))):
            worst, where = t.largest_relative_difference(header, serial_rows, rows)
            checks.check(worst <= MPI_TOLERANCE, "2 ranks against 1: largest relative difference "
                         "%.2e (%s; limit %.0e)" % (worst, where, MPI_TOLERANCE))
    return checks.report()


if __name__ == "__main__":
    sys.exit(main())
