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
- the process zone at the peak is a part of the ligament.
"""

import os
import sys
import tempfile

import ljcz_testing as t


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
    return checks.report()


if __name__ == "__main__":
    sys.exit(main())
