#!/usr/bin/python3
"""Mode-I tension: error against run time over meshes and step sizes (issue: DG solver).

    /usr/bin/python3 benchmarks/mode_I_error_vs_time.py

Runs prm/mode_I.prm on 3 meshes x 3 maximum increments (plus a fine reference) and
reports, against the process wall time:
- the peak traction error against the converged reference (finest mesh, smallest steps)
  and against sigma_t (the theory, which the clamped grips keep 0.18 % away);
- the energy error: the relative energy balance error of the run (external work against
  stored + dissipated), and the cohesive dissipation against G_I x area.
Writes results/mode_I_error_vs_time.csv and .png.
"""

import os
import tempfile

import bench_tools as b

MESHES = [(10, 20), (20, 40), (40, 80)]
INCREMENTS = [4e-5, 2e-5, 1e-5]
REFERENCE = ((80, 160), 5e-6)


def prm(mesh, increment):
    base = open(os.path.join(b.ROOT, "prm", "mode_I.prm")).read()
    return base + ("\nsubsection Geometry\n set Cells along width = %d\n set Cells along height = %d\nend\n"
                   "subsection Path following\n set Maximum increment = %g\n set Initial increment = %g\nend\n"
                   % (mesh[0], mesh[1], increment, min(1e-6, increment)))


def main():
    with tempfile.TemporaryDirectory(prefix="ljcz-bench-") as tmp:
        reference, _, _ = b.run(prm(*REFERENCE), tmp, "reference")
        peak_ref = reference["peak_traction"]
        rows = []
        for mesh in MESHES:
            for increment in INCREMENTS:
                summary, wall, _ = b.run(prm(mesh, increment), tmp, "m%d-%g" % (mesh[0], increment))
                figures = summary["figures"]
                rows.append([mesh[0], mesh[1], summary["n_dofs"], increment, summary["steps"],
                             summary["newton_iterations"], round(wall, 3), summary["wall_seconds"],
                             abs(summary["peak_traction"] - peak_ref) / peak_ref,
                             figures["peak_traction"]["relative_error"],
                             summary["energy_balance_error"],
                             figures["dissipation_cohesive"]["relative_error"]])
    header = ["cells_x", "cells_y", "dofs", "max_increment_m", "steps", "newton_iterations",
              "process_seconds", "run_seconds", "peak_error_vs_reference", "peak_error_vs_sigma_t",
              "energy_balance_error", "dissipation_error_vs_GI_area"]
    print("reference: %dx%d cells, max increment %g m: peak traction %.7g Pa"
          % (REFERENCE[0][0], REFERENCE[0][1], REFERENCE[1], peak_ref))
    print(b.table(header, [[("%.3g" % v) if isinstance(v, float) else v for v in row] for row in rows]))
    b.write_csv("mode_I_error_vs_time.csv", header, rows)

    plt = b.pyplot()
    if plt:
        figure, axes = plt.subplots(1, 2, figsize=(11, 4))
        for mesh in MESHES:
            chosen = [row for row in rows if row[0] == mesh[0]]
            times = [row[7] for row in chosen]
            axes[0].loglog(times, [max(row[8], 1e-12) for row in chosen], "o-", label="%dx%d" % mesh)
            axes[1].loglog(times, [max(row[10], 1e-12) for row in chosen], "o-", label="%dx%d" % mesh)
        axes[0].set(xlabel="run wall time [s] (setup, steps, output; no process start)", ylabel="peak traction error vs reference",
                    title="Mode I: peak error")
        axes[1].set(xlabel="run wall time [s] (setup, steps, output; no process start)", ylabel="energy balance error", title="Mode I: energy error")
        for axis in axes:
            axis.legend(title="mesh (points: max increment 4e-5, 2e-5, 1e-5 m)")
            axis.grid(True, which="both", alpha=0.3)
        b.save_plot(plt, figure, "mode_I_error_vs_time.png")


if __name__ == "__main__":
    main()
