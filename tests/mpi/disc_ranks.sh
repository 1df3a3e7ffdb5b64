#!/usr/bin/env bash
# The disc with two planets (4,000 particles, individual steps, the star and planets on
# Wisdom-Holman orbits replicated on every rank, accretion onto them) for one planet orbit on 1,
# 2 and 3 ranks: the same gas particles left (the planet accretes 10) and the same bodies; every
# field within 1e-9 of one rank (measured 4e-11: each rank absorbs its own particles, and the
# bodies' mass, momentum and angular momentum changes are summed over the ranks in rank order).
# Usage: disc_ranks.sh ORBITA SOURCE_DIR WORK_DIR
source "$(dirname "$0")/common.sh"
scene="$src/scenes/disc_two_planets.toml"
orbit=6.283185307179586
args=(--set setup.n_particles=4000 --set run.t_end=$orbit --set output.snapshot_every=$orbit)
for n in 1 2 3; do ranks "$n" "$scene" "${args[@]}" --out "$work/r$n"; done
compare "$work/r1/snapshot_0001.h5" "$work/r2/snapshot_0001.h5" --tol 1e-9
compare "$work/r1/snapshot_0001.h5" "$work/r3/snapshot_0001.h5" --tol 1e-9
