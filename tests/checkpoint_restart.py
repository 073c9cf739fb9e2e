#!/usr/bin/env python3
"""A run killed and resumed from its checkpoint ends as if it had not been stopped
(doc/outputs.md, "Checkpoints").

Usage: checkpoint_restart.py <ljcz> <prm/mode_I.prm>              serially (ctest: checkpoint_restart)
       checkpoint_restart.py --parallel <ljcz> <prm/mode_I.prm>   on 2 ranks (checkpoint_restart_mpi)

The Mode-I scene with a checkpoint every 3 steps is killed with SIGKILL (a genuine kill
from outside, when history.csv has reached a step drawn at random) at three steps,
serially and on 2 ranks, and continued with `ljcz --resume`: history.csv and
summary.json equal those of an uninterrupted run on as many ranks, to 1e-12 of each
column's largest value (wall time aside). A restart repeats the very operations of the
run it continues, so the difference is zero but for a bug (measured: 0, serially and on 2
ranks); 1e-12 is the issue's bound. Two uninterrupted runs on 2 ranks are bit for bit the
same too since MUMPS factorises on rank 0 alone (solver/mumps_schur.h: its parallel
factorisation gave, 1 run in 6, a Schur complement differing in its last bits, and histories
differing by 3.2e-11 of the elastic energy).

The explicit solver, checkpointed at its history rows, killed at a random row serially and
on 2 ranks and resumed, and stopped by SIGHUP and resumed, ends likewise to 1e-12. A
direct shear series, which writes no checkpoints, refuses to resume in one line, and a
SIGTERM ends it after the sample it stopped.

Also: a SIGTERM ends the run with exit status 2 and a summary.json that says so
(converged false, the signal named), and resuming it ends as the uninterrupted run; a
resume whose prm changes an entry of the problem is refused with one line naming the
entry, leaving the outputs as they were; a truncated newest checkpoint (a kill while it
was written) makes the resume fall back to the one before, with the same result; a run
whose law is given by its Shear strength resumes from its checkpoints' parameters.prm alone;
a run of scene mesh stopped past its peak resumes with its own record (summary.json's
figures) bit for bit.
"""

import json
import os
import random
import signal
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import ljcz_testing as t  # noqa: E402

TOLERANCE = 1e-12
INTERVAL = 3
# A frame after every step: the field series is part of what a restart continues, and the
# steps take long enough (milliseconds) for the kills to land mid-run.
CHECKPOINTS = ("set Output interval = 1\n"
               "subsection Checkpoint\n  set Steps = %d\n  set Seconds = 0\nend\n")
NO_CHECKPOINTS = CHECKPOINTS % 0
# Summary entries that measure the machine, not the run.
WALL_KEYS = {"wall_seconds", "timings"}
# The explicit solver (CDEM local damping, the default) to just past the peak, a row every
# 50 time steps and a checkpoint at every fourth.
EXPLICIT = ("subsection Solver\n set Type = explicit\n subsection Explicit\n"
            "  set Loading velocity = 5e-2\n  set History interval = 50\n end\nend\n"
            "subsection Path following\n set Stop force fraction = 0.9\nend\n")
EXPLICIT_ROWS_PER_CHECKPOINT = 4
EXPLICIT_CHECKPOINT_STEPS = 50 * EXPLICIT_ROWS_PER_CHECKPOINT
EXPLICIT_CHECKPOINTS = "subsection Checkpoint\n  set Steps = %d\n  set Seconds = 0\nend\n"


def command(ljcz, arguments, ranks):
    environment = dict(os.environ, HWLOC_HIDE_ERRORS="2")
    line = [ljcz] + arguments
    if ranks > 1:
        line = ["mpirun", "--oversubscribe", "-np", str(ranks)] + line
        environment.update(OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
    return line, environment


def history_rows(output):
    """Complete rows of history.csv beyond the header and the unloaded start."""
    try:
        with open(os.path.join(output, "history.csv")) as handle:
            return max(handle.read().count("\n") - 2, 0)
    except FileNotFoundError:
        return 0


def descendants(pid):
    """Every process below `pid` (the ranks under mpirun), from /proc."""
    children = {}
    for entry in os.listdir("/proc"):
        if entry.isdigit():
            try:
                with open("/proc/%s/stat" % entry) as handle:
                    parent = int(handle.read().rsplit(")", 1)[1].split()[1])
                children.setdefault(parent, []).append(int(entry))
            except (OSError, IndexError, ValueError):
                pass
    found, todo = [], [pid]
    while todo:
        for child in children.get(todo.pop(), []):
            found.append(child)
            todo.append(child)
    return found


def run_until(ljcz, prm, output, ranks, step, signal_number):
    """Start the run, send `signal_number` to it (and every rank) once history.csv holds
    `step` steps; returns (exit status, stdout)."""
    line, environment = command(ljcz, [prm], ranks)
    process = subprocess.Popen(line, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                               env=environment)
    deadline = time.time() + 300
    while history_rows(output) < step and process.poll() is None and time.time() < deadline:
        time.sleep(0.002)
    targets = [process.pid] + descendants(process.pid)
    for pid in targets if signal_number == signal.SIGKILL else [process.pid]:
        try:
            os.kill(pid, signal_number)
        except ProcessLookupError:
            pass
    out, _ = process.communicate(timeout=300)
    return process.returncode, out


def resume(ljcz, output, ranks=1, prm=None):
    line, environment = command(ljcz, ["--resume", output] + ([prm] if prm else []), ranks)
    return subprocess.run(line, capture_output=True, text=True, env=environment, timeout=600)


def compare(checks, label, reference, result):
    (summary_a, header_a, rows_a), (summary_b, header_b, rows_b) = reference, result
    if not checks.check(header_a == header_b and len(rows_a) == len(rows_b),
                        "%s: history.csv has the reference's %d rows (%d)"
                        % (label, len(rows_a), len(rows_b))):
        return
    tolerance = TOLERANCE
    worst, where = t.largest_relative_difference(header_a, rows_a, rows_b)
    checks.check(worst <= tolerance, "%s: history.csv, largest relative difference %.1e (%s)"
                 % (label, worst, where or "-"))
    # Summary entries relative to the history column they come from, where there is one.
    scales = {name: max(abs(row[i]) for row in rows_a) for i, name in enumerate(header_a)}
    keys_a = [key for key in summary_a if key not in WALL_KEYS]
    keys_b = [key for key in summary_b if key not in WALL_KEYS]
    differing = [key for key in keys_a
                 if not same(summary_a[key], summary_b.get(key), key, tolerance, scales)]
    checks.check(keys_a == keys_b and not differing,
                 "%s: summary.json equal (wall time aside)%s"
                 % (label, "; differs in " + ", ".join(differing) if differing else ""))


def same(a, b, key, tolerance, scales):
    """Equal to `tolerance` of the larger magnitude, or of the history column of that name;
    a figure's relative_error, itself a ratio of a difference, to `tolerance` absolute."""
    if isinstance(a, dict) and isinstance(b, dict):
        return a.keys() == b.keys() and all(same(a[k], b[k], k, tolerance, scales) for k in a)
    if isinstance(a, float) or isinstance(b, float):
        scale = 1. if key in ("relative_error", "energy_balance_error") else max(
            abs(a), abs(b), scales.get(key, 0.))
        return (isinstance(b, (int, float)) and isinstance(a, (int, float))
                and abs(a - b) <= tolerance * scale)
    return a == b


def newest_rank_file(output):
    directory = os.path.join(output, "checkpoints")
    infos = sorted(name for name in os.listdir(directory) if name.endswith(".info"))
    return os.path.join(directory, infos[-1][:-len("info")] + "0000"), len(infos)


def main():
    arguments = sys.argv[1:]
    # The serial and the 2-rank restarts are two ctest tests, so that the serial ones hold
    # one core and only the 2-rank ones two.
    ranks = 2 if arguments[0] == "--parallel" else 1
    ljcz, base = arguments[-2:]
    checks = t.Checks()
    seed = int(os.environ.get("LJCZ_TEST_SEED", time.time()))
    print("kill steps drawn with seed %d (LJCZ_TEST_SEED repeats them)" % seed)
    draw = random.Random(seed)
    with tempfile.TemporaryDirectory(prefix="ljcz-checkpoint-") as tmp:
        prm, output = t.write_prm(base, tmp, "reference-np%d" % ranks, NO_CHECKPOINTS)
        line, environment = command(ljcz, [prm], ranks)
        result = subprocess.run(line, capture_output=True, text=True, env=environment,
                                timeout=600)
        checks.check(result.returncode == 0, "uninterrupted run on %d rank(s) exits 0 (%d)"
                     % (ranks, result.returncode))
        reference = t.read_outputs(output)
        n_steps = reference[0]["steps"]
        checks.check(n_steps >= 15, "the reference run takes %d steps" % n_steps)

        # Past two checkpoints (the truncation below needs one to fall back to), in the
        # first half of the run, so that a kill lands before the run ends on a busy machine.
        steps = sorted(draw.sample(range(2 * INTERVAL + 1, n_steps // 2), 3))
        for index, step in enumerate(steps):
            name = "kill-np%d-step%d" % (ranks, step)
            prm, output = t.write_prm(base, tmp, name, CHECKPOINTS % INTERVAL)
            status, _ = run_until(ljcz, prm, output, ranks, step, signal.SIGKILL)
            killed_at = history_rows(output)
            checks.check(status != 0 and killed_at < n_steps,
                         "%s: killed with %d steps in history.csv (status %d)"
                         % (name, killed_at, status))
            truncate = ranks == 1 and index == 0
            if truncate:
                newest, n_checkpoints = newest_rank_file(output)
                checks.check(n_checkpoints >= 2, "%s: the two newest checkpoints kept (%d)"
                             % (name, n_checkpoints))
                with open(newest, "r+b") as handle:
                    handle.truncate(os.path.getsize(newest) // 2)
            result = resume(ljcz, output, ranks)
            checks.check(result.returncode == 0, "%s: resumed run exits 0 (%d %s)"
                         % (name, result.returncode, result.stderr.strip()[-300:]))
            if truncate:
                checks.check("incomplete" in result.stdout,
                             "%s: the truncated checkpoint is passed over" % name)
            compare(checks, name, reference, t.read_outputs(output))

        if ranks == 1:
            serial_only(checks, ljcz, base, tmp, n_steps, reference)
            mesh_scene_restart(checks, ljcz, base, tmp)
        explicit_restarts(checks, ljcz, base, tmp, draw, ranks)
        if ranks == 1:
            series_refused(checks, ljcz, tmp, base)

    return checks.report()


def serial_only(checks, ljcz, base, tmp, n_steps, reference):
    """SIGTERM, a resume with another problem, and the resume of the stopped run."""
    # SIGTERM: a checkpoint and summary.json, exit status 2; then it resumes.
    prm, output = t.write_prm(base, tmp, "sigterm", NO_CHECKPOINTS)
    status, out = run_until(ljcz, prm, output, 1, n_steps // 3, signal.SIGTERM)
    summary = json.load(open(os.path.join(output, "summary.json")))
    checks.check(status == 2, "SIGTERM: exit status 2 (%d)" % status)
    checks.check(summary["converged"] is False and "SIGTERM" in summary["message"]
                 and summary["steps"] < n_steps,
                 "SIGTERM: summary.json says why after %d steps: %s"
                 % (summary["steps"], summary["message"]))
    _, _, rows = t.read_outputs(output)
    checks.check(len(rows) == summary["steps"] + 1,
                 "SIGTERM: history.csv ends at the step summary.json names")

    # Another problem: refused in one line naming the entry, outputs untouched.
    history = open(os.path.join(output, "history.csv")).read()
    changed, _ = t.write_prm(base, tmp, "changed", NO_CHECKPOINTS + (
        "subsection Cohesive law\n subsection Lennard-Jones\n"
        "  set Tensile strength = 1.1e6\n end\nend\n"))
    result = resume(ljcz, output, 1, changed)
    message = result.stderr.strip()
    checks.check(result.returncode == 1 and len(message.splitlines()) == 1
                 and "Cohesive law/Lennard-Jones/Tensile strength" in message,
                 "another problem is refused in one line: %s" % message)
    checks.check(open(os.path.join(output, "history.csv")).read() == history,
                 "the refused resume leaves history.csv as it was")

    result = resume(ljcz, output, 1)
    checks.check(result.returncode == 0, "SIGTERM: resumed run exits 0 (%d %s)"
                 % (result.returncode, result.stderr.strip()[-300:]))
    compare(checks, "SIGTERM, resumed", reference, t.read_outputs(output))

    # A law given by its Shear strength instead of its G_II: parameters.prm, which writes
    # every entry (G_II at its default too), is enough to resume it.
    shear_strength = ("subsection Cohesive law\n subsection Lennard-Jones\n"
                      "  set Shear strength = 4e6\n end\nend\n")
    without_G_II = os.path.join(tmp, "without-G_II.prm")
    with open(base) as source, open(without_G_II, "w") as target:
        target.writelines(line for line in source if "Mode II fracture energy" not in line)
    base = without_G_II
    prm, output = t.write_prm(base, tmp, "shear-strength", NO_CHECKPOINTS + shear_strength)
    result = subprocess.run([ljcz, prm], capture_output=True, text=True, timeout=600)
    checks.check(result.returncode == 0, "Shear strength: uninterrupted run exits 0 (%d %s)"
                 % (result.returncode, result.stderr.strip()[-300:]))
    strength_reference = t.read_outputs(output)
    prm, output = t.write_prm(base, tmp, "shear-strength-kill",
                              CHECKPOINTS % INTERVAL + shear_strength)
    run_until(ljcz, prm, output, 1, strength_reference[0]["steps"] // 2, signal.SIGKILL)
    result = resume(ljcz, output, 1)
    if checks.check(result.returncode == 0,
                    "Shear strength: resumed from parameters.prm alone, exits 0 (%d %s)"
                    % (result.returncode, result.stderr.strip()[-300:])):
        compare(checks, "Shear strength, resumed", strength_reference, t.read_outputs(output))


def mesh_scene_restart(checks, ljcz, base, tmp):
    """Scene mesh (prm/mode_I_mesh.prm) keeps a record of its own (the process zone at the
    peak, where the crack started) in the checkpoint: stopped by SIGTERM after its peak and
    resumed, every summary.json figure is the uninterrupted run's."""
    top = os.path.dirname(os.path.dirname(os.path.abspath(base)))
    mesh_prm = os.path.join(top, "prm", "mode_I_mesh.prm")
    settings = NO_CHECKPOINTS + "subsection Mesh\n set File = %s\nend\n" % os.path.join(
        top, "meshes", "mode_I_block.msh")
    prm, output = t.write_prm(mesh_prm, tmp, "mesh-reference", settings)
    result = subprocess.run([ljcz, prm], capture_output=True, text=True, timeout=600)
    checks.check(result.returncode == 0, "scene mesh: uninterrupted run exits 0 (%d %s)"
                 % (result.returncode, result.stderr.strip()[-300:]))
    reference = t.read_outputs(output)
    _, header, rows = reference
    force = header.index("force")
    peak_step = max(range(len(rows)), key=lambda i: rows[i][force])
    stop_step = (peak_step + len(rows)) // 2
    prm, output = t.write_prm(mesh_prm, tmp, "mesh-sigterm", settings)
    status, _ = run_until(ljcz, prm, output, 1, stop_step, signal.SIGTERM)
    stopped = json.load(open(os.path.join(output, "summary.json")))["steps"]
    result = resume(ljcz, output, 1)
    checks.check(status == 2 and peak_step < stopped < len(rows) - 1 and result.returncode == 0,
                 "scene mesh: stopped after step %d (peak at step %d, exit %d), resumed (exit %d)"
                 % (stopped, peak_step, status, result.returncode))
    resumed = t.read_outputs(output)
    checks.check(len(reference[0]["figures"]) > 0
                 and resumed[0]["figures"] == reference[0]["figures"],
                 "scene mesh, resumed: every figure of summary.json bit for bit (%s)"
                 % ", ".join(sorted(reference[0]["figures"])))
    compare(checks, "scene mesh, resumed", reference, resumed)


def explicit_restarts(checks, ljcz, base, tmp, draw, ranks):
    """The explicit solver, checkpointed at its history rows: killed at a row drawn at random
    (serially or on 2 ranks) and resumed, it ends as the uninterrupted run to 1e-12; serially,
    a SIGHUP stops it with a checkpoint it resumes from."""
    prm, output = t.write_prm(base, tmp, "explicit-reference-np%d" % ranks,
                              EXPLICIT + EXPLICIT_CHECKPOINTS % 0)
    line, environment = command(ljcz, [prm], ranks)
    result = subprocess.run(line, capture_output=True, text=True, env=environment,
                            timeout=600)
    checks.check(result.returncode == 0, "explicit: uninterrupted run on %d rank(s) exits 0 "
                 "(%d %s)" % (ranks, result.returncode, result.stderr.strip()[-300:]))
    reference = t.read_outputs(output)
    n_rows = len(reference[2]) - 1
    checks.check(n_rows >= 20, "explicit: the reference run writes %d rows" % n_rows)
    # Past two checkpoints, in the first half of the run.
    first = 2 * EXPLICIT_ROWS_PER_CHECKPOINT + 1
    row = draw.randrange(first, n_rows // 2)
    name = "explicit-kill-np%d-row%d" % (ranks, row)
    prm, output = t.write_prm(base, tmp, name,
                              EXPLICIT + EXPLICIT_CHECKPOINTS % EXPLICIT_CHECKPOINT_STEPS)
    status, _ = run_until(ljcz, prm, output, ranks, row, signal.SIGKILL)
    killed_at = history_rows(output)
    checks.check(status != 0 and killed_at < n_rows,
                 "%s: killed with %d rows in history.csv (status %d)"
                 % (name, killed_at, status))
    result = resume(ljcz, output, ranks)
    checks.check(result.returncode == 0, "%s: resumed run exits 0 (%d %s)"
                 % (name, result.returncode, result.stderr.strip()[-300:]))
    compare(checks, name, reference, t.read_outputs(output))
    if ranks > 1:
        return

    # SIGHUP (a closed terminal) stops a run as SIGTERM does.
    prm, output = t.write_prm(base, tmp, "explicit-sighup", EXPLICIT + EXPLICIT_CHECKPOINTS % 0)
    status, _ = run_until(ljcz, prm, output, 1, n_rows // 3, signal.SIGHUP)
    summary = json.load(open(os.path.join(output, "summary.json")))
    checks.check(status == 2 and summary["converged"] is False and "SIGHUP" in summary["message"]
                 and "--resume" in summary["message"],
                 "explicit, SIGHUP: exit status 2 (%d), summary.json says why: %s"
                 % (status, summary["message"]))
    result = resume(ljcz, output, 1)
    checks.check(result.returncode == 0, "explicit, SIGHUP: resumed run exits 0 (%d %s)"
                 % (result.returncode, result.stderr.strip()[-300:]))
    compare(checks, "explicit, SIGHUP, resumed", reference, t.read_outputs(output))


def series_refused(checks, ljcz, tmp, base):
    """A direct shear series writes no checkpoints: its resume is refused in one line naming
    the entry; a SIGTERM ends it after the sample it stopped."""
    prm, output = t.write_prm(os.path.join(os.path.dirname(base), "direct_shear.prm"), tmp,
                              "series-sigterm",
                              "subsection Loading\n set Normal stresses = 1e5, 2e5, 4e5\nend\n")
    process = subprocess.Popen([ljcz, prm], stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                               text=True)
    deadline = time.time() + 300
    while (history_rows(os.path.join(output, "sample-01")) < 5 and process.poll() is None
           and time.time() < deadline):
        time.sleep(0.002)
    process.send_signal(signal.SIGTERM)
    process.communicate(timeout=300)
    summary = json.load(open(os.path.join(output, "summary.json")))
    sample = json.load(open(os.path.join(output, "sample-01", "summary.json")))
    checks.check(process.returncode == 2 and summary["samples"] == 2 and not summary["converged"]
                 and "SIGTERM" in sample["message"] and "--resume" not in sample["message"]
                 and not os.path.exists(os.path.join(output, "sample-01", "checkpoints")),
                 "a direct shear series stopped by SIGTERM in its second sample ends there, "
                 "without checkpoints (exit %d, %d samples): %s"
                 % (process.returncode, summary["samples"], sample["message"]))
    prm, output = t.write_prm(None, tmp, "series", "set Scene = direct shear\n"
                              "subsection Loading\n set Normal stresses = 1e5, 2e5\nend\n")
    os.makedirs(output)
    for given, expected in ((prm, "Checkpoint/Resume"), (None, "--resume")):
        result = resume(ljcz, output, 1, given)
        message = result.stderr.strip()
        checks.check(result.returncode == 1 and len(message.splitlines()) == 1
                     and expected in message,
                     "a direct shear series' resume%s is refused in one line: %s"
                     % (" with its prm" if given else "", message))


if __name__ == "__main__":
    sys.exit(main())
