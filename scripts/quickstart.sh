#!/usr/bin/env bash
# First command of the README: install what is missing, build ljcz (only the program; the
# test command builds the tests), run the default scene and draw its curves.
#   bash scripts/quickstart.sh [file.prm]
set -euo pipefail
top="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bash "$top/scripts/build.sh" ljcz
cd "$top"
scene="${1:-prm/mode_I.prm}"
# Exit status 2 (stopped early) still leaves the converged steps to draw.
status=0
./build/ljcz "$scene" || status=$?
[ "$status" -le 2 ] || exit "$status"
[ "$status" -ne 1 ] || exit 1

# The run's directory: the prm's last 'Output directory' (a later set wins), else
# output/<scene> with spaces as dashes, as ljcz chooses it.
output=$(sed -n 's/^[[:space:]]*set[[:space:]]\{1,\}Output directory[[:space:]]*=[[:space:]]*\([^#]*[^#[:space:]]\).*/\1/p' "$scene" | tail -1)
if [ -z "$output" ]; then
  name=$(sed -n 's/^[[:space:]]*set[[:space:]]\{1,\}Scene[[:space:]]*=[[:space:]]*\([^#]*[^#[:space:]]\).*/\1/p' "$scene" | tail -1)
  output="output/${name// /-}"
fi
# Debian's matplotlib belongs to its own Python (a pyenv or venv python3 may lack it).
python=python3
[ -x /usr/bin/python3 ] && python=/usr/bin/python3
"$python" scripts/plot.py "$output"
for png in load_displacement mohr_coulomb traction_separation; do
  if [ -f "$output/$png.png" ]; then
    echo "ljcz: the curve: $output/$png.png"
    break
  fi
done
if [ -f "$output/solution.pvd" ]; then
  echo "ljcz: the fields for ParaView, a frame wherever the force or the crack changed: $output/solution.pvd, $output/interface.pvd"
fi
exit "$status"
