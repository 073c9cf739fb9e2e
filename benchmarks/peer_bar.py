#!/usr/bin/python3
"""The peer code's bar: ljcz against Akantu 5.0.7's measured wall times (doc/benchmarks.md 1-2).

    /usr/bin/python3 benchmarks/peer_bar.py [--all]

For each mesh 16 x 32 ... 128 x 256 of prm/peer_bar_bilinear.prm: dofs, Newton
iterations, process wall time with the condensed strategy and with the plain sparse
direct solve (MUMPS through Amesos, refactorised every iteration; skipped on 128 x 256
unless --all: about 120 factorisations of 262k dofs), the largest error against the
exact path, the speed-up over the peer's figures, and the condensed-vs-sparse agreement
of every history column. Then the time per Newton iteration of the condensed path for
a fixed interface (16 faces) and a growing bulk, and for a growing interface; and the
same comparison on the Mode-I scene with the LJ law.
Writes results/peer_bar.csv, results/condensed_iteration_cost.csv and results/peer_bar.png.
"""

import csv
import os
import sys
import tempfile

import bench_tools as b

PEER = {16: 3.1, 32: 17.4, 64: 100., 128: 419.}
H, E, K0, STRENGTH, DC = 2., 6., 100., 1., 1.
D0 = STRENGTH / K0


def exact(u):
    if u <= STRENGTH * (H / E + 1. / K0):
        return u / (H / E + 1. / K0)
    return max(STRENGTH * (DC - u) / ((DC - D0) - STRENGTH * H / E), 0.)


def history(output):
    with open(os.path.join(output, "history.csv")) as handle:
        reader = csv.reader(handle)
        header = next(reader)
        return header, [[float(v) for v in row] for row in reader]


def peer_prm(cells_x, cells_y, strategy):
    base = open(os.path.join(b.ROOT, "prm", "peer_bar_bilinear.prm")).read()
    return base + ("\nsubsection Geometry\n set Cells along width = %d\n set Cells along height = %d\nend\n"
                   "subsection Linear solver\n set Strategy = %s\nend\n" % (cells_x, cells_y, strategy))


def agreement(first, second):
    (header, a), (_, c) = first, second
    worst = 0.
    for column, name in enumerate(header):
        if name == "wall_seconds" or len(a) != len(c):
            continue
        scale = max(abs(row[column]) for row in a) or 1.
        worst = max(worst, max(abs(x[column] - y[column]) for x, y in zip(a, c)) / scale)
    return worst if len(a) == len(c) else float("nan")


def iteration_seconds(summary):
    timings = summary["timings"]
    return (timings.get("assembly", 0.) + timings.get("linear solve", 0.)) / \
        max(summary["newton_iterations"], 1)


def main():
    run_all = "--all" in sys.argv
    rows, cost_rows = [], []
    with tempfile.TemporaryDirectory(prefix="ljcz-peer-") as tmp:
        for n in (16, 32, 64, 128):
            condensed, wall_c, _ = b.run(peer_prm(n, 2 * n, "condensed"), tmp, "c%d" % n)
            hist_c = history(os.path.join(tmp, "c%d" % n))
            u, force = hist_c[0].index("displacement"), hist_c[0].index("force")
            error = max(abs(row[force] - exact(row[u])) for row in hist_c[1])
            wall_s, agree, iterations_s = float("nan"), float("nan"), ""
            if n < 128 or run_all:
                sparse, wall_s, _ = b.run(peer_prm(n, 2 * n, "sparse direct"), tmp, "s%d" % n)
                agree = agreement(hist_c, history(os.path.join(tmp, "s%d" % n)))
                iterations_s = sparse["newton_iterations"]
            rows.append([n, 2 * n, condensed["n_dofs"], condensed["newton_iterations"], iterations_s,
                         round(wall_c, 2), round(wall_s, 2), PEER[n], round(PEER[n] / wall_c, 1),
                         "%.1e" % error, "%.1e" % agree])
            cost_rows.append(["width %d" % n, n, 2 * n, condensed["n_dofs"], 8 * n,
                              "%.2e" % iteration_seconds(condensed)])
        # Fixed interface, growing bulk: the cost of an iteration must not follow the bulk.
        for height in (64, 128, 256):
            summary, _, _ = b.run(peer_prm(16, height, "condensed"), tmp, "h%d" % height)
            cost_rows.append(["height %d" % height, 16, height, summary["n_dofs"], 8 * 16,
                              "%.2e" % iteration_seconds(summary)])

        # The Mode-I scene with the LJ law.
        mode_I = []
        base = open(os.path.join(b.ROOT, "prm", "mode_I.prm")).read()
        for cells in ((10, 20), (40, 80)):
            pair = []
            for strategy in ("condensed", "sparse direct"):
                text = base + ("\nsubsection Geometry\n set Cells along width = %d\n set Cells along height = %d\n"
                               "end\nsubsection Linear solver\n set Strategy = %s\nend\n" % (cells + (strategy,)))
                name = "mI%d%s" % (cells[0], strategy[0])
                summary, wall, _ = b.run(text, tmp, name)
                pair.append((summary, wall, history(os.path.join(tmp, name))))
            mode_I.append([cells[0], cells[1], pair[0][0]["n_dofs"], pair[0][0]["newton_iterations"],
                           round(pair[0][1], 2), round(pair[1][1], 2), "%.1e" % agreement(pair[0][2], pair[1][2])])

    header = ["cells_x", "cells_y", "dofs", "newton_its_condensed", "newton_its_sparse", "wall_condensed_s",
              "wall_sparse_s", "peer_wall_s", "speedup_vs_peer", "max_error_vs_exact", "condensed_vs_sparse"]
    print("Peer bar (bilinear, 120 steps, Newton to 1e-10), process wall times on one core:")
    print(b.table(header, rows))
    b.write_csv("peer_bar.csv", header, rows)
    cost_header = ["series", "cells_x", "cells_y", "dofs", "interface_dofs", "seconds_per_newton_iteration"]
    print("\nCondensed path, time per Newton iteration (law, dense capacitance LU, solves):")
    print(b.table(cost_header, cost_rows))
    b.write_csv("condensed_iteration_cost.csv", cost_header, cost_rows)
    mode_header = ["cells_x", "cells_y", "dofs", "newton_its", "wall_condensed_s", "wall_sparse_s",
                   "condensed_vs_sparse"]
    print("\nMode-I scene, LJ law:")
    print(b.table(mode_header, mode_I))
    b.write_csv("mode_I_condensed_vs_sparse.csv", mode_header, mode_I)

    plt = b.pyplot()
    if plt:
        figure, axis = plt.subplots(figsize=(5.5, 4))
        dofs = [row[2] for row in rows]
        axis.loglog(dofs, [row[7] for row in rows], "s-", label="peer (Akantu 5.0.7)")
        axis.loglog(dofs, [row[5] for row in rows], "o-", label="ljcz, condensed")
        sparse = [(row[2], row[6]) for row in rows if row[6] == row[6]]
        axis.loglog([d for d, _ in sparse], [w for _, w in sparse], "^-", label="ljcz, sparse direct")
        axis.set(xlabel="dofs (ljcz: DG)", ylabel="wall time [s]", title="Peer bar, 120 steps")
        axis.legend()
        axis.grid(True, which="both", alpha=0.3)
        b.save_plot(plt, figure, "peer_bar.png")


if __name__ == "__main__":
    main()
