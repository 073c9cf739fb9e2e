#!/usr/bin/python3
"""Process start-up: what a user waits for before and around the work.

    /usr/bin/python3 benchmarks/startup.py [--reference OTHER_LJCZ] [--repeat N]

Process wall time (median of N, default 11, runs interleaved) of
- `ljcz --help`                  (answered without loading deal.II: target 0.2 s);
- `ljcz --print-parameters`      (loads libljcz_core and deal.II, declares, starts no MPI);
- `ljcz prm/material_point.prm`  (MPI start and a run of almost no work);
- `ljcz prm/mode_I.prm`          (the default scene; its own clock in summary.json says how
                                  much of the process is the run);
and, for the material point, the same with Open MPI's usual singleton start (a daemon, every
transport: OMPI_MCA_ess_singleton_isolated=0), which ljcz avoids for a run no launcher started.
The differences between the rows say where the start-up goes: loading the libraries
(print-parameters - help), starting MPI (material point - print-parameters).
With --reference, every case is also timed with that executable (an older build: "before").
Writes results/startup.json, results/startup.csv and results/startup.png.
"""

import argparse
import json
import os
import statistics
import subprocess
import tempfile
import time

import bench_tools as b

CASES = [("help", ["--help"], None),
         ("print-parameters", ["--print-parameters"], None),
         ("material point", ["prm/material_point.prm"], "material_point"),
         ("material point, usual MPI singleton", ["prm/material_point.prm"], "material_point"),
         ("mode I (default scene)", ["prm/mode_I.prm"], "mode_I")]
HELP_TARGET = 0.2


def timed_once(ljcz, arguments, output, environment):
    """Process wall seconds, and the run's own wall_seconds from summary.json (or None)."""
    command = [ljcz] + arguments
    if output is not None:
        # The shipped prm with its outputs redirected, so that nothing lands in the clone.
        prm = output + ".prm"
        with open(os.path.join(b.ROOT, arguments[0])) as handle:
            text = handle.read()
        with open(prm, "w") as handle:
            handle.write(text + "\nset Output directory = %s\n" % output)
        command = [ljcz, prm]
    start = time.perf_counter()
    result = subprocess.run(command, capture_output=True, text=True, env=environment, cwd=b.ROOT)
    elapsed = time.perf_counter() - start
    if result.returncode != 0:
        raise SystemExit("%s failed:\n%s" % (" ".join(command), result.stderr))
    run_seconds = None
    summary = os.path.join(output, "summary.json") if output else None
    if summary and os.path.exists(summary):
        with open(summary) as handle:
            run_seconds = json.load(handle).get("wall_seconds")
    return elapsed, run_seconds


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--reference", help="another ljcz executable to time alongside")
    parser.add_argument("--repeat", type=int, default=11)
    arguments = parser.parse_args()
    builds = [("this build", b.ljcz_executable())]
    if arguments.reference:
        builds.append(("reference", os.path.abspath(arguments.reference)))

    samples, n_runs = {}, 0
    with tempfile.TemporaryDirectory(prefix="ljcz-startup-") as tmp:
        for name, command, output in CASES:
            environment = dict(os.environ)
            if "usual MPI" in name:
                environment["OMPI_MCA_ess_singleton_isolated"] = "0"
            for _ in range(arguments.repeat):
                for build, ljcz in builds:
                    n_runs += 1
                    directory = os.path.join(tmp, "%s-%d" % (output, n_runs)) if output else None
                    samples.setdefault((name, build), []).append(
                        timed_once(ljcz, command, directory, environment))

    results, rows = {"repeat": arguments.repeat, "load_average": os.getloadavg(),
                     "cores": os.cpu_count(), "cases": {}}, []
    for (name, build), runs in samples.items():
        process = statistics.median(r[0] for r in runs)
        run = [r[1] for r in runs if r[1] is not None]
        entry = {"process_seconds_median": process,
                 "process_seconds_min": min(r[0] for r in runs),
                 "process_seconds_max": max(r[0] for r in runs)}
        if run:
            entry["run_seconds_median"] = statistics.median(run)
            entry["outside_the_run_seconds_median"] = statistics.median(
                r[0] - r[1] for r in runs if r[1] is not None)
        results["cases"].setdefault(name, {})[build] = entry
        rows.append([name, build, "%.3f" % process, "%.3f" % entry["process_seconds_min"],
                     "%.3f" % entry["process_seconds_max"],
                     "%.3f" % entry["run_seconds_median"] if run else "",
                     "%.3f" % entry["outside_the_run_seconds_median"] if run else ""])

    header = ["case", "build", "process s (median)", "min", "max", "run s (summary.json)",
              "process - run s"]
    print(b.table(header, rows))
    print("load average %.2f %.2f %.2f on %d cores: timings on a busy machine are inflated"
          % (tuple(results["load_average"]) + (results["cores"],)))
    this = {name: cases["this build"]["process_seconds_median"]
            for name, cases in results["cases"].items()}
    results["help_target_seconds"] = HELP_TARGET
    results["help_within_target"] = this["help"] <= HELP_TARGET
    results["where_the_start_up_goes"] = {
        "libraries_and_declaring_seconds": this["print-parameters"] - this["help"],
        "mpi_start_and_a_tiny_run_seconds": this["material point"] - this["print-parameters"],
        "usual_singleton_start_costs_more_seconds":
            this["material point, usual MPI singleton"] - this["material point"]}
    for key, value in results["where_the_start_up_goes"].items():
        print("%s: %.3f" % (key.replace("_", " "), value))
    print("--help %.3f s (target %.1f s)" % (this["help"], HELP_TARGET))
    b.write_json("startup.json", results)
    b.write_csv("startup.csv", header, rows)

    plt = b.pyplot()
    if plt is None:
        return
    figure, axes = plt.subplots(figsize=(8, 3.5))
    names = [name for name, _, _ in CASES]
    width = 0.8 / len(builds)
    for i, (build, _) in enumerate(builds):
        values = [results["cases"][name][build]["process_seconds_median"] for name in names]
        axes.barh([k + i * width for k in range(len(names))], values, height=width, label=build)
    axes.set_yticks([k + 0.4 - width / 2 for k in range(len(names))])
    axes.set_yticklabels(names)
    axes.invert_yaxis()
    axes.axvline(HELP_TARGET, color="k", linestyle=":", label="--help target")
    axes.set_xlabel("process wall time, median of %d [s]" % arguments.repeat)
    axes.legend()
    b.save_plot(plt, figure, "startup.png")


if __name__ == "__main__":
    main()
