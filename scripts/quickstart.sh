#!/usr/bin/env bash
# First command of the README: install what is missing, build, run the default scene.
set -euo pipefail
top="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bash "$top/scripts/build.sh"
cd "$top"
scene="${1:-prm/mode_I.prm}"
./build/ljcz "$scene"
