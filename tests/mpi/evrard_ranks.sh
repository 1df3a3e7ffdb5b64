#!/usr/bin/env bash
# Evrard collapse (4,000 particles, individual time steps, tree self-gravity with the grad-h
# term) to t = 0.3 on 1, 2 and 3 ranks: every field within 1e-12 of one rank (measured 2.0e-15
# and 2.6e-15: each rank walks the same global tree), and a 2-rank checkpoint at t = 0.15
# resumed on 3 ranks within 1e-12 of the uninterrupted 2-rank run (2.5e-15). The sphere is cut
# from a close-packed lattice: every rank builds the set-up, and the glass's relaxation
# (~2.5 s of the ~3.4 s of each run) would take most of the test's time.
# Usage: evrard_ranks.sh ORBITA SOURCE_DIR WORK_DIR
source "$(dirname "$0")/common.sh"
scene="$src/scenes/evrard_collapse.toml"
args=(--set setup.n_particles=4000 --set setup.lattice=close_packed --set run.t_end=0.3
  --set output.snapshot_every=0.15)
for n in 1 2 3; do ranks "$n" "$scene" "${args[@]}" --out "$work/r$n"; done
compare "$work/r1/snapshot_0002.h5" "$work/r2/snapshot_0002.h5" --tol 1e-12
compare "$work/r1/snapshot_0002.h5" "$work/r3/snapshot_0002.h5" --tol 1e-12
ranks 2 "$scene" "${args[@]}" --set run.max_steps=1 --out "$work/half"
ranks 3 "$scene" "${args[@]}" --out "$work/half" --resume
compare "$work/r2/snapshot_0002.h5" "$work/half/snapshot_0002.h5" --tol 1e-12
