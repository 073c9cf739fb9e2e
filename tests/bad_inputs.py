#!/usr/bin/env python3
"""Bad inputs stop ljcz before any work (doc/outputs.md, "Errors"; doc/lj-cohesive-law.md section 10).

Usage: bad_inputs.py <path to the ljcz executable> <repository root>

For every case a small prm file is written into a temporary directory and run. Expected:
exit code != 0; stderr is exactly one line that names the entry and contains the offending
value; the output directory named in the prm was not created. One good case must run
(exit 0) and write law.csv and summary.json. Python 3 standard library only.
"""

import os
import re
import sys
import tempfile

import ljcz_testing as t

# A gmsh block 0.1 x 0.2 m of two cells, split at y = 0.07: no face at the default Interface
# height 0.1, so no cohesive face.
MESH_WITHOUT_INTERFACE = """$MeshFormat
2.2 0 8
$EndMeshFormat
$Nodes
6
1 0 0 0
2 0.1 0 0
3 0 0.07 0
4 0.1 0.07 0
5 0 0.2 0
6 0.1 0.2 0
$EndNodes
$Elements
2
1 3 2 0 1 1 2 4 3
2 3 2 0 1 3 4 6 5
$EndElements
"""

NUMBER = re.compile(r"(?<![\w.])[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?(?![\w.])")


def make_mode_I_prm(output, geometry, measure, extra=""):
    """A Mode-I tension prm: `geometry` entries go into subsection Geometry, `measure` entries
    into Path following/Two-point measure (with Control = two-point when there are any),
    `extra` lines at the top level."""
    lines = ["set Scene = mode I tension", "set Output directory = " + output, extra,
             "subsection Geometry"]
    for key, value in geometry.items():
        lines.append("  set %s = %s" % (key, value))
    lines.append("end")
    if measure is not None:
        lines += ["subsection Path following", "  set Control = two-point",
                  "  subsection Two-point measure"]
        lines += ["    set %s = %s" % item for item in measure.items()]
        lines += ["  end", "end"]
    lines.append(extra)
    return "\n".join(lines) + "\n"


def make_prm(output, lj=None, model="lennard-jones", path="0,0; 1e-4,0", extra="", scene=True,
             mode_I=None, measure=None, mesh=None):
    """A material-point prm: `lj` entries go into subsection Lennard-Jones. With `mode_I`
    (Geometry entries), `measure` and `extra`, a Mode-I tension prm instead; with `mesh`
    (the arguments of make_mesh_prm), a scene 'mesh' prm."""
    if mesh is not None:
        return make_mesh_prm(output, **mesh)
    if mode_I is not None:
        return make_mode_I_prm(output, mode_I, measure, extra)
    lines = []
    if scene:
        lines.append("set Scene = material point")
    lines.append("set Output directory = " + output)
    lines.append(extra)
    lines.append("subsection Cohesive law")
    lines.append("  set Model = " + model)
    lines.append("  subsection Lennard-Jones")
    for key, value in (lj or {}).items():
        lines.append("    set %s = %s" % (key, value))
    lines.append("  end")
    lines.append("end")
    lines.append("subsection Material point")
    lines.append("  set Path = " + path)
    lines.append("  set Substeps = 10")
    lines.append("end")
    return "\n".join(lines) + "\n"


MESH_PRM = """set Scene = mesh
set Output directory = {output}
subsection Mesh
  set File = {mesh}
  set Cohesive interfaces = {interfaces}
end
subsection Boundary condition 1
  set Name       = {bottom}
  set Components = {components}
  set Value      = 0, 0
end
subsection Boundary condition 2
  set Name       = top
  set Components = x, y
  set Value      = {top_value}
  set Load       = grip
end
subsection Stage 1
  set Load = grip
end
"""

# Tiny meshes that gmsh would never write (format 2.2: tag type n_tags physical entity nodes).
NODES = "$Nodes\n5\n1 0 0 0\n2 1 0 0\n3 1 1 0\n4 0 1 0\n5 0.5 0 0\n$EndNodes\n"
BAD_MESHES = {
    "mixed.msh": "$Elements\n2\n1 3 2 1 1 1 2 3 4\n2 2 2 1 1 2 5 3\n$EndElements\n",
    "inverted.msh": "$Elements\n2\n1 2 2 1 1 1 2 3\n2 2 2 1 1 1 4 3\n$EndElements\n",
    "degenerate.msh": "$Elements\n2\n1 2 2 1 1 1 2 3\n2 2 2 1 1 1 5 2\n$EndElements\n",
    "garbage.msh": None,
}


def make_mesh_prm(output, mesh, interfaces="interface", bottom="bottom", components="x, y",
                  top_value="0, 1", extra=""):
    """A scene 'mesh' prm on `mesh`, the Mode-I block's groups by default, and `extra`."""
    return MESH_PRM.format(output=output, mesh=mesh, interfaces=interfaces, bottom=bottom,
                           components=components, top_value=top_value) + extra


def contains_value(line, value):
    """The value as written, or (for numbers) a number token in the line equal to it."""
    try:
        number = float(value)
    except ValueError:
        return value in line
    return any(float(token) == number for token in NUMBER.findall(line))


STABILISED = "subsection Path following\n set Viscous stabilisation = 10\n set Control = displacement\nend\n"


def main():
    if len(sys.argv) != 3:
        print(__doc__)
        return 2
    ljcz = os.path.abspath(sys.argv[1])
    block = os.path.join(os.path.abspath(sys.argv[2]), "meshes", "mode_I_block.msh")
    block_geo = os.path.join(os.path.abspath(sys.argv[2]), "meshes", "mode_I_block.geo")
    failures = []

    # (case, prm keyword arguments, entry names the line must contain, offending value)
    # For an unknown entry the offending value is the entry name itself (a name has no valid value).
    cases = [
        ("sigma_t = 0", dict(lj={"Tensile strength": "0"}), ["Tensile strength"], "0"),
        ("sigma_t = -1", dict(lj={"Tensile strength": "-1"}), ["Tensile strength"], "-1"),
        ("G_I = 0", dict(lj={"Mode I fracture energy": "0"}), ["Mode I fracture energy"], "0"),
        ("G_I = -100", dict(lj={"Mode I fracture energy": "-100"}), ["Mode I fracture energy"], "-100"),
        ("G_II = 0", dict(lj={"Mode II fracture energy": "0"}), ["Mode II fracture energy"], "0"),
        ("G_II = -1000", dict(lj={"Mode II fracture energy": "-1000"}), ["Mode II fracture energy"], "-1000"),
        ("G_II and Shear strength",
         dict(lj={"Mode II fracture energy": "2000", "Shear strength": "500000"}),
         ["Shear strength", "Mode II fracture energy"], "500000"),
        ("unknown law (Model = linear)", dict(model="linear"), ["Model"], "linear"),
        ("Friction angle = 90", dict(lj={"Friction angle": "90"}), ["Friction angle"], "90"),
        ("Friction angle = 95", dict(lj={"Friction angle": "95"}), ["Friction angle"], "95"),
        ("Path, odd number of values", dict(path="0,0; 1e-4"), ["Path"], "0,0; 1e-4"),
        ("Path, letters", dict(path="0,0; 1e-4,abc"), ["Path"], "0,0; 1e-4,abc"),
        ("Path, a single point", dict(path="0,0"), ["Path"], "0,0"),
        ("unknown entry", dict(extra="set Bogus entry = 7"), ["Bogus entry"], "Bogus entry"),
        ("unknown entry in a subsection (typo)",
         dict(lj={"Tensile strenght": "1e6"}), ["Tensile strenght"], "Tensile strenght"),
        ("Scene not set", dict(scene=False), ["Scene"], "not set"),
        # Scene inputs (Mode-I tension).
        ("missing mesh file", dict(mode_I={"Mesh file": "no-such-mesh.msh"}), ["Mesh file"],
         "no-such-mesh.msh"),
        ("interface above the body", dict(mode_I={"Interface height": "0.3"}), ["Interface height"],
         "0.3"),
        ("interface on the boundary", dict(mode_I={"Interface height": "0"}), ["Interface height"],
         "0"),
        ("interface off the mesh lines", dict(mode_I={"Interface height": "0.1037"}),
         ["Interface height"], "0.1037"),
        # Nothing to test (and G x area = 0 to compare the dissipation with).
        ("mesh file without a face at the interface", dict(mode_I={"Mesh file": "no-interface.msh"}),
         ["Interface height", "Mesh file"], "0.1"),
        ("negative thickness", dict(mode_I={"Thickness": "-1"}), ["Thickness"], "-1"),
        ("two-point control without points", dict(mode_I={}, measure={}), ["First point"],
         "Control = two-point"),
        ("measure point with 3 coordinates in 2D",
         dict(mode_I={}, measure={"First point": "0.05, 0.09, 0.5", "Second point": "0.05, 0.11"}),
         ["First point"], "0.5"),
        ("Output interval, a word", dict(mode_I={}, extra="set Output interval = often"),
         ["Output interval"], "often"),
        ("Output interval, negative", dict(mode_I={}, extra="set Output interval = -5"),
         ["Output interval"], "-5"),
        ("Force change above 1",
         dict(mode_I={}, extra="subsection Field output\n set Force change = 2\nend"),
         ["Force change"], "2"),
        ("measure point outside the body",
         dict(mode_I={}, measure={"First point": "0.05, 0.09", "Second point": "0.05, 0.37"}),
         ["Second point"], "0.37"),
        # Scene mesh (its meshes are written below into the temporary directory).
        ("mesh: missing mesh file", dict(mesh=dict(mesh="no-such-mesh.msh")), ["Mesh/File"],
         "no-such-mesh.msh"),
        ("mesh: unreadable mesh file", dict(mesh=dict(mesh="garbage.msh")), ["Mesh/File"],
         "garbage.msh"),
        ("mesh: physical name not in the mesh (lists its names)",
         dict(mesh=dict(mesh=block, bottom="bottm")), ["Boundary condition 1/Name", "interface"],
         "bottm"),
        ("mesh: interface name that is a boundary", dict(mesh=dict(mesh=block, interfaces="top")),
         ["Mesh/Cohesive interfaces"], "top"),
        ("mesh: boundary condition on an interior name",
         dict(mesh=dict(mesh=block, bottom="interface")), ["Boundary condition 1/Name"],
         "interface"),
        ("mesh: boundary condition on a region", dict(mesh=dict(mesh=block, bottom="block")),
         ["Boundary condition 1/Name"], "block"),
        ("mesh: z component in a 2D mesh", dict(mesh=dict(mesh=block, components="x, z")),
         ["Boundary condition 1/Components"], "x, z"),
        ("mesh: a 3D load on a 2D boundary", dict(mesh=dict(mesh=block, top_value="0, 1, 1")),
         ["Boundary condition 2/Value"], "0, 1, 1"),
        ("mesh: a loading axis of zeros",
         dict(mesh=dict(mesh=block, extra="subsection Specimen\n set Loading axis = 0, 0\nend\n")),
         ["Specimen/Loading axis"], "0, 0"),
        ("mesh: a 3D loading axis on a 2D mesh",
         dict(mesh=dict(mesh=block, extra="subsection Specimen\n set Loading axis = 0, 1, 0\nend\n")),
         ["Specimen/Loading axis"], "0, 1, 0"),
        ("mesh: mixed cell types", dict(mesh=dict(mesh="mixed.msh", interfaces="")),
         ["Mesh/File"], "mixed.msh"),
        ("mesh: inverted cell", dict(mesh=dict(mesh="inverted.msh", interfaces="")),
         ["Mesh/File"], "inverted.msh"),
        ("mesh: degenerate cell", dict(mesh=dict(mesh="degenerate.msh", interfaces="")),
         ["Mesh/File"], "degenerate.msh"),
        # The explicit solver's inputs (Mode-I tension).
        ("explicit without density",
         dict(mode_I={}, extra="subsection Elastic material\n set Density = 0\nend\n"
              "subsection Solver\n set Type = explicit\nend"), ["Density"], "0"),
        ("local damping coefficient 1",
         dict(mode_I={}, extra="subsection Solver\n set Type = explicit\n subsection Explicit\n"
              "  set Damping coefficient = 1\n end\nend"), ["Damping coefficient"], "1"),
        ("factorisation reuse with the iterative strategy",
         dict(mode_I={}, extra="subsection Linear solver\n set Strategy = sparse iterative\n"
              " set Factorisation reuse = 20\nend"),
         ["Linear solver/Strategy", "Factorisation reuse"], "sparse iterative"),
        # Viscous stabilisation: displacement steps of the sparse system, with a mass.
        ("stabilisation under arc-length control",
         dict(mode_I={}, extra="subsection Path following\n set Viscous stabilisation = 10\n"
              " set Control = automatic\nend"), ["Viscous stabilisation", "Control"], "10"),
        ("stabilisation with the condensed strategy",
         dict(mode_I={}, extra=STABILISED + "subsection Linear solver\n set Strategy = condensed\nend"),
         ["Linear solver/Strategy", "Viscous stabilisation"], "condensed"),
        ("stabilisation without density",
         dict(mode_I={}, extra=STABILISED + "subsection Elastic material\n set Density = 0\nend"),
         ["Density", "Viscous stabilisation"], "0"),
        ("stabilisation with the explicit solver",
         dict(mode_I={}, extra=STABILISED + "subsection Solver\n set Type = explicit\nend"),
         ["Viscous stabilisation", "explicit"], "10"),
        ("loading velocity 0",
         dict(mode_I={}, extra="subsection Solver\n set Type = explicit\n subsection Explicit\n"
              "  set Loading velocity = 0\n end\nend"), ["Loading velocity"], "0"),
    ]

    with tempfile.TemporaryDirectory(prefix="ljcz-bad-inputs-") as tmp:
        with open(os.path.join(tmp, "no-interface.msh"), "w") as handle:
            handle.write(MESH_WITHOUT_INTERFACE)
        for name, elements in BAD_MESHES.items():
            with open(os.path.join(tmp, name), "w") as handle:
                handle.write("$MeshFormat\n2.2 0 8\n$EndMeshFormat\n" + NODES + elements
                             if elements else "this is not a mesh\n")
        for number, (name, arguments, entries, value) in enumerate(cases):
            output = os.path.join(tmp, "out-%02d" % number)
            prm = os.path.join(tmp, "case-%02d.prm" % number)
            with open(prm, "w") as handle:
                handle.write(make_prm(output, **arguments))
            result = t.run(ljcz, prm, timeout=120, cwd=tmp)
            lines = result.stderr.splitlines()
            problems = []
            if result.returncode == 0:
                problems.append("exit code 0")
            if len(lines) != 1:
                problems.append("stderr has %d lines, expected 1" % len(lines))
            line = result.stderr.strip()
            for entry in entries:
                if entry not in line:
                    problems.append("entry name '%s' missing" % entry)
            if not contains_value(line, value):
                problems.append("offending value '%s' missing" % value)
            if os.path.exists(output):
                problems.append("output directory was created")
            report(name, result, problems, failures)

        # Missing prm file: nothing may be created at all.
        missing = os.path.join(tmp, "no-such-file.prm")
        before = set(os.listdir(tmp))
        result = t.run(ljcz, missing, timeout=120, cwd=tmp)
        problems = []
        if result.returncode == 0:
            problems.append("exit code 0")
        if len(result.stderr.splitlines()) != 1:
            problems.append("stderr has %d lines, expected 1" % len(result.stderr.splitlines()))
        if "parameter file" not in result.stderr or missing not in result.stderr:
            problems.append("entry ('parameter file') or value (the file name) missing")
        if set(os.listdir(tmp)) != before:
            problems.append("files were created: %s" % sorted(set(os.listdir(tmp)) - before))
        report("missing prm file", result, problems, failures)

        # A .geo without gmsh on the PATH: a PATH of everything else (the MPI runtime starts
        # helpers from it).
        bin_without_gmsh = os.path.join(tmp, "bin")
        os.mkdir(bin_without_gmsh)
        for directory in os.environ.get("PATH", "").split(os.pathsep):
            if os.path.isdir(directory):
                for name in os.listdir(directory):
                    link = os.path.join(bin_without_gmsh, name)
                    if name != "gmsh" and not os.path.lexists(link):
                        os.symlink(os.path.join(directory, name), link)
        output = os.path.join(tmp, "out-no-gmsh")
        prm = os.path.join(tmp, "no-gmsh.prm")
        with open(prm, "w") as handle:
            handle.write(make_mesh_prm(output, block_geo))
        result = t.run(ljcz, prm, timeout=120, cwd=tmp, path=bin_without_gmsh)
        problems = []
        if result.returncode == 0:
            problems.append("exit code 0")
        if len(result.stderr.splitlines()) != 1:
            problems.append("stderr has %d lines, expected 1" % len(result.stderr.splitlines()))
        if "Mesh/File" not in result.stderr or block_geo not in result.stderr or "gmsh" not in result.stderr:
            problems.append("entry (Mesh/File), value (the .geo) or 'gmsh' missing")
        if os.path.exists(output):
            problems.append("output directory was created")
        report(".geo without gmsh on the PATH", result, problems, failures)

        # A good input runs and writes its outputs.
        output = os.path.join(tmp, "out-good")
        prm = os.path.join(tmp, "good.prm")
        with open(prm, "w") as handle:
            handle.write(make_prm(output, lj={"Tensile strength": "2e6", "Shear strength": "1e6"}))
        result = t.run(ljcz, prm, timeout=120, cwd=tmp)
        problems = []
        if result.returncode != 0:
            problems.append("exit code %d" % result.returncode)
        for name in ("law.csv", "summary.json"):
            if not os.path.isfile(os.path.join(output, name)):
                problems.append(name + " missing")
        if result.stderr.strip():
            problems.append("unexpected stderr")
        report("good input", result, problems, failures)

    print("%d cases failed" % len(failures) if failures else "all cases passed")
    return 1 if failures else 0


def report(name, result, problems, failures):
    if problems:
        failures.append(name)
        print("FAILED %s: %s\n    exit %d, stderr: %r" % (name, "; ".join(problems), result.returncode, result.stderr))
    else:
        print("ok     %-40s exit %d: %s" % (name, result.returncode, result.stderr.strip()))


if __name__ == "__main__":
    sys.exit(main())
