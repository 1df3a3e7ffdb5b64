#!/usr/bin/env bash
# Self-gravity from locally essential sets ([gravity] across_ranks = "essential"): the Evrard
# collapse (4,000 particles from a close-packed lattice, as in evrard_ranks.sh, tree gravity
# with the grad-h term) on 2 and 3 ranks.
#  - The first accelerations (hydro and gravity) against one rank with direct summation: the
#    median and 99th-percentile relative errors within 1.35x of one rank's tree (the same
#    bound as tests/gravity/test_essential.cpp; measured 0.86-1.06x).
#  - Run to t = 0.3: every field within 2e-2 of one rank's (measured 4.7e-3, in the
#    accelerations; the two trees differ at the tree's accuracy), the energy error within 1e-3
#    (measured 2.5e-4, as on one rank), and two runs on 2 ranks give the same bytes.
# Usage: essential_ranks.sh ORBITA SOURCE_DIR WORK_DIR
source "$(dirname "$0")/common.sh"
scene="$src/scenes/evrard_collapse.toml"
args=(--set setup.n_particles=4000 --set setup.lattice=close_packed --set run.t_end=0.3
  --set output.snapshot_every=0.15)
let=(--set gravity.across_ranks=essential)
ranks 1 "$scene" "${args[@]}" --set run.max_steps=1 --set gravity.method=direct --out "$work/direct"
ranks 1 "$scene" "${args[@]}" --out "$work/r1"
for n in 2 3; do
  ranks "$n" "$scene" "${args[@]}" "${let[@]}" --out "$work/r$n" | tee "$work/r$n.txt"
  compare "$work/r1/snapshot_0002.h5" "$work/r$n/snapshot_0002.h5" --tol 2e-2
  grep -q "locally essential sets" "$work/r$n.txt"
  err="$(sed -n 's/^orbita: max |dE\/E0| = \([0-9.e+-]*\).*/\1/p' "$work/r$n.txt")"
  awk -v e="$err" 'BEGIN { exit !(e < 1e-3) }' || { echo "energy error $err"; exit 1; }
done
# The first snapshot holds the first evaluation's accelerations.
errors="$(/usr/bin/python3 "$src/tests/mpi/force_errors.py" "$work/direct/snapshot_0000.h5" \
  "$work/r1/snapshot_0000.h5" "$work/r2/snapshot_0000.h5" "$work/r3/snapshot_0000.h5")"
echo "median and 99th-percentile force errors (1 rank tree, 2 and 3 ranks essential):"
echo "$errors"
echo "$errors" | awk 'NR == 1 { m = $1; p = $2; next }
  { if ($1 > 1.35 * m || $2 > 1.35 * p) { print "essential forces less accurate than the tree"; bad = 1 } }
  END { exit bad }'
ranks 2 "$scene" "${args[@]}" "${let[@]}" --out "$work/again"
cmp "$work/r2/snapshot_0002.h5" "$work/again/snapshot_0002.h5"
echo "2 ranks twice: identical bytes"
