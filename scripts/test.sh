#!/usr/bin/env bash
# README command 2: install what is missing, build with warnings as errors, and run the whole test
# suite (ctest). Exits non-zero on any failure.
# Usage: scripts/test.sh [-DVAR=VALUE ...]   (extra CMake settings, passed to scripts/build.sh;
#        CI passes -DORBITA_NATIVE=OFF so that scripts/golden.sh can use the same build/orbita)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bash "$root/scripts/build.sh" -DORBITA_WERROR=ON "$@"
cd "$root/build"
# The image and CLI tests must pass without a display, as on a fresh server.
unset DISPLAY
# Label `manual`: the issue-size physics runs of minutes each (ctest -L manual runs them).
ctest --output-on-failure -j "$(nproc 2>/dev/null || echo 2)" --timeout 900 -LE manual
