"""Helpers of the scene tests: run ljcz on a prm file with extra settings, read its outputs.

Python 3 standard library only.
"""

import csv
import json
import math
import os
import shutil
import subprocess

HISTORY_COLUMNS = ["step", "time", "load_factor", "displacement", "force", "crack_ratio",
                   "work_external", "energy_elastic", "energy_interface", "dissipation_cohesive",
                   "dissipation_friction", "newton_iterations", "wall_seconds"]


def write_prm(base, directory, name, settings=""):
    """Copy `base` into `directory` with `settings` appended (a later `set` wins in deal.II's
    ParameterHandler) and the output directory pointed inside `directory`."""
    output = os.path.join(directory, name)
    text = open(base).read() if base else ""
    text += "\nset Output directory = %s\n%s\n" % (output, settings)
    path = os.path.join(directory, name + ".prm")
    with open(path, "w") as handle:
        handle.write(text)
    return path, output


def run(ljcz, prm, ranks=1, timeout=600, cwd=None):
    """Run ljcz on a prm file (or option) under mpirun with `ranks` > 1, in `cwd`;
    returns the CompletedProcess."""
    command = [ljcz, prm]
    # The tests judge what ljcz writes; without /sys (a chroot) the MPI runtime's hardware
    # discovery (hwloc) adds its own complaints to stderr.
    env = dict(os.environ, HWLOC_HIDE_ERRORS="2")
    if ranks > 1:
        command = [shutil.which("mpirun") or "mpirun", "--oversubscribe", "-np", str(ranks)] + command
        # Containers and CI run as root; Open MPI refuses that unless told.
        env.update(OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
    return subprocess.run(command, capture_output=True, text=True, timeout=timeout, env=env, cwd=cwd)


def read_outputs(output):
    """summary.json as a dict, history.csv as (header, rows of floats)."""
    with open(os.path.join(output, "summary.json")) as handle:
        summary = json.load(handle)
    with open(os.path.join(output, "history.csv")) as handle:
        reader = csv.reader(handle)
        header = next(reader)
        rows = [[float(value) for value in row] for row in reader]
    return summary, header, rows


class Checks:
    """Collects failures; report() prints them and gives the exit code."""

    def __init__(self):
        self.failures = []

    def check(self, condition, message):
        print(("ok     " if condition else "FAILED ") + message)
        if not condition:
            self.failures.append(message)
        return condition

    def report(self):
        print("%d checks failed" % len(self.failures) if self.failures else "all checks passed")
        return 1 if self.failures else 0


def largest_relative_difference(header, first, second):
    """Over every history column but wall_seconds: the largest |difference| between two runs'
    rows, relative to the column's largest magnitude in `first`; with that column's name."""
    worst, where = 0., ""
    for column, name in enumerate(header):
        if name == "wall_seconds":
            continue
        scale = max(abs(row[column]) for row in first) or 1.
        difference = max(abs(x[column] - y[column]) for x, y in zip(first, second)) / scale
        if difference > worst:
            worst, where = difference, name
    return worst, where


def all_finite(rows):
    return all(math.isfinite(value) for row in rows for value in row)
