#!/usr/bin/env bash
# Builds the `sanitize` preset of CMakePresets.json (AddressSanitizer + UndefinedBehaviorSanitizer,
# with LeakSanitizer at exit, in build-sanitize/) and runs its reduced test set: the tests labelled
# `sanitize` (tests/CMakeLists.txt), every component in a few minutes. Exits non-zero on any
# sanitizer report or test failure.
# Usage: scripts/sanitize.sh [--full]   (--full runs every test of the suite instead)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
preset=sanitize
if [ "${1:-}" = "--full" ]; then preset=sanitize-full; fi
bash scripts/install-deps.sh
cmake --preset sanitize > build-sanitize.cmake.log 2>&1 || { cat build-sanitize.cmake.log; exit 1; }
jobs="$(nproc 2>/dev/null || echo 2)"
cmake --build --preset sanitize -j "$jobs"
# Every test named in tests/sanitize_tests.cmake must exist, or the set would shrink unnoticed.
listed="$(grep -c '^  \[=\[' tests/sanitize_tests.cmake)"
# ...and the fuzz corpora, labelled where they are registered (see sanitize_tests.cmake).
fuzz="$(ctest --test-dir build-sanitize -N -L fuzz | sed -n 's/^Total Tests: //p')"
listed=$((listed + fuzz))
labelled="$(ctest --preset sanitize -N | sed -n 's/^Total Tests: //p')"
if [ "$listed" != "$labelled" ]; then
  echo "sanitize: tests/sanitize_tests.cmake names $listed tests but only $labelled exist" >&2
  exit 1
fi
unset DISPLAY
ctest --preset "$preset" -j "$jobs"
