#!/usr/bin/env bash
# README command 1: install what is missing, build, run a scene and render it (PNG frames, a movie,
# ParaView files), then print where they are.
# Usage: scripts/demo.sh [SCENE.toml [orbita run options...]]
#   default: the Evrard collapse at the scene's 10,000 particles (about 1.5 minutes on 2 cores)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
if [ $# -eq 0 ]; then
  set -- "$root/scenes/evrard_collapse.toml"
fi
scene="$1"
shift
bash "$root/scripts/build.sh" orbita
name="$(basename "$scene" .toml)"
out="$root/runs/$name"
"$root/build/orbita" run "$scene" --out "$out" "$@"
env -u DISPLAY "$root/build/orbita" render "$out" --movie
echo
echo "Results of $scene:"
echo "  snapshots + time series: $out/"
last_png="$(find "$out/render" -maxdepth 1 -name '*_[0-9]*.png' | sort | tail -n 1)"
echo "  last picture:            ${last_png:-none}"
find "$out/render" -maxdepth 1 -name '*.pvd' | sort | sed 's/^/  ParaView time series:    /'
find "$out/render" -maxdepth 1 -name '*.mp4' | sed 's/^/  movie:                   /'
