#!/usr/bin/env bash
# Golden outputs: proof that a change of structure changes no result. Runs every case of
# tests/golden/cases.txt (each shipped scene at a small size for a few steps, on one thread) and
# compares a hash of every dataset and attribute of the run's last snapshot and time series with
# tests/golden/<case>.txt. Exits non-zero and names every differing object when one changes.
#
# Usage: scripts/golden.sh [--update] [--bin PATH/TO/orbita]
#   --update  rewrite the recorded hashes (say in the commit why they changed)
#   --bin     use this orbita instead of building one; it must come from a Release build
#             configured with -DORBITA_NATIVE=OFF -DORBITA_UNITY=ON (CI passes the test stage's
#             build/orbita)
# The orbita used is built without -march=native (build-golden/), so the hashes are the same on
# every x86-64 machine with Debian 12's compiler and libraries, whatever its vector units.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
update=0
bin=""
while [ $# -gt 0 ]; do
  case "$1" in
    --update) update=1 ;;
    --bin) bin="$2"; shift ;;
    *) echo "golden.sh: unknown option $1" >&2; exit 2 ;;
  esac
  shift
done

if [ -n "$bin" ]; then
  # The recorded hashes are those of a portable optimised build; any other gives other bits.
  cache="$(dirname "$bin")/CMakeCache.txt"
  if [ ! -x "$bin" ] || [ ! -f "$cache" ] ||
     ! grep -q '^ORBITA_NATIVE:BOOL=OFF$' "$cache" ||
     ! grep -q '^ORBITA_UNITY:BOOL=ON$' "$cache" ||
     ! grep -q '^CMAKE_BUILD_TYPE:STRING=Release$' "$cache"; then
    echo "golden.sh: --bin $bin: not an orbita of a Release build with -DORBITA_NATIVE=OFF -DORBITA_UNITY=ON" \
      "(its $cache says otherwise); the recorded hashes are that build's" >&2
    exit 2
  fi
else
  bash "$root/scripts/install-deps.sh"
  # Unity batches as CI's test build: the tree-gravity cases sum in another order without them
  # (GCC vectorises the tree walk's `omp simd` reductions differently across translation units).
  cmake -S "$root" -B "$root/build-golden" -DCMAKE_BUILD_TYPE=Release -DORBITA_NATIVE=OFF \
    -DORBITA_UNITY=ON -DORBITA_WITH_RENDER=OFF -DORBITA_BUILD_TESTS=OFF -DORBITA_BUILD_BENCH=OFF \
    > "$root/build-golden.cmake.log" 2>&1 || { cat "$root/build-golden.cmake.log"; exit 1; }
  cmake --build "$root/build-golden" -j "$(nproc 2>/dev/null || echo 2)" --target orbita
  bin="$root/build-golden/orbita"
fi

work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
failed=0
cases=0
while read -r name scene overrides; do
  case "$name" in ''|'#'*) continue ;; esac
  cases=$((cases + 1))
  args=()
  for o in $overrides; do args+=(--set "$o"); done
  if ! OMP_NUM_THREADS=1 "$bin" run "$root/$scene" --out "$work/$name" --threads 1 "${args[@]}" \
       > "$work/$name.log" 2>&1; then
    echo "golden: $name: the run failed:" >&2
    cat "$work/$name.log" >&2
    failed=1
    continue
  fi
  /usr/bin/python3 "$root/tests/golden/hash_run.py" "$work/$name" > "$work/$name.txt"
  recorded="$root/tests/golden/$name.txt"
  if [ "$update" -eq 1 ]; then
    cp "$work/$name.txt" "$recorded"
  elif [ ! -f "$recorded" ]; then
    echo "golden: $name: no recorded hashes ($recorded); run with --update" >&2
    failed=1
  elif ! diff -q "$recorded" "$work/$name.txt" > /dev/null; then
    echo "golden: $name: outputs differ from $recorded:" >&2
    diff "$recorded" "$work/$name.txt" | grep '^[<>]' | sed 's/^/  /' >&2 || true
    failed=1
  fi
done < "$root/tests/golden/cases.txt"

if [ "$failed" -ne 0 ]; then
  echo "golden: FAILED" >&2
  exit 1
fi
if [ "$update" -eq 1 ]; then
  echo "golden: recorded the hashes of $cases cases in tests/golden/"
else
  echo "golden: all $cases cases give the recorded bytes"
fi
