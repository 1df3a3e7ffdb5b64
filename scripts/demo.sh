#!/usr/bin/env bash
# README command 1: install what is missing, build, run the default scene and render it.
# Leaves PNGs and ParaView files and prints where they are.
# Usage: scripts/demo.sh [SCENE.toml]   (default: scenes/two_body.toml)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
scene="${1:-$root/scenes/two_body.toml}"
bash "$root/scripts/build.sh" orbita
name="$(basename "$scene" .toml)"
out="$root/runs/$name"
"$root/build/orbita" run "$scene" --out "$out"
env -u DISPLAY "$root/build/orbita" render "$out"
echo
echo "Results of $scene:"
echo "  snapshots + time series: $out/"
last_png="$(find "$out/render" -maxdepth 1 -name '*_[0-9]*.png' | sort | tail -n 1)"
echo "  last picture:            ${last_png:-none}"
find "$out/render" -maxdepth 1 -name '*.pvd' | sort | sed 's/^/  ParaView time series:    /'
find "$out/render" -maxdepth 1 -name '*.mp4' | sed 's/^/  movie:                   /'
