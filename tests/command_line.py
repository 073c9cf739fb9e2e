#!/usr/bin/env python3
"""The command line a new user tries first: --help, no argument, --print-parameters.

Usage: command_line.py <ljcz> <prm directory>

- `ljcz --help` exits 0 and lists every scene the shipped prm files select, without
  loading deal.II (the dynamic loader's own log, LD_DEBUG=files, names no libdeal_II):
  the help is answered by the executable alone;
- `ljcz` without arguments prints the usage on stderr and exits 1;
- `ljcz --print-parameters <scene>` exits 0 for each of these scenes and prints a prm that
  selects the scene, with the field output's schedule (`Output interval = automatic`)
  where the scene writes fields.
"""

import glob
import os
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import ljcz_testing as lt  # noqa: E402

NO_FIELDS = {"material point"}


def shipped_scenes(directory):
    scenes = set()
    for prm in glob.glob(os.path.join(directory, "*.prm")):
        own = lt.parse_prm(open(prm).read())
        if "Scene" in own:
            scenes.add(own["Scene"])
    return sorted(scenes)


def main(ljcz, prm_directory):
    checks = lt.Checks()
    scenes = shipped_scenes(prm_directory)
    checks.check(len(scenes) >= 5, "the shipped prm files select %d scenes" % len(scenes))

    environment = dict(os.environ, LD_DEBUG="files")
    helped = subprocess.run([ljcz, "--help"], capture_output=True, text=True, env=environment,
                            timeout=60)
    checks.check(helped.returncode == 0, "--help exits 0")
    for scene in scenes:
        checks.check("  %s: " % scene in helped.stdout, "--help lists '%s'" % scene)
    loaded = [line for line in helped.stderr.splitlines() if "file=" in line]
    checks.check(loaded and not [line for line in loaded if "libdeal_II" in line],
                 "--help loads no deal.II library (%d loader lines)" % len(loaded))

    bare = lt.run(ljcz, [])
    checks.check(bare.returncode == 1 and "Usage: ljcz" in bare.stderr and not bare.stdout,
                 "no argument: usage on stderr, exit 1 (exit %d)" % bare.returncode)

    for scene in scenes:
        listing = lt.run(ljcz, ["--print-parameters", scene])
        checks.check(listing.returncode == 0, "--print-parameters '%s' exits 0 (%s)"
                     % (scene, listing.stderr.strip()[-200:]))
        own = lt.parse_prm(listing.stdout)
        checks.check(own.get("Scene") == scene, "--print-parameters '%s' selects it" % scene)
        if scene not in NO_FIELDS:
            checks.check(own.get("Output interval") == "automatic",
                         "'%s': Output interval = automatic by default (%s)"
                         % (scene, own.get("Output interval")))
    return checks.report()


if __name__ == "__main__":
    if len(sys.argv) != 3:
        print(__doc__)
        sys.exit(1)
    sys.exit(main(sys.argv[1], sys.argv[2]))
