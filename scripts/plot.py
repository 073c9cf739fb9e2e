#!/usr/bin/env python3
"""Draw what an ljcz run wrote (doc/outputs.md) into PNGs next to it.

    scripts/plot.py OUTPUT_DIR

A meshed scene's directory (history.csv, summary.json) gets
  load_displacement.png  force against displacement, one panel per loading stage, the peak marked;
  crack_ratio.png        broken cohesive area / cohesive area against displacement;
  energy.png             external work, stored and dissipated energies against displacement.
A direct shear series (series.csv, sample-NN/) gets
  load_displacement.png  every sample's shear curve, its peak marked;
  mohr_coulomb.png       peak shear stress against normal stress with the fitted and the input envelope.
The material-point driver's directory (law.csv) gets
  traction_separation.png  normal and shear traction against opening and slip.

Prints the path of every PNG written. Needs matplotlib (Debian: python3-matplotlib, run
with /usr/bin/python3); without it, says so and exits 0.
"""

import csv
import glob
import json
import math
import os
import sys

FIXED_COLUMNS = 13  # step ... wall_seconds: the pairs of each load factor follow


def read_csv(path):
    """Header and rows of floats."""
    with open(path) as handle:
        reader = csv.reader(handle)
        header = next(reader)
        return header, [[float(value) for value in row] for row in reader]


def read_json(path):
    if not os.path.exists(path):
        return {}
    with open(path) as handle:
        return json.load(handle)


class History:
    """history.csv by column name, split into loading stages."""

    def __init__(self, directory):
        self.header, self.rows = read_csv(os.path.join(directory, "history.csv"))
        self.summary = read_json(os.path.join(directory, "summary.json"))
        self.stages = self._stages()

    def column(self, name, rows=None):
        index = self.header.index(name)
        return [row[index] for row in (self.rows if rows is None else rows)]

    def _loads(self):
        """Per load factor after the fixed columns: (name, displacement column, force column
        or None for a traction load, whose force column is not in the file)."""
        loads = []
        names = self.header[FIXED_COLUMNS:]
        for first, second in zip(names[0::2], names[1::2]):
            if first.endswith("_displacement") and second.endswith("_force"):
                loads.append((first[: -len("_displacement")], first, second))
            elif first.endswith("_traction") and second.endswith("_displacement"):
                loads.append((first[: -len("_traction")], second, None))
        return loads

    def _stage_load(self, row):
        """The load whose columns are this row's displacement and force (the stage's load)."""
        displacement = row[self.header.index("displacement")]
        force = row[self.header.index("force")]
        for name, displacement_column, force_column in self._loads():
            same = row[self.header.index(displacement_column)] == displacement
            if same and (force_column is None or row[self.header.index(force_column)] == force):
                return name
        return None

    def _stages(self):
        """Consecutive rows of one load as (load name, rows); the zero row joins the first."""
        stages = []
        for row in self.rows:
            is_start = all(value == 0. for value in row[1:])
            name = None if is_start else self._stage_load(row)
            if stages and (name is None or name == stages[-1][0]):
                stages[-1][1].append(row)
            elif stages and stages[-1][0] is None:
                stages[-1] = (name, stages[-1][1] + [row])
            else:
                stages.append((name, [row]))
        return stages

    def last_stage_displacement(self):
        """The last stage's displacement for every row (earlier stages sit at its start),
        and its axis label."""
        name = self.stages[-1][0]
        for load, displacement_column, _ in self._loads():
            if load == name:
                return self.column(displacement_column), label_of(displacement_column) + " [m]"
        return self.column("displacement"), "displacement [m]"


def label_of(name):
    return name.replace("_", " ")


def tidy(panel):
    panel.grid(True, alpha=0.3)
    panel.ticklabel_format(style="sci", scilimits=(-3, 4))


def save(figure, directory, name):
    path = os.path.join(directory, name)
    figure.tight_layout()
    figure.savefig(path, dpi=120)
    print(path)


def plot_load_displacement(pyplot, history, directory):
    stages = history.stages
    figure, axes = pyplot.subplots(1, len(stages), figsize=(6 * len(stages), 4.5), squeeze=False)
    for panel, (name, rows) in zip(axes[0], stages):
        panel.plot(history.column("displacement", rows), history.column("force", rows), ".-",
                   markersize=3, linewidth=1)
        what = label_of(name) if name else "load"
        panel.set_xlabel(what + " displacement [m]")
        panel.set_ylabel(what + " force [N]")
        panel.set_title("stage %d: %s" % (stages.index((name, rows)) + 1, what)
                        if len(stages) > 1 else history.summary.get("scene", ""))
        tidy(panel)
    peak = history.summary.get("peak_force")
    if peak:
        # The summary's peak is the last stage's, as |force|: mark it with the force's sign.
        rows = stages[-1][1]
        forces = history.column("force", rows)
        sign = -1. if min(forces) < 0. and abs(min(forces)) >= max(forces) else 1.
        at = history.summary.get("displacement_at_peak", 0.)
        axes[0][-1].plot([at], [sign * peak], "o", color="tab:red", label="peak %.5g N" % peak)
        axes[0][-1].legend()
    save(figure, directory, "load_displacement.png")
    pyplot.close(figure)


def plot_crack_ratio(pyplot, history, directory):
    x, label = history.last_stage_displacement()
    figure, panel = pyplot.subplots(figsize=(6, 4.5))
    panel.plot(x, history.column("crack_ratio"), ".-", markersize=3, linewidth=1)
    panel.set_xlabel(label)
    panel.set_ylabel("crack ratio (broken / cohesive area) [-]")
    panel.set_ylim(-0.05, 1.05)
    tidy(panel)
    panel.set_title(history.summary.get("scene", ""))
    save(figure, directory, "crack_ratio.png")
    pyplot.close(figure)


def plot_energy(pyplot, history, directory):
    x, label = history.last_stage_displacement()
    figure, panel = pyplot.subplots(figsize=(6, 4.5))
    for name in ("work_external", "energy_elastic", "energy_interface", "dissipation_cohesive",
                 "dissipation_friction"):
        values = history.column(name)
        if name == "work_external" or any(value != 0. for value in values):
            panel.plot(x, values, linewidth=1.2, label=label_of(name),
                       linestyle="--" if name == "work_external" else "-")
    panel.set_xlabel(label)
    panel.set_ylabel("energy [J]")
    tidy(panel)
    panel.legend()
    balance = history.summary.get("energy_balance_error")
    panel.set_title(history.summary.get("scene", "") +
                    ("" if balance is None else "  (energy balance error %.1e)" % balance))
    save(figure, directory, "energy.png")
    pyplot.close(figure)


def plot_run(pyplot, directory):
    history = History(directory)
    plot_load_displacement(pyplot, history, directory)
    plot_crack_ratio(pyplot, history, directory)
    plot_energy(pyplot, history, directory)


def figure_value(summary, name, part="value"):
    entry = summary.get("figures", {}).get(name)
    return entry.get(part) if entry else None


def plot_direct_shear(pyplot, directory):
    summary = read_json(os.path.join(directory, "summary.json"))
    header, rows = read_csv(os.path.join(directory, "series.csv"))
    sigma = [row[header.index("normal_stress")] for row in rows]
    tau = [row[header.index("peak_shear_stress")] for row in rows]

    figure, panel = pyplot.subplots(figsize=(6, 4.5))
    samples = [sample for sample in sorted(glob.glob(os.path.join(directory, "sample-*")))
               if os.path.exists(os.path.join(sample, "history.csv"))]
    for number, sample in enumerate(samples):
        history = History(sample)
        name, stage = history.stages[-1]
        # series.csv has one row per sample, in the samples' order.
        label = ("normal stress %.3g MPa" % (sigma[number] * 1e-6)
                 if len(samples) == len(sigma) else os.path.basename(sample))
        line, = panel.plot(history.column("displacement", stage), history.column("force", stage),
                           linewidth=1, label=label)
        if history.summary.get("peak_force"):
            panel.plot([history.summary["displacement_at_peak"]], [history.summary["peak_force"]],
                       "o", markersize=3, color=line.get_color())
    panel.set_xlabel("shear displacement [m]")
    panel.set_ylabel("shear force [N]")
    panel.set_title("direct shear: one curve per normal stress, peaks marked")
    tidy(panel)
    panel.legend(fontsize=7)
    save(figure, directory, "load_displacement.png")
    pyplot.close(figure)

    figure, panel = pyplot.subplots(figsize=(6, 4.5))
    mpa = 1e-6
    panel.plot([s * mpa for s in sigma], [t * mpa for t in tau], "o", label="peaks (ljcz)")
    line_x = [0., max(sigma) * 1.05]
    # The fit, then the references the scene compares it with (experiment, paper, inputs).
    envelopes = [("friction_angle", "cohesion", "value", "-"),
                 ("friction_angle", "cohesion", "reference", "--"),
                 ("friction_angle_vs_paper", "cohesion_vs_paper", "reference", "-."),
                 ("friction_angle_vs_inputs", "cohesion_vs_inputs", "reference", ":")]
    for angle_name, cohesion_name, part, style in envelopes:
        angle = figure_value(summary, angle_name, part)
        cohesion = figure_value(summary, cohesion_name, part)
        if angle is None or cohesion is None:
            continue
        what = "fit" if part == "value" else figure_value(summary, angle_name, "reference_name")
        if angle_name.endswith("_vs_inputs"):
            what = "law's inputs"
        panel.plot([x * mpa for x in line_x],
                   [(cohesion + x * math.tan(math.radians(angle))) * mpa for x in line_x], style,
                   label="%s: c = %.3g MPa, phi = %.1f deg" % (what, cohesion * mpa, angle))
    panel.set_xlabel("normal stress [MPa]")
    panel.set_ylabel("peak shear stress [MPa]")
    panel.set_title("Mohr-Coulomb")
    tidy(panel)
    panel.legend(fontsize=8, loc="lower right")
    save(figure, directory, "mohr_coulomb.png")
    pyplot.close(figure)


def plot_material_point(pyplot, directory):
    header, rows = read_csv(os.path.join(directory, "law.csv"))
    column = lambda name: [row[header.index(name)] for row in rows]
    figure, (normal, shear) = pyplot.subplots(1, 2, figsize=(11, 4.5))
    normal.plot(column("dn"), column("traction_n"), linewidth=1)
    normal.set_xlabel("opening dn [m]")
    normal.set_ylabel("normal traction [Pa]")
    shear.plot(column("ds"), column("traction_s"), linewidth=1)
    shear.set_xlabel("slip ds [m]")
    shear.set_ylabel("shear traction [Pa]")
    for panel in (normal, shear):
        tidy(panel)
    normal.set_title("material point: traction against jump")
    save(figure, directory, "traction_separation.png")
    pyplot.close(figure)


def main(argv):
    if len(argv) != 2 or argv[1] in ("-h", "--help"):
        print(__doc__.strip())
        return 0 if len(argv) == 2 else 1
    directory = argv[1]
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as pyplot
    except ImportError:
        print("plot.py: matplotlib is missing (Debian: apt-get install python3-matplotlib, then run "
              "with /usr/bin/python3); no plots drawn")
        return 0
    if os.path.exists(os.path.join(directory, "series.csv")):
        plot_direct_shear(pyplot, directory)
    elif os.path.exists(os.path.join(directory, "history.csv")):
        plot_run(pyplot, directory)
    elif os.path.exists(os.path.join(directory, "law.csv")):
        plot_material_point(pyplot, directory)
    else:
        print("plot.py: %s holds no history.csv, series.csv or law.csv (doc/outputs.md)"
              % directory, file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
