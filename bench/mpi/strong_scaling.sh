#!/usr/bin/env bash
# Strong scaling of the distributed gas driver (docs/scaling.md): Sedov at N^3 particles for
# STEPS steps (global steps), or with SCENE = evrard the Evrard collapse at N particles to
# t = STEPS (individual steps, tree self-gravity), on 1 rank x 1 thread, 1 rank x 2 threads and
# 2 ranks x 1 thread (with [parallel] balance = "work", the default, and "measured"), then the
# exchange volumes on 2, 4 and 8 ranks (oversubscribed: volumes, not times). Prints each run's
# particle-steps per second (orbita's own cost line: particle updates, steps only, outputs
# included) and the efficiency rate(2 ranks) / (2 rate(1 rank x 1 thread)). Time it on an
# otherwise idle machine.
# Usage: bench/mpi/strong_scaling.sh [ORBITA] [N] [STEPS] [SCENE]
#        (defaults build/orbita 64 5 sedov; e.g. build/orbita 100000 0.05 evrard)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
orbita="${1:-$root/build/orbita}"
n="${2:-64}"
steps="${3:-5}"
scene="${4:-sedov}"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
if [ "$scene" = evrard ]; then
  args=("$root/scenes/evrard_collapse.toml" --set "setup.n_particles=$n"
    --set "run.t_end=$steps" --set "output.snapshot_every=$steps" --set output.checkpoint=false)
  title="Evrard $n particles to t = $steps"
  short=(--set "run.t_end=$(awk -v t="$steps" 'BEGIN { print t / 10 }')")
else
  args=("$root/scenes/sedov.toml" --set "setup.n_particles=$((n * n * n))"
    --set "run.max_steps=$steps" --set output.snapshot_every=1 --set output.checkpoint=false)
  title="Sedov ${n}^3 = $((n * n * n)) particles, $steps steps"
  short=(--set run.max_steps=2)
fi
mpi=(mpirun --allow-run-as-root --oversubscribe --bind-to none)
rate() { sed -n 's/^orbita: \([0-9.e+]*\) particle-steps per second.*/\1/p' "$1"; }
run() {  # label ranks threads [--set ...]
  local log="$work/$1.log" label="$1" np="$2" threads="$3"
  shift 3
  if [ "$np" -eq 1 ]; then
    OMP_NUM_THREADS="$threads" "$orbita" run "${args[@]}" "$@" --out "$work/$label" > "$log" 2>&1
  else
    "${mpi[@]}" -np "$np" -x OMP_NUM_THREADS="$threads" "$orbita" run "${args[@]}" "$@" \
      --out "$work/$label" > "$log" 2>&1
  fi
  printf '%-31s %10s particle-steps/s   %s\n' "$label" "$(rate "$log")" \
    "$(grep -o 'halo fraction [0-9.]*' "$log" || true)"
}
echo "$title"
run 1rank_x_1thread 1 1
run 1rank_x_2threads 1 2
run 2ranks_x_1thread 2 1
run 2ranks_x_1thread_measured 2 1 --set parallel.balance=measured
r11="$(rate "$work/1rank_x_1thread.log")"
r12="$(rate "$work/1rank_x_2threads.log")"
for b in "" _measured; do
  r21="$(rate "$work/2ranks_x_1thread$b.log")"
  awk -v a="$r11" -v b="$r12" -v c="$r21" -v l="${b:-_work}" 'BEGIN {
    printf "balance %s: strong-scaling efficiency, 2 ranks vs 1 (1 thread each): %.3f; ", \
      substr(l, 2), c / (2 * a)
    printf "2 ranks x 1 thread vs 1 rank x 2 threads: %.3f of its rate\n", c / b }'
done
grep -h -E "balance by measured|  rank [0-9]" "$work/2ranks_x_1thread_measured.log" | sed 's/^orbita: /  /'
echo "exchange volumes (oversubscribed), last step and mean over the run's evaluations:"
for p in 2 4 8; do
  "${mpi[@]}" -np "$p" -x OMP_NUM_THREADS=1 "$orbita" run "${args[@]}" "${short[@]}" \
    --out "$work/v$p" > "$work/v$p.log" 2>&1
  grep -E "last step on|over the run's" "$work/v$p.log" | sed 's/^orbita: /  /'
done
