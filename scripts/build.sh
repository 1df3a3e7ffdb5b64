#!/usr/bin/env bash
# Installs what is missing (Debian packages), then configures and builds Orbita in build/.
# Usage: scripts/build.sh [TARGET ...]   (default: everything, tests and benchmarks included)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bash "$root/scripts/install-deps.sh"
jobs="$(nproc 2>/dev/null || echo 2)"
cmake -S "$root" -B "$root/build" -DCMAKE_BUILD_TYPE=Release > "$root/build.cmake.log" 2>&1 ||
  { cat "$root/build.cmake.log"; exit 1; }
targets=()
for t in "$@"; do targets+=(--target "$t"); done
cmake --build "$root/build" -j "$jobs" "${targets[@]}"
