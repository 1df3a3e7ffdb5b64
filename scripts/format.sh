#!/usr/bin/env bash
# Checks that every tracked C++ file (git ls-files '*.cpp' '*.hpp') is formatted by clang-format 14
# with the repository's .clang-format. Exits non-zero and names the offending lines otherwise.
# Usage: scripts/format.sh [--fix]   (--fix rewrites the files in place instead)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
if ! command -v clang-format-14 > /dev/null; then bash scripts/install-deps.sh; fi
mode=(--dry-run -Werror)
if [ "${1:-}" = "--fix" ]; then mode=(-i); fi
count="$(git ls-files '*.cpp' '*.hpp' | wc -l)"
git ls-files -z '*.cpp' '*.hpp' | xargs -0 -r clang-format-14 --style=file "${mode[@]}"
echo "format: $count C++ files formatted as .clang-format says"
