#!/usr/bin/env python3
"""Semi-circular bend (prm/scb.prm) on its coarse mesh (meshes/scb_coarse.msh): the run that
a rock engineer's gmsh specimen goes through, checked against statics and energy.

Usage: scene_scb.py <ljcz> <repository root>

References, all from the prm's inputs, the mesh file and the history's own columns:
- statics: the two rollers carry the pin's force between them at every step, and the moment
  balance shares it out: with each force somewhere on its contact (half-widths c from the
  mesh) and the supports at -s and +s, |F_left - F_right| <= F_pin (c_pin + c) / (s - c);
- the work of the pin summed from history.csv (trapezoids of pin force x pin displacement;
  the supports do not move) equals elastic + interface energy + dissipation within the
  path following's energy tolerance;
- the crack starts at the notch tip: the first cohesive point past its peak traction is
  the lowest point of the "ligament" group, within one cell size (Mesh/Element size of
  the coarse mesh: 1 mm);
- past the peak the force falls to under half of it (the crack-mouth opening control
  follows the softening), and the dissipation lies between G_I x the broken area and
  G_I x the whole ligament (a point that broke dissipated G_I; one that softened, less),
  the run taken on to where part of the ligament has broken;
- the process zone at the peak is a part of the ligament;
- the band ("Cohesive interfaces = all in band", Shear stiffness at rest = 1, the automatic
  control), taken through its elastic start only (a full curve costs tens of seconds,
  benchmarks/scb_band.py): Newton converges from the first step (without the stiffness at
  rest the band's triangles have rigid motions), every cohesive face lies inside the box of
  the mesh's "band" nodes and there are more of them than ligament faces, the supports carry
  the pin's force and the energy balances.
"""

import os
import sys
import tempfile

import ljcz_testing as t
import vtk_files


def main():
    ljcz, root = sys.argv[1], sys.argv[2]
    checks = t.Checks()
    mesh = os.path.join(root, "meshes", "scb_coarse.msh")
    with tempfile.TemporaryDirectory(prefix="ljcz-scb-") as tmp:
        prm, output = t.write_prm(os.path.join(root, "prm", "scb.prm"), tmp, "scb",
                                  "subsection Mesh\n set File = %s\nend\n"
                                  "subsection Stage 1\n set Target load factor = 1e-4\nend" % mesh)
        result = t.run(ljcz, prm, cwd=root)
        if not checks.check(result.returncode == 0, "scb: exit %d %s" % (result.returncode, result.stderr.strip())):
            return checks.report()
        inputs = t.Inputs(ljcz, prm)
        law = t.LawInputs(inputs)
        thickness = inputs.number("Mesh/Thickness")
        summary, header, rows = t.read_outputs(output)
        checks.check(summary["converged"] and t.all_finite(rows), "scb: " + summary["message"])

        pin = [abs(f) for f in t.column(header, rows, "pin_force")]
        left = t.column(header, rows, "support_left_force")
        right = t.column(header, rows, "support_right_force")
        peak = max(pin)
        statics = max(abs(l + r - p) for l, r, p in zip(left, right, pin)) / peak
        checks.check(statics <= 1e-8, "supports carry the pin's force: %.2e of the peak (limit 1e-8)" % statics)
        contact = lambda name: [x for x, _, _ in t.gmsh_group_nodes(mesh, name)]
        c_pin = 0.5 * (max(contact("load_pin")) - min(contact("load_pin")))
        c = 0.5 * (max(contact("support_right")) - min(contact("support_right")))
        s = 0.5 * (max(contact("support_right")) + min(contact("support_right")))
        share = max(abs(l - r) / p for l, r, p in zip(left, right, pin) if p > 0.)
        limit = (c_pin + c) / (s - c)
        checks.check(share <= limit, "moment balance: |F_left - F_right| / F_pin = %.2e (limit %.3g)"
                     % (share, limit))

        tolerance = inputs.number("Path following/Energy tolerance")
        balance = t.energy_balance_error(header, rows, [("pin_displacement", "pin_force")])
        checks.check(balance <= tolerance, "energy balance error %.2e (work summed from history; limit %g)"
                     % (balance, tolerance))

        ligament = t.gmsh_group_nodes(mesh, "ligament")
        tip = min(ligament, key=lambda point: point[1])
        top = max(ligament, key=lambda point: point[1])
        size = 1e-3
        start = (summary["figures"]["crack_start_x"]["value"], summary["figures"]["crack_start_y"]["value"])
        distance = ((start[0] - tip[0]) ** 2 + (start[1] - tip[1]) ** 2) ** 0.5
        checks.check(distance <= size, "crack starts at (%.4g, %.4g) m, %.2e m from the notch tip (limit %g)"
                     % (start[0], start[1], distance, size))

        at_peak = pin.index(peak)
        checks.check(at_peak < len(pin) - 1 and min(pin[at_peak:]) < 0.5 * peak,
                     "peak %.4g N at %.4g m, then down to %.4g N" % (peak, rows[at_peak][header.index("pin_displacement")],
                                                                  min(pin[at_peak:])))

        area = (top[1] - tip[1]) * thickness
        crack = t.column(header, rows, "crack_ratio")[-1]
        dissipated = t.column(header, rows, "dissipation_cohesive")[-1]
        low, high = law.G_I * crack * area, law.G_I * area
        checks.check(low * (1. - 1e-9) <= dissipated <= high,
                     "dissipation %.4g J within [G_I x broken area, G_I x ligament] = [%.4g, %.4g] J"
                     % (dissipated, low, high))
        zone = summary["figures"]["fpz_length_at_peak"]["value"]
        checks.check(0. < zone <= top[1] - tip[1], "process zone at the peak %.4g m, a part of the %.4g m ligament"
                     % (zone, top[1] - tip[1]))

        prm, output = t.write_prm(os.path.join(root, "prm", "scb.prm"), tmp, "scb_band",
                                  "subsection Mesh\n set File = %s\n set Cohesive interfaces = all in band\nend\n"
                                  "subsection Cohesive law\n subsection Lennard-Jones\n"
                                  "  set Shear stiffness at rest = 1\n end\nend\n"
                                  "subsection Path following\n set Control = automatic\nend\n"
                                  "subsection Linear solver\n set Direct solver = Amesos_Klu\nend\n"
                                  "subsection Stage 1\n set Target load factor = 4e-6\nend" % mesh)
        result = t.run(ljcz, prm, cwd=root)
        if not checks.check(result.returncode == 0, "band: exit %d %s" % (result.returncode, result.stderr.strip())):
            return checks.report()
        summary, header, rows = t.read_outputs(output)
        checks.check(summary["converged"] and t.all_finite(rows) and "cutting" not in result.stdout,
                     "band: elastic start without cut-backs: " + summary["message"])
        band = t.gmsh_group_nodes(mesh, "band")
        low = [min(point[i] for point in band) for i in (0, 1)]
        high = [max(point[i] for point in band) for i in (0, 1)]
        faces = [midpoint for piece in vtk_files.read_frame(os.path.join(output, "interface-0000.pvtu"))
                 for midpoint in face_midpoints(piece)]
        inside = all(low[i] - 1e-12 <= m[i] <= high[i] + 1e-12 for m in faces for i in (0, 1))
        checks.check(inside and len(faces) > len(ligament),
                     "band: %d cohesive faces (ligament: %d), all inside x in [%.4g, %.4g], y in [%.4g, %.4g] m"
                     % (len(faces), len(ligament) - 1, low[0], high[0], low[1], high[1]))
        pin = [abs(f) for f in t.column(header, rows, "pin_force")]
        left = t.column(header, rows, "support_left_force")
        right = t.column(header, rows, "support_right_force")
        statics = max(abs(l + r - p) for l, r, p in zip(left, right, pin)) / max(pin)
        checks.check(statics <= 1e-8, "band: supports carry the pin's force: %.2e of the largest (limit 1e-8)"
                     % statics)
        balance = t.energy_balance_error(header, rows, [("pin_displacement", "pin_force")])
        checks.check(balance <= tolerance, "band: energy balance error %.2e (limit %g)" % (balance, tolerance))
    return checks.report()


def face_midpoints(piece):
    """Midpoints (x, y) of the cohesive faces of one interface .vtu piece (one cell a face)."""
    points = piece.arrays[("Points", "Points")]
    ends = piece.arrays[("Cells", "connectivity")]
    return [(0.5 * (points[3 * ends[2 * f]] + points[3 * ends[2 * f + 1]]),
             0.5 * (points[3 * ends[2 * f] + 1] + points[3 * ends[2 * f + 1] + 1])) for f in range(piece.n_cells)]


if __name__ == "__main__":
    sys.exit(main())
