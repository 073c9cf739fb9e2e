"""Shared helpers of the benchmark scripts: run ljcz, time it, write CSV/JSON and plots.

Benchmarks are not tests: they print their figures and write them to benchmarks/results/
(CSV or JSON, plus a PNG when Debian's python3-matplotlib is available).
"""

import csv
import json
import os
import shutil
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
RESULTS = os.path.join(HERE, "results")


def ljcz_executable():
    path = os.path.join(ROOT, "build", "ljcz")
    if not os.path.exists(path):
        sys.exit("build/ljcz not found: build first (bash scripts/build.sh)")
    return path


def run(prm_text, directory, name, ranks=1, usage=None):
    """Write a prm, run ljcz on it, return (summary dict, wall seconds of the process, its
    stdout). A dict `usage` gets `max_rss_mb`: the resident memory of the largest process
    (one rank under mpirun)."""
    os.makedirs(directory, exist_ok=True)
    output = os.path.join(directory, name)
    prm = os.path.join(directory, name + ".prm")
    with open(prm, "w") as handle:
        handle.write(prm_text + "\nset Output directory = %s\n" % output)
    command = [ljcz_executable(), prm]
    env = dict(os.environ)
    if ranks > 1:
        command = [shutil.which("mpirun") or "mpirun", "--oversubscribe", "-np", str(ranks)] + command
        env.update(OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
    start = time.perf_counter()
    with tempfile.TemporaryFile("w+") as out, tempfile.TemporaryFile("w+") as err:
        process = subprocess.Popen(command, stdout=out, stderr=err, text=True, env=env)
        # wait4: this process's own resource usage, its ranks included.
        _, status, resources = os.wait4(process.pid, 0)
        process.returncode = os.waitstatus_to_exitcode(status)
        elapsed = time.perf_counter() - start
        out.seek(0)
        err.seek(0)
        stdout, stderr = out.read(), err.read()
    if usage is not None:
        usage["max_rss_mb"] = resources.ru_maxrss / 1024.
    if process.returncode not in (0, 2):
        sys.exit("ljcz failed on %s:\n%s" % (prm, stderr))
    with open(os.path.join(output, "summary.json")) as handle:
        return json.load(handle), elapsed, stdout


def write_csv(name, header, rows):
    os.makedirs(RESULTS, exist_ok=True)
    path = os.path.join(RESULTS, name)
    with open(path, "w", newline="") as handle:
        writer = csv.writer(handle)
        writer.writerow(header)
        writer.writerows(rows)
    print("wrote", os.path.relpath(path, ROOT))


def write_json(name, data):
    os.makedirs(RESULTS, exist_ok=True)
    path = os.path.join(RESULTS, name)
    with open(path, "w") as handle:
        json.dump(data, handle, indent=2)
    print("wrote", os.path.relpath(path, ROOT))


def pyplot():
    """matplotlib's pyplot (Agg), or None with a note when it is not installed."""
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        return plt
    except ImportError:
        print("matplotlib not available (Debian: python3-matplotlib): no plot written")
        return None


def save_plot(plt, figure, name):
    os.makedirs(RESULTS, exist_ok=True)
    path = os.path.join(RESULTS, name)
    figure.savefig(path, dpi=120, bbox_inches="tight")
    plt.close(figure)
    print("wrote", os.path.relpath(path, ROOT))


def table(header, rows):
    """A markdown table of the rows, for the terminal and the notes."""
    lines = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    for row in rows:
        lines.append("| " + " | ".join(str(value) for value in row) + " |")
    return "\n".join(lines)
