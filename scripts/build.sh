#!/usr/bin/env bash
# Configure (Release) and build ljcz in build/, installing missing packages first.
#   bash scripts/build.sh            every target (ljcz, tests, benchmarks)
#   bash scripts/build.sh ljcz       only these targets
set -euo pipefail
top="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bash "$top/scripts/install-dependencies.sh"
cmake -S "$top" -B "$top/build" -DCMAKE_BUILD_TYPE=Release
targets=()
for target in "$@"; do
  targets+=(--target "$target")
done
cmake --build "$top/build" -j "$(nproc)" "${targets[@]}"
