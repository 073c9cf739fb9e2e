"""Helpers of the scene tests: run ljcz on a prm file with extra settings, read its outputs,
read the inputs a run used (to compute the references from them), and an implementation of
the Lennard-Jones law of its own (doc/lj-cohesive-law.md), independent of the solver's.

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


def run(ljcz, prm, ranks=1, timeout=600, cwd=None, path=None):
    """Run ljcz on a prm file (or option, or a list of arguments) under mpirun with
    `ranks` > 1, in `cwd`, with the PATH `path` if given; returns the CompletedProcess."""
    command = [ljcz] + ([prm] if isinstance(prm, str) else list(prm))
    # The tests judge what ljcz writes; without /sys (a chroot) the MPI runtime's hardware
    # discovery (hwloc) adds its own complaints to stderr.
    env = dict(os.environ, HWLOC_HIDE_ERRORS="2")
    if path is not None:
        env["PATH"] = path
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


def largest_relative_difference(header, first, second, ignore=("wall_seconds",)):
    """Over every history column but those in `ignore`: the largest |difference| between two
    runs' rows, relative to the column's largest magnitude in `first`; with that column's name."""
    worst, where = 0., ""
    for column, name in enumerate(header):
        if name in ignore:
            continue
        scale = max(abs(row[column]) for row in first) or 1.
        difference = max(abs(x[column] - y[column]) for x, y in zip(first, second)) / scale
        if difference > worst:
            worst, where = difference, name
    return worst, where


def all_finite(rows):
    return all(math.isfinite(value) for row in rows for value in row)


# --- the inputs of a run ---------------------------------------------------------------

def parse_prm(text):
    """The `set` entries of deal.II parameter-file text as {"Subsection/.../Entry": value};
    a later `set` of an entry replaces an earlier one, as in ParameterHandler."""
    values, sections = {}, []
    for line in text.splitlines():
        line = line.split("#", 1)[0].strip()
        words = line.split(None, 1)
        if not words:
            continue
        if words[0] == "subsection":
            sections.append(words[1].strip())
        elif words[0] == "end":
            sections.pop()
        elif words[0] == "set":
            name, _, value = words[1].partition("=")
            values["/".join(sections + [name.strip()])] = value.strip()
    return values


class Inputs:
    """The entries a run of `prm` uses: ljcz's defaults for the file's scene (the output of
    `ljcz --print-parameters <scene>`) overridden by the file's own entries. The tests
    compute their references from these, so a reference always follows the prm it is
    checked on (a changed input changes the reference, not the verdict)."""

    # A scene's defaults, per (executable, scene): a test of many runs of one scene asks once.
    defaults = {}

    def __init__(self, ljcz, prm):
        with open(prm) as handle:
            own = parse_prm(handle.read())
        key = (ljcz, own["Scene"])
        if key not in Inputs.defaults:
            listing = run(ljcz, ["--print-parameters", own["Scene"]])
            if listing.returncode != 0:
                raise RuntimeError("ljcz --print-parameters failed: " + listing.stderr)
            Inputs.defaults[key] = parse_prm(listing.stdout)
        self.values = dict(Inputs.defaults[key])
        self.values.update(own)

    def text(self, key):
        return self.values[key]

    def number(self, key):
        return float(self.values[key])


class LawInputs:
    """The cohesive law's inputs (subsection "Cohesive law"), with the Lennard-Jones shear
    strength and Mode-II energy completed from each other (doc/lj-cohesive-law.md section 4:
    Shear strength is given instead of Mode II fracture energy, or derived from it)."""

    def __init__(self, inputs):
        self.model = inputs.text("Cohesive law/Model")
        section = "Cohesive law/%s/" % ("Bilinear" if self.model == "bilinear" else "Lennard-Jones")
        self.sigma_t = inputs.number(section + "Tensile strength")
        self.G_I = inputs.number(section + "Mode I fracture energy")
        self.G_II = inputs.number(section + "Mode II fracture energy")
        self.friction_coefficient = math.tan(math.radians(inputs.number(section + "Friction angle")))
        self.cap_factor = inputs.number(section + "Compression stiffness factor")
        if self.model == "bilinear":
            self.tau_max = inputs.number(section + "Shear strength")
            self.k0 = inputs.number(section + "Initial stiffness")
            return
        if inputs.text(section + "Calibration") != "exact":
            raise ValueError("the references assume Calibration = exact")
        shear_strength = inputs.number(section + "Shear strength")
        if shear_strength > 0.:
            self.tau_max = shear_strength
            self.G_II = shear_strength * self.G_I / (LJ_SHEAR_STRENGTH_FACTOR * self.sigma_t)
        else:
            self.tau_max = LJ_SHEAR_STRENGTH_FACTOR * self.sigma_t * self.G_II / self.G_I

    def lennard_jones(self):
        return LennardJones(self.sigma_t, self.G_I, self.G_II, self.cap_factor)


# --- the Lennard-Jones law, independently (doc/lj-cohesive-law.md sections 2-4, 7) --------------

def lj_w(r):
    return 4. * (r ** -12 - r ** -6)


def lj_f(r):
    """-dw/dr, positive = repulsive."""
    return 24. * (2. * r ** -13 - r ** -7)


def lj_w_antiderivative(r):
    return 4. * (r ** -5 / 5. - r ** -11 / 11.)


def golden_max(function, lo, hi):
    """Golden-section search of the maximum of a unimodal function on [lo, hi]."""
    ratio = (math.sqrt(5.) - 1.) / 2.
    for _ in range(200):
        a, b = hi - ratio * (hi - lo), lo + ratio * (hi - lo)
        if function(a) < function(b):
            lo = a
        else:
            hi = b
    return 0.5 * (lo + hi)


def bisect(function, lo, hi):
    """A root of `function` between lo and hi, where its sign changes."""
    negative_at_lo = function(lo) < 0.
    for _ in range(200):
        middle = 0.5 * (lo + hi)
        if (function(middle) < 0.) == negative_at_lo:
            lo = middle
        else:
            hi = middle
    return 0.5 * (lo + hi)


# Rest window [a, b] of the pair distances: (1/a^6, 1/b^6) are the roots of x^2 - x = -1/8.
LJ_A = ((1. + math.sqrt(0.5)) / 2.) ** (-1. / 6.)
LJ_B = ((1. - math.sqrt(0.5)) / 2.) ** (-1. / 6.)
LJ_R_E, LJ_R_D = 2. ** (1. / 6.), 5.


def lj_g(x):
    """Mean attraction of the window shifted by x (the normal law in units of K)."""
    return (lj_w(LJ_B + x) - lj_w(LJ_A + x)) / (LJ_B - LJ_A)


def lj_g_slope(x):
    return (lj_f(LJ_A + x) - lj_f(LJ_B + x)) / (LJ_B - LJ_A)


def lj_big_w(x):
    """Antiderivative of g."""
    return (lj_w_antiderivative(LJ_B + x) - lj_w_antiderivative(LJ_A + x)) / (LJ_B - LJ_A)


def lj_h(y):
    """Tangential force of one pair slid by y (the shear law in units of K_s)."""
    rho = math.hypot(LJ_R_E, y)
    return -lj_f(rho) * y / rho


LJ_X_PEAK = golden_max(lj_g, 0., 1.)
LJ_X_CUT = LJ_R_D - LJ_R_E
LJ_Y_PEAK = golden_max(lj_h, 0., 3.)
LJ_Y_CUT = math.sqrt(LJ_R_D ** 2 - LJ_R_E ** 2)


class LennardJones:
    """The exact calibration: peak normal traction sigma_t, areas G_I (normal) and G_II
    (shear) to the cut-off, the compression branch capped at f_cap k0."""

    def __init__(self, sigma_t, G_I, G_II=1., cap_factor=30.):
        self.K = sigma_t / lj_g(LJ_X_PEAK)
        self.l = G_I * lj_g(LJ_X_PEAK) / (sigma_t * (lj_big_w(LJ_X_CUT) - lj_big_w(0.)))
        self.K_s = G_II / (self.l * (1. + lj_w(LJ_R_D)))
        self.tau_max = self.K_s * lj_h(LJ_Y_PEAK)
        self.peak_opening, self.cutoff_opening = LJ_X_PEAK * self.l, LJ_X_CUT * self.l
        self.k0 = self.K * lj_g_slope(0.) / self.l
        self.k_cap = cap_factor * self.k0
        # Where the tangent of the compression branch reaches k_cap; linear beyond.
        x_cap = bisect(lambda x: lj_g_slope(x) - cap_factor * lj_g_slope(0.), -0.999999 * LJ_A, 0.)
        self.cap_opening, self.cap_traction = x_cap * self.l, self.K * lj_g(x_cap)

    def normal_traction(self, dn):
        """T_n on the virgin curve: tension to the cut-off (0 beyond), and compression."""
        if dn >= self.cutoff_opening:
            return 0.
        if dn < self.cap_opening:
            return self.cap_traction + self.k_cap * (dn - self.cap_opening)
        return self.K * lj_g(dn / self.l)

    def closure(self, traction):
        """The opening dn <= 0 at which the compression branch carries `traction` <= 0."""
        if traction < self.cap_traction:
            return self.cap_opening + (traction - self.cap_traction) / self.k_cap
        return bisect(lambda dn: self.normal_traction(dn) - traction, self.cap_opening, 0.)


# tau_max / (sigma_t G_II / G_I): 0.4753088 in doc/lj-cohesive-law.md section 4.
LJ_SHEAR_STRENGTH_FACTOR = LennardJones(1., 1., 1.).tau_max


# --- meshes ------------------------------------------------------------------

def gmsh_group_nodes(msh, name):
    """Coordinates of the nodes of physical group `name` of a gmsh 4.1 ASCII file."""
    lines = open(msh).read().split("\n")
    section = lambda title: lines.index("$" + title) + 1
    names = {}
    start = section("PhysicalNames")
    for line in lines[start + 1:start + 1 + int(lines[start])]:
        dim, tag, label = line.split(" ", 2)
        names[(int(dim), int(tag))] = label.strip('"')
    tags = [key for key, label in names.items() if label == name]
    entities = set()
    start = section("Entities")
    counts = [int(n) for n in lines[start].split()]
    row = start + 1
    for dim, count in enumerate(counts):
        for line in lines[row:row + count]:
            fields = line.split()
            skip = 4 if dim == 0 else 7
            n_physical = int(fields[skip])
            physical = [int(f) for f in fields[skip + 1:skip + 1 + n_physical]]
            if any((dim, p) in tags for p in physical):
                entities.add((dim, int(fields[0])))
        row += count
    coordinates = {}
    start = section("Nodes")
    row = start + 1
    for _ in range(int(lines[start].split()[0])):
        dim, entity, _, count = (int(f) for f in lines[row].split())
        node_tags = [int(tag) for tag in lines[row + 1:row + 1 + count]]
        for k, tag in enumerate(node_tags):
            coordinates[tag] = [float(x) for x in lines[row + 1 + count + k].split()[:3]]
        row += 1 + 2 * count
    nodes = set()
    start = section("Elements")
    row = start + 1
    for _ in range(int(lines[start].split()[0])):
        dim, entity, _, count = (int(f) for f in lines[row].split())
        if (dim, entity) in entities:
            for line in lines[row + 1:row + 1 + count]:
                nodes.update(int(tag) for tag in line.split()[1:])
        row += 1 + count
    return [coordinates[n] for n in sorted(nodes)]



# --- figures from history.csv ----------------------------------------------------------

def column(header, rows, name):
    index = header.index(name)
    return [row[index] for row in rows]


def chord_modulus(stress, strain):
    """The chord modulus of a loading curve: the least-squares slope of stress on strain over
    the rows before the peak stress at 10-40 % of it; and how many rows that is (None for the
    slope with fewer than two)."""
    k = max(range(len(stress)), key=lambda i: stress[i])
    chord = [i for i in range(k) if 0.1 * stress[k] <= stress[i] <= 0.4 * stress[k]]
    if len(chord) < 2:
        return None, len(chord)
    e_mean = sum(strain[i] for i in chord) / len(chord)
    s_mean = sum(stress[i] for i in chord) / len(chord)
    return (sum((strain[i] - e_mean) * (stress[i] - s_mean) for i in chord)
            / sum((strain[i] - e_mean) ** 2 for i in chord)), len(chord)


def external_work(header, rows, pairs):
    """The work of the loads: trapezoidal sum of force d(displacement) over the rows, for
    each (displacement column, force column) pair."""
    work = 0.
    for displacement, force in pairs:
        u, F = column(header, rows, displacement), column(header, rows, force)
        work += sum(0.5 * (F[i] + F[i + 1]) * (u[i + 1] - u[i]) for i in range(len(rows) - 1))
    return work


def energy_balance_error(header, rows, pairs):
    """|W - (elastic + interface energy + dissipations)| / W at the last row, with the work
    W of the loads summed from the history (external_work), not the code's own figure."""
    work = external_work(header, rows, pairs)
    last = dict(zip(header, rows[-1]))
    accounted = (last["energy_elastic"] + last["energy_interface"] + last["dissipation_cohesive"]
                 + last["dissipation_friction"])
    return abs(work - accounted) / abs(work)
