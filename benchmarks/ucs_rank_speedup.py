#!/usr/bin/python3
"""Uniaxial compression of the cylinder (prm/ucs.prm): what a second core buys.

    /usr/bin/python3 benchmarks/ucs_rank_speedup.py [--size 0.006] [--steps 1]
        [--explicit VELOCITY]

The first --steps steps of prm/ucs.prm at Mesh/Element size = --size (the target: 2 ranks
at least 1.6 times faster than 1 on the 6 mm mesh), three ways on two cores:
- 1 rank, OpenBLAS on one thread (the reference);
- 1 rank, OpenBLAS on two threads (MUMPS' dense kernels on both cores, the default here);
- 2 MPI ranks, one thread each (the mesh distributed, the factorisation shared by MUMPS).
For each: the process's wall time, the run's own (summary.json: without starting up and
meshing), its sections (assembly, linear solve), steps, Newton iterations and rank 0's
factorisations. The speed-up is the reference's run time over the other's, and is a
measure only if the runs took the same steps and iterations (the table shows them).

--explicit VELOCITY: the explicit solver (prm/ucs_explicit.prm's settings, the platen at
VELOCITY m/s), --steps time steps, on 1 rank and on 2 (no BLAS in its steps), the speed-up
that of the time steps (summary.json's timings); the files are named
ucs_rank_speedup_explicit.

Writes results/ucs_rank_speedup.csv and results/ucs_rank_speedup.png (when matplotlib is
available). Run it on an otherwise idle machine: every configuration but the first uses
both cores.
"""

import argparse
import os
import re
import tempfile

import bench_tools as b
from ucs_mesh_study import explicit_settings

CONFIGURATIONS = (("1 rank, 1 thread", 1, "1"), ("1 rank, 2 threads", 1, "2"),
                  ("2 ranks, 1 thread each", 2, "1"))


def prm(size, steps, velocity):
    text = open(os.path.join(b.ROOT, "prm", "ucs.prm")).read()
    text += "\nsubsection Mesh\n set File = %s\n set Element size = %g\nend\n" % (
        os.path.join(b.ROOT, "meshes", "ucs_cylinder.geo"), size)
    if velocity is None:
        text += "subsection Path following\n set Maximum steps = %d\nend\n" % steps
    else:
        text += explicit_settings(velocity, "  set Maximum time steps = %d\n" % steps)
    return text


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--size", type=float, default=0.006)
    parser.add_argument("--steps", type=int, default=1)
    parser.add_argument("--explicit", type=float, metavar="VELOCITY")
    args = parser.parse_args()
    configurations = CONFIGURATIONS[::2] if args.explicit else CONFIGURATIONS
    suffix = "_explicit" if args.explicit else ""

    rows = []
    with tempfile.TemporaryDirectory(prefix="ljcz-ucs-ranks-") as directory:
        for k, (label, ranks, threads) in enumerate(configurations):
            os.environ["OPENBLAS_NUM_THREADS"] = threads
            summary, seconds, stdout = b.run(prm(args.size, args.steps, args.explicit), directory,
                                             "c%d" % k, ranks)
            direct = re.search(r"Sparse system: (\d+) factorisations, (\S+) s", stdout)
            timings = summary["timings"]
            rows.append({"label": label, "ranks": ranks, "threads": int(threads),
                         "dofs": summary["n_dofs"], "steps": summary["steps"],
                         "newton": summary["newton_iterations"],
                         "factorisations": int(direct.group(1)) if direct else 0,
                         "factorisation_seconds": float(direct.group(2)) if direct else 0.,
                         "assembly": timings.get("assembly", 0.),
                         "linear_solve": timings.get("linear solve", 0.),
                         "time_steps": timings.get("time steps", 0.),
                         "run": summary["wall_seconds"], "process": seconds})
            print("%s: %.1f s (run %.1f s), %d steps, %d Newton iterations"
                  % (label, seconds, summary["wall_seconds"], summary["steps"],
                     summary["newton_iterations"]), flush=True)

    # Explicit: the time steps alone (the setup's critical-step estimate is not what scales).
    measure = "time_steps" if args.explicit else "run"
    reference = rows[0][measure]
    header = ["configuration", "ranks", "openblas_threads", "dofs", "steps", "newton_iterations",
              "factorisations", "factorisation_seconds", "assembly_seconds", "linear_solve_seconds",
              "time_steps_seconds", "run_seconds", "process_seconds", "speedup"]
    table = [[r["label"], r["ranks"], r["threads"], r["dofs"], r["steps"], r["newton"],
              r["factorisations"], "%.1f" % r["factorisation_seconds"], "%.1f" % r["assembly"],
              "%.1f" % r["linear_solve"], "%.1f" % r["time_steps"], "%.1f" % r["run"],
              "%.1f" % r["process"],
              "%.2f" % (reference / r[measure])] for r in rows]
    print(b.table(header, table))
    b.write_csv("ucs_rank_speedup%s.csv" % suffix, header, table)

    plt = b.pyplot()
    if plt is not None:
        figure, axis = plt.subplots(figsize=(6, 3.5))
        labels = [r["label"] for r in rows]
        sections = ["linear_solve", "assembly", "time_steps"]
        below = [0.] * len(rows)
        for section in sections:
            axis.bar(labels, [r[section] for r in rows], bottom=below, label=section.replace("_", " "))
            below = [base + r[section] for base, r in zip(below, rows)]
        axis.bar(labels, [r["run"] - base for base, r in zip(below, rows)], bottom=below, label="other")
        axis.set_ylabel("wall time of the run [s]")
        axis.set_title("UCS cylinder, %g mm, first %d %ssteps (%d dofs)"
                       % (args.size * 1e3, args.steps, "time " if args.explicit else "",
                          rows[0]["dofs"]))
        axis.legend()
        b.save_plot(plt, figure, "ucs_rank_speedup%s.png" % suffix)


if __name__ == "__main__":
    main()
