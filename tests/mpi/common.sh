# Shared by the MPI tests: `ranks N ARGS...` runs `orbita run ARGS` on N ranks of one thread each
# (oversubscribed: the machines have 2 cores), quietly unless it fails.
set -euo pipefail
orbita="$1"
src="$2"
work="$3"
rm -rf "$work"
mkdir -p "$work"
compare() { /usr/bin/python3 "$src/tests/mpi/compare_runs.py" "$@"; }
ranks() {
  local n="$1"
  shift
  local log="$work/log.$RANDOM"
  if ! mpirun --allow-run-as-root --oversubscribe -np "$n" -x OMP_NUM_THREADS=1 \
    "$orbita" run "$@" > "$log" 2>&1; then
    cat "$log"
    return 1
  fi
  grep -E "steps to t|max \|dE|balance by measured|locally essential" "$log" || true
}
