#!/usr/bin/env bash
# Installs what is missing (Debian packages), then configures Orbita in build/ with the `release`
# preset of CMakePresets.json and builds it.
# Usage: scripts/build.sh [-DVAR=VALUE ...] [TARGET ...]
#   -D...   extra CMake cache settings (scripts/test.sh passes -DORBITA_WERROR=ON); kept in the
#           cache for later runs
#   TARGET  what to build (default: everything, tests and benchmarks included)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bash "$root/scripts/install-deps.sh"
jobs="$(nproc 2>/dev/null || echo 2)"
settings=()
targets=()
for a in "$@"; do
  case "$a" in
    -D*) settings+=("$a") ;;
    *) targets+=(--target "$a") ;;
  esac
done
(cd "$root" && cmake --preset release "${settings[@]}") > "$root/build.cmake.log" 2>&1 ||
  { cat "$root/build.cmake.log"; exit 1; }
cmake --build "$root/build" -j "$jobs" "${targets[@]}"
