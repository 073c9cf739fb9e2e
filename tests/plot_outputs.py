#!/usr/bin/env python3
"""scripts/plot.py draws a run's outputs: its PNGs appear, and it steps aside without matplotlib.

Usage: plot_outputs.py <ljcz> <scripts/plot.py> <prm file>
       plot_outputs.py --without-matplotlib <scripts/plot.py>

Runs ljcz on the prm file as shipped, then plot.py on its output directory with a Python
that has matplotlib (this one or Debian's /usr/bin/python3), and checks that it prints
and writes the PNGs of that kind of output (doc: scripts/plot.py) as valid PNG files.
Exits 77 (ctest: skipped), saying so, when no Python here has matplotlib.

With --without-matplotlib: plot.py under a matplotlib that cannot be imported says so,
writes nothing and exits 0.
"""

import os
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import ljcz_testing as lt  # noqa: E402

SKIPPED = 77
PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"
RUN_PNGS = ["load_displacement.png", "crack_ratio.png", "energy.png"]
EXPECTED = {"direct shear": ["load_displacement.png", "mohr_coulomb.png"],
            "material point": ["traction_separation.png"]}


def python_with_matplotlib():
    for python in (sys.executable, "/usr/bin/python3"):
        if os.path.exists(python) and subprocess.run(
                [python, "-c", "import matplotlib"], capture_output=True).returncode == 0:
            return python
    return None


def scene_of(prm):
    for line in open(prm):
        words = line.split("#")[0].split("=")
        if len(words) == 2 and words[0].split() == ["set", "Scene"]:
            return words[1].strip()
    return ""


def check_plots(ljcz, plot, base_prm):
    checks = lt.Checks()
    python = python_with_matplotlib()
    if python is None:
        print("skipped: no Python here has matplotlib (Debian: apt-get install python3-matplotlib)")
        return SKIPPED
    expected = EXPECTED.get(scene_of(base_prm), RUN_PNGS)
    with tempfile.TemporaryDirectory() as directory:
        name = os.path.splitext(os.path.basename(base_prm))[0]
        prm, output = lt.write_prm(base_prm, directory, name)
        # Mesh files in a prm are relative to the repository root, where a user runs it.
        result = lt.run(ljcz, prm, cwd=os.path.dirname(os.path.dirname(os.path.abspath(base_prm))))
        if not checks.check(result.returncode == 0, "%s runs (%s)" % (name, result.stderr[-300:])):
            return checks.report()
        drawn = subprocess.run([python, plot, output], capture_output=True, text=True, timeout=120)
        checks.check(drawn.returncode == 0, "plot.py exits 0 (%s)" % drawn.stderr[-300:])
        printed = drawn.stdout.split()
        for png in expected:
            path = os.path.join(output, png)
            checks.check(path in printed, "plot.py prints %s" % path)
            valid = os.path.exists(path) and os.path.getsize(path) > 1000 and \
                open(path, "rb").read(8) == PNG_SIGNATURE
            checks.check(valid, "%s is a PNG" % png)
        written = sorted(f for f in os.listdir(output) if f.endswith(".png"))
        checks.check(written == sorted(expected), "exactly these PNGs: %s" % ", ".join(written))
    return checks.report()


def check_without_matplotlib(plot):
    checks = lt.Checks()
    with tempfile.TemporaryDirectory() as directory:
        # A matplotlib that cannot be imported, first on the path.
        os.makedirs(os.path.join(directory, "matplotlib"))
        with open(os.path.join(directory, "matplotlib", "__init__.py"), "w") as handle:
            handle.write("raise ImportError('matplotlib hidden by the test')\n")
        output = os.path.join(directory, "output")
        os.makedirs(output)
        with open(os.path.join(output, "history.csv"), "w") as handle:
            handle.write(",".join(lt.HISTORY_COLUMNS) + "\n" + ",".join(["0"] * 13) + "\n")
        environment = dict(os.environ, PYTHONPATH=directory)
        drawn = subprocess.run([sys.executable, plot, output], capture_output=True, text=True,
                               env=environment, timeout=60)
        checks.check(drawn.returncode == 0, "plot.py exits 0 without matplotlib")
        checks.check("matplotlib is missing" in drawn.stdout,
                     "it says matplotlib is missing (%s)" % drawn.stdout.strip())
        checks.check(not [f for f in os.listdir(output) if f.endswith(".png")], "it draws nothing")
    return checks.report()


if __name__ == "__main__":
    if len(sys.argv) == 3 and sys.argv[1] == "--without-matplotlib":
        sys.exit(check_without_matplotlib(sys.argv[2]))
    if len(sys.argv) != 4:
        print(__doc__)
        sys.exit(1)
    sys.exit(check_plots(*sys.argv[1:]))
