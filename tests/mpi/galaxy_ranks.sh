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
# With the halo as an external potential the stars' energy in it is counted once: the energy
# diagnostics agree with one rank within 3e-14 (they were the stars' external energy apart per
# extra rank before it was counted on rank 0 only).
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
# The halo as an external potential (setup.halo = "static"): the stars' energy in it is counted
# once over the ranks. The energy diagnostics agree with one rank (3 ranks with the live halo,
# 2 with the static one).
ranks 1 "$scene" "${args[@]}" --set setup.halo=static --set run.max_steps=1 --out "$work/s1"
ranks 2 "$scene" "${args[@]}" --set setup.halo=static --set run.max_steps=1 --out "$work/s2"
compare "$work/s1/snapshot_0001.h5" "$work/s2/snapshot_0001.h5" --tol 1e-10
/usr/bin/python3 - "$work" << 'PY'
import sys
import h5py
import numpy as np

work = sys.argv[1]
for a, b in (("r1", "r3"), ("s1", "s2")):
    ea = h5py.File(f"{work}/{a}/timeseries.h5", "r")["diagnostics"]
    eb = h5py.File(f"{work}/{b}/timeseries.h5", "r")["diagnostics"]
    for k in ("energy_kinetic", "energy_potential", "energy_thermal", "energy_total"):
        x, y = ea[k][:], eb[k][:]
        d = np.max(np.abs(x - y)) / np.max(np.abs(x))
        print(f"{a} vs {b}: {k} within {d:.1e}")
        if x.shape != y.shape or not d < 1e-10:
            sys.exit(1)
PY
