#!/usr/bin/env bash
# Sedov (32^3, adaptive h) on 1, 2 and 3 ranks, global steps (20 steps) and individual steps (to
# t = 0.01: one block of 30 substeps): the same particles, ids and mass exactly, every field
# within 1e-12 relative (measured: ~5e-15 and ~2e-14, the round-off of summing each density and
# force over neighbours in another order), and two runs on 2 ranks write the same bytes; a 3-rank
# run whose cut follows the measured speeds agrees as well.
# Usage: sedov_ranks.sh ORBITA SOURCE_DIR WORK_DIR
source "$(dirname "$0")/common.sh"
scene="$src/scenes/sedov.toml"
args=(--set run.max_steps=20 --set output.snapshot_every=1)
for n in 1 2 3; do ranks "$n" "$scene" "${args[@]}" --out "$work/r$n"; done
# The same run on 2 ranks again, into the same directory (the resolved scene names it): the
# same bytes in every file of each output (the joined file and both parts).
mv "$work/r2" "$work/r2first"
ranks 2 "$scene" "${args[@]}" --out "$work/r2"
for f in snapshot_0001.h5 snapdir_0001/snapshot_0001.0.h5 snapdir_0001/snapshot_0001.1.h5; do
  cmp "$work/r2first/$f" "$work/r2/$f"
done
echo "2 ranks twice: identical bytes in snapshot_0001.h5 and its 2 parts"
compare "$work/r1/snapshot_0001.h5" "$work/r2/snapshot_0001.h5" --tol 1e-12
compare "$work/r1/snapshot_0001.h5" "$work/r3/snapshot_0001.h5" --tol 1e-12
# [parallel] balance = "measured" with a threshold so small that every measured difference
# between the ranks' speeds moves the cut (particles migrate at nearly every evaluation): the
# same answer as 1 rank, and the run says how many new cuts it made (at least one).
ranks 3 "$scene" "${args[@]}" --set parallel.balance=measured \
  --set parallel.rebalance_threshold=1e-9 --out "$work/m3" | tee "$work/m3.txt"
grep -Eq "balance by measured speed: [1-9][0-9]* new cut" "$work/m3.txt"
compare "$work/r1/snapshot_0001.h5" "$work/m3/snapshot_0001.h5" --tol 1e-12
ind=(--set integrator.individual_timesteps=true --set run.t_end=0.01 --set output.snapshot_every=1)
for n in 1 2 3; do ranks "$n" "$scene" "${ind[@]}" --out "$work/ind$n"; done
compare "$work/ind1/snapshot_0001.h5" "$work/ind2/snapshot_0001.h5" --tol 1e-12
compare "$work/ind1/snapshot_0001.h5" "$work/ind3/snapshot_0001.h5" --tol 1e-12
# 2D, periodic, quintic kernel, Cullen-Dehnen switch, shear flows at +-0.5 carrying particles
# across rank borders (tens migrate per step): 1 against 3 ranks within 1e-10 (measured 3e-11 in
# the accelerations, which are small differences of pressure terms; positions, density and h
# agree to 1e-14).
kh="$src/scenes/kelvin_helmholtz.toml"
ranks 1 "$kh" "${args[@]}" --out "$work/kh1"
ranks 3 "$kh" "${args[@]}" --out "$work/kh3"
compare "$work/kh1/snapshot_0001.h5" "$work/kh3/snapshot_0001.h5" --tol 1e-10
