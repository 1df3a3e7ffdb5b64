#!/usr/bin/env bash
# What cannot run on several ranks yet is refused by name, with exit code 2 from every rank's
# mpirun, before any output: an N-body scene, and collisionless particles (the disc galaxy's stars
# and dark matter) with locally essential trees (they run with the replicated tree).
# Usage: refusals.sh ORBITA SOURCE_DIR WORK_DIR
source "$(dirname "$0")/common.sh"
expect_refusal() {  # scene words [--set ...]
  local scene="$1" words="$2" code=0
  shift 2
  mpirun --allow-run-as-root --oversubscribe -np 2 -x OMP_NUM_THREADS=1 "$orbita" run \
    "$src/scenes/$scene.toml" "$@" --out "$work/$scene" > "$work/$scene.log" 2>&1 || code=$?
  if [ "$code" -ne 2 ] || ! grep -q "$words" "$work/$scene.log"; then
    echo "FAIL: $scene on 2 ranks: exit $code (expected 2) and no '$words' in:"
    cat "$work/$scene.log"
    return 1
  fi
  echo "$scene refused: $(grep -m1 "$words" "$work/$scene.log")"
}
expect_refusal outer_solar_system "run on one rank"
expect_refusal disc_galaxy "collisionless particles.*essential" --set gravity.across_ranks=essential
