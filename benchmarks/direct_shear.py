#!/usr/bin/python3
"""Direct shear series (Cho et al.'s eleven samples): run time, Mohr-Coulomb fit, and the
interface tractions at the peak that explain the fit.

    /usr/bin/python3 benchmarks/direct_shear.py

- prm/direct_shear.prm (20 x 20 cells) on 1 and 2 MPI ranks: process wall time of the whole
  series (median of 3) against the issue's target of 60 s on 2 cores, and the scene's own
  wall time; the same series on 40 x 40 cells (1 rank, once).
- The fitted friction angle and cohesion and their errors against the experiment's fit
  (38.8 deg, 2.81 MPa), the paper's (35 deg, 2.58 MPa) and the inputs' envelope
  (tau_max + tan(phi) sigma_n: 39 deg, 2.95 MPa).
- Each peak against the experiment's line at its sigma_n.
- Normal and shear traction along the interface just past the peak (the first step 0.1 %
  below it), for sigma_n = 0.001 and 1.4 MPa: where the interface is in tension, friction is
  idle there and acts on extra compression at the ends instead (the mean of max(-T_n, 0)
  exceeds sigma_n).
Writes results/direct_shear.json, results/direct_shear_series.csv,
results/direct_shear_peak_tractions.csv and results/direct_shear.png.
"""

import math
import os
import re
import statistics
import tempfile

import bench_tools as b

REPEAT = 3
TARGET_SECONDS = 60.
EXPERIMENT = (0.80, 2.81e6)
PAPER = (0.70, 2.58e6)
PROFILE_STRESSES = (0.001e6, 1.4e6)


def series_csv(summary_directory):
    with open(os.path.join(summary_directory, "series.csv")) as handle:
        rows = [line.split(",") for line in handle.read().split()[1:]]
    return [(float(s), float(t)) for s, t in rows]


def interface_tractions(vtu):
    """(x, T_n, T_s) per interface cell of one ljcz interface piece."""
    text = open(vtu).read()

    def array(name):
        match = re.search(r'Name="%s"[^>]*>(.*?)</DataArray>' % name, text, re.S)
        return [float(v) for v in match.group(1).split()]

    points = re.search(r"<Points>\s*<DataArray[^>]*>(.*?)</DataArray>", text, re.S).group(1).split()
    x = [float(v) for v in points[0::3]]
    centres = [0.5 * (x[2 * i] + x[2 * i + 1]) for i in range(len(x) // 2)]
    return list(zip(centres, array("normal_traction"), array("shear_traction")))


def main():
    base = open(os.path.join(b.ROOT, "prm", "direct_shear.prm")).read()
    fine = base + "\nsubsection Geometry\n set Cells along width = 40\n set Cells along height = 40\nend\n"
    stresses = ", ".join("%g" % s for s in PROFILE_STRESSES)
    # Stop right after the peak: the tractions the peak was made of.
    at_peak = base + ("\nsubsection Loading\n set Normal stresses = %s\nend\n"
                      "subsection Path following\n set Stop force fraction = 0.999\nend\n" % stresses)
    results, runs = {}, []
    with tempfile.TemporaryDirectory(prefix="ljcz-direct-shear-") as tmp:
        for name, prm, ranks, repeat in (("20x20_1_rank", base, 1, REPEAT), ("20x20_2_ranks", base, 2, REPEAT),
                                         ("40x40_1_rank", fine, 1, 1)):
            timed = [b.run(prm, tmp, name, ranks) for _ in range(repeat)]
            summary = timed[-1][0]
            figures = summary["figures"]
            entry = {"ranks": ranks, "process_seconds": statistics.median(t[1] for t in timed),
                     "scene_seconds": statistics.median(t[0]["wall_seconds"] for t in timed),
                     "all_samples_finished": summary["converged"],
                     "series": series_csv(os.path.join(tmp, name))}
            for key in ("friction_angle", "cohesion", "friction_angle_vs_paper", "cohesion_vs_paper",
                        "friction_angle_vs_inputs", "cohesion_vs_inputs"):
                entry[key] = figures[key]["value"]
                entry[key + "_error"] = figures[key]["relative_error"]
            results[name] = entry
            runs.append(name)

        b.run(at_peak, tmp, "at_peak")
        profiles = {}
        for index, stress in enumerate(PROFILE_STRESSES):
            piece = os.path.join(tmp, "at_peak", "sample-%02d" % index, "interface-0000.0000.vtu")
            profiles[stress] = interface_tractions(piece)

    mu = math.tan(math.radians(39.))
    for stress, profile in profiles.items():
        compression = statistics.mean(max(-tn, 0.) for _, tn, _ in profile)
        results["peak_tractions_sigma_n_%g" % stress] = {
            "mean_normal_traction": statistics.mean(tn for _, tn, _ in profile),
            "mean_of_compression": compression,
            "fraction_in_tension": sum(tn > 0. for _, tn, _ in profile) / len(profile),
            "largest_tension": max(tn for _, tn, _ in profile),
            "largest_compression": -min(tn for _, tn, _ in profile),
            "friction_from_extra_compression": mu * (compression - stress)}

    rows = [[name, r["ranks"], "%.2f" % r["process_seconds"], "%.2f" % r["scene_seconds"],
             "%.2f (%+.1f %%)" % (r["friction_angle"], 100 * r["friction_angle_error"]),
             "%.3f (%+.1f %%)" % (r["cohesion"] / 1e6, 100 * r["cohesion_error"]),
             "%+.1f / %+.1f %%" % (100 * r["friction_angle_vs_paper_error"], 100 * r["cohesion_vs_paper_error"]),
             "%+.1f / %+.1f %%" % (100 * r["friction_angle_vs_inputs_error"], 100 * r["cohesion_vs_inputs_error"])]
            for name, r in ((n, results[n]) for n in runs)]
    print(b.table(["run", "ranks", "process s", "scene s", "angle deg (vs experiment)",
                   "cohesion MPa (vs experiment)", "vs paper (angle / cohesion)", "vs inputs (angle / cohesion)"],
                  rows))
    # The fit hides where the peaks leave the experiment's line: point by point.
    deviations = [(s, t / (EXPERIMENT[0] * s + EXPERIMENT[1]) - 1.) for s, t in results["20x20_1_rank"]["series"]]
    results["20x20_1_rank"]["peak_vs_experiment_line"] = deviations
    print("peak / experiment's line - 1 (20 x 20): " +
          ", ".join("%.3g MPa %+.1f %%" % (s / 1e6, 100 * d) for s, d in deviations))
    slowest = max(results[n]["process_seconds"] for n in runs if n.startswith("20x20"))
    results["target_seconds_on_2_cores"] = TARGET_SECONDS
    print("series of eleven: %.2f s at most (target %.0f s on 2 cores)" % (slowest, TARGET_SECONDS))
    for stress in PROFILE_STRESSES:
        p = results["peak_tractions_sigma_n_%g" % stress]
        print("sigma_n = %.3g MPa at the peak: mean T_n %.3f MPa, mean compression %.3f MPa, %.0f %% of the "
              "interface in tension (up to %.2f MPa), ends compressed to %.2f MPa; friction on the extra "
              "compression %.3f MPa" % (stress / 1e6, p["mean_normal_traction"] / 1e6, p["mean_of_compression"] / 1e6,
                                        100 * p["fraction_in_tension"], p["largest_tension"] / 1e6,
                                        p["largest_compression"] / 1e6, p["friction_from_extra_compression"] / 1e6))

    b.write_json("direct_shear.json", results)
    b.write_csv("direct_shear_series.csv", ["run", "normal_stress", "peak_shear_stress"],
                [[name, s, t] for name in runs for s, t in results[name]["series"]])
    b.write_csv("direct_shear_peak_tractions.csv", ["normal_stress", "x", "normal_traction", "shear_traction"],
                [[stress, x, tn, ts] for stress, profile in profiles.items() for x, tn, ts in profile])

    plt = b.pyplot()
    if plt:
        figure, (left, right) = plt.subplots(1, 2, figsize=(11, 4.2))
        sigma = [s / 1e6 for s, _ in results["20x20_1_rank"]["series"]]
        span = [0., max(sigma)]
        for name, marker in (("20x20_1_rank", "o"), ("40x40_1_rank", "x")):
            left.plot(sigma, [t / 1e6 for _, t in results[name]["series"]], marker, label="ljcz " + name[:5])
        r = results["20x20_1_rank"]
        slope = math.tan(math.radians(r["friction_angle"]))
        for label, (a, c), style in (("ljcz fit %.1f deg, %.2f MPa" % (r["friction_angle"], r["cohesion"] / 1e6),
                                      (slope, r["cohesion"]), "C0-"),
                                     ("experiment 38.8 deg, 2.81 MPa", EXPERIMENT, "k--"),
                                     ("paper (CDEM) 35 deg, 2.58 MPa", PAPER, "C2:"),
                                     ("inputs 39 deg, 2.95 MPa", (mu, 2.95e6), "C3-.")):
            left.plot(span, [a * s + c / 1e6 for s in span], style, lw=1, label=label)
        left.set(xlabel="normal stress [MPa]", ylabel="peak shear stress [MPa]", title="Direct shear series")
        left.legend(fontsize=8)
        for stress, colour in zip(PROFILE_STRESSES, ("C0", "C1")):
            profile = profiles[stress]
            x = [1e3 * p[0] for p in profile]
            right.plot(x, [p[1] / 1e6 for p in profile], "-", color=colour,
                       label="T_n, sigma_n = %.3g MPa" % (stress / 1e6))
            right.plot(x, [-p[2] / 1e6 for p in profile], "--", color=colour, label="-T_s")
        right.axhline(0., color="0.6", lw=0.8)
        right.set(xlabel="x along the interface [mm]", ylabel="traction [MPa] (tension > 0)",
                  title="Interface tractions just past the peak")
        right.legend(fontsize=8)
        b.save_plot(plt, figure, "direct_shear.png")


if __name__ == "__main__":
    main()
