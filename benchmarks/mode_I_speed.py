#!/usr/bin/python3
"""Mode-I tension: speed of the default scene, Newton convergence, path-following cost.

    /usr/bin/python3 benchmarks/mode_I_speed.py

- The default prm/mode_I.prm to complete separation, on 1 and 2 MPI ranks: process wall
  time (median of 5), the run's own wall time, Newton iterations per step.
- The residual history of one step through the peak (Nonlinear solver/Verbose), to show
  the quadratic convergence of Newton with the consistent tangent.
- Displacement control against automatic path following (dissipation constraint after
  the peak) and against indirect control on a CMOD (a two-point opening across the
  interface): wall times (median of 5).
Writes results/mode_I_speed.json and results/mode_I_newton_convergence.png.
"""

import os
import re
import statistics
import tempfile

import bench_tools as b

REPEAT = 5


def timed(prm, tmp, name, ranks=1):
    runs = [b.run(prm, tmp, name, ranks) for _ in range(REPEAT)]
    summary = runs[-1][0]
    return {"process_seconds": statistics.median(r[1] for r in runs),
            "run_seconds": statistics.median(r[0]["wall_seconds"] for r in runs),
            "steps": summary["steps"], "newton_iterations": summary["newton_iterations"],
            "iterations_per_step": summary["newton_iterations"] / summary["steps"],
            "peak_traction": summary["peak_traction"], "energy_balance_error": summary["energy_balance_error"],
            "message": summary["message"]}


def main():
    base = open(os.path.join(b.ROOT, "prm", "mode_I.prm")).read()
    automatic = base + "\nsubsection Path following\n set Control = automatic\nend\n"
    # The opening between cell centres 5 mm below and above the interface.
    cmod = base + ("\nsubsection Path following\n set Control = two-point\n"
                   " subsection Two-point measure\n  set First point = 0.055, 0.095\n"
                   "  set Second point = 0.055, 0.105\n end\nend\n")
    results = {}
    with tempfile.TemporaryDirectory(prefix="ljcz-speed-") as tmp:
        results["displacement_1_rank"] = timed(base, tmp, "np1")
        results["displacement_2_ranks"] = timed(base, tmp, "np2", 2)
        results["automatic_1_rank"] = timed(automatic, tmp, "auto")
        results["two_point_1_rank"] = timed(cmod, tmp, "cmod")

        # Residual history of every step; keep the step with the most iterations near the peak.
        _, _, out = b.run(base + "\nsubsection Nonlinear solver\n set Verbose = true\nend\n", tmp, "verbose")
    histories, current = [], []
    for line in out.splitlines():
        match = re.search(r"iteration (\d+)\s+\|R\| = \S+\s+\|R\|/scale = (\S+)", line)
        if match:
            if match.group(1) == "0" and current:
                histories.append(current)
                current = []
            current.append(float(match.group(2)))
    histories.append(current)
    longest = max(histories[:20], key=len)
    results["residual_history_of_the_longest_step_before_the_peak"] = longest
    rates = [b2 / (a * a) for a, b2 in zip(longest[1:], longest[2:]) if a > 0]
    results["quadratic_rate_constants"] = rates

    rows = [[name, "%.3f" % r["process_seconds"], "%.4f" % r["run_seconds"], r["steps"],
             r["newton_iterations"], "%.2f" % r["iterations_per_step"], "%.7g" % r["peak_traction"],
             "%.2e" % r["energy_balance_error"]] for name, r in results.items() if isinstance(r, dict)]
    print(b.table(["run", "process s (median of 5)", "run s", "steps", "Newton its", "its/step",
                   "peak traction Pa", "energy balance"], rows))
    ratio = results["automatic_1_rank"]["run_seconds"] / results["displacement_1_rank"]["run_seconds"]
    ratio_process = (results["automatic_1_rank"]["process_seconds"] /
                     results["displacement_1_rank"]["process_seconds"])
    results["automatic_over_displacement_run_seconds"] = ratio
    results["automatic_over_displacement_process_seconds"] = ratio_process
    print("automatic / displacement control: %.2f (run), %.2f (process)" % (ratio, ratio_process))
    for clock in ("run", "process"):
        results["two_point_over_displacement_%s_seconds" % clock] = (
            results["two_point_1_rank"][clock + "_seconds"] /
            results["displacement_1_rank"][clock + "_seconds"])
    print("two-point (CMOD) / displacement control: %.2f (run), %.2f (process)"
          % (results["two_point_over_displacement_run_seconds"],
             results["two_point_over_displacement_process_seconds"]))
    print("residual / scale of the longest step:", " ".join("%.1e" % v for v in longest))
    b.write_json("mode_I_speed.json", results)

    plt = b.pyplot()
    if plt:
        figure, axis = plt.subplots(figsize=(5, 4))
        for history in histories[:20]:
            axis.semilogy(range(len(history)), history, "-", color="0.7", lw=0.8)
        axis.semilogy(range(len(longest)), longest, "o-", color="C0", label="longest step")
        axis.axhline(1e-8, color="C3", ls="--", label="tolerance")
        axis.set(xlabel="Newton iteration", ylabel="|R| / force scale",
                 title="Mode I: Newton convergence (first 20 steps)")
        axis.legend()
        b.save_plot(plt, figure, "mode_I_newton_convergence.png")


if __name__ == "__main__":
    main()
