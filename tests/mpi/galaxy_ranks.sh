#!/usr/bin/env bash
# Collisionless particles on several ranks: the disc galaxy (scenes/disc_galaxy.toml) at 3,000
# particles (1,800 dark matter, 750 disc and 150 bulge stars, 300 gas), individual steps, tree
# self-gravity over all four kinds. The dark matter and stars are the same on every rank
# (replicated, like the bodies); each rank solves the gravity of a slice of them and the slices
# are gathered in rank order. On 1, 2 and 3 ranks after one step (a block of individual steps):
# the same particles and ids in every group, every field within 1e-10 relative (measured 1.6e-11
# and 9.8e-13: the gas's sources are summed in another order); two runs on 2 ranks give the same
# values; a 2-rank checkpoint resumed on 2 ranks is the uninterrupted run bit for bit, and on 3
# ranks agrees within 1e-10 (measured 2.4e-13). Over more blocks 1 and 2 ranks part: 1.6e-11
# after one block, 1e-9 after three, 1e-2 after eight (120 Myr), ~100x per block, as round-off
# differences flip particles' step bins and the few-thousand-body orbits amplify them.
# Usage: galaxy_ranks.sh ORBITA SOURCE_DIR WORK_DIR
source "$(dirname "$0")/common.sh"
scene="$src/scenes/disc_galaxy.toml"
args=(--set setup.n_particles=3000 --set output.snapshot_every=1000)
for n in 1 2 3; do ranks "$n" "$scene" "${args[@]}" --set run.max_steps=1 --out "$work/r$n"; done
compare "$work/r1/snapshot_0001.h5" "$work/r2/snapshot_0001.h5" --tol 1e-10
compare "$work/r1/snapshot_0001.h5" "$work/r3/snapshot_0001.h5" --tol 1e-10
ranks 2 "$scene" "${args[@]}" --set run.max_steps=1 --out "$work/r2again"
compare "$work/r2/snapshot_0001.h5" "$work/r2again/snapshot_0001.h5" --exact
ranks 2 "$scene" "${args[@]}" --set run.max_steps=2 --out "$work/whole"
cp -r "$work/r2" "$work/half3"
ranks 2 "$scene" "${args[@]}" --set run.max_steps=2 --out "$work/r2" --resume
ranks 3 "$scene" "${args[@]}" --set run.max_steps=2 --out "$work/half3" --resume
compare "$work/whole/snapshot_0001.h5" "$work/r2/snapshot_0002.h5" --exact
compare "$work/whole/snapshot_0001.h5" "$work/half3/snapshot_0002.h5" --tol 1e-10
