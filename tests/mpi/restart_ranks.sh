#!/usr/bin/env bash
# A checkpoint written by 2 ranks (Sedov, step 10 of 20) continued with --resume on 2 ranks
# (bit for bit the uninterrupted 2-rank run) and on 3 ranks (within 1e-12 of it: another
# decomposition, the round-off of another summation order).
# Usage: restart_ranks.sh ORBITA SOURCE_DIR WORK_DIR
source "$(dirname "$0")/common.sh"
scene="$src/scenes/sedov.toml"
ranks 2 "$scene" --set run.max_steps=20 --set output.snapshot_every=1 --out "$work/whole"
ranks 2 "$scene" --set run.max_steps=10 --set output.snapshot_every=1 --out "$work/half"
cp -r "$work/half" "$work/half3"
ranks 2 "$scene" --set run.max_steps=20 --set output.snapshot_every=1 --out "$work/half" --resume
ranks 3 "$scene" --set run.max_steps=20 --set output.snapshot_every=1 --out "$work/half3" --resume
compare "$work/whole/snapshot_0001.h5" "$work/half/snapshot_0002.h5" --exact
compare "$work/whole/snapshot_0001.h5" "$work/half3/snapshot_0002.h5" --tol 1e-12
