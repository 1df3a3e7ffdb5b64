#!/usr/bin/env bash
# The files of a run on 2 ranks (Sedov 32^3, 5 steps, a snapshot and a checkpoint file): every
# rank wrote its own part (snapdir_0001/snapshot_0001.K.h5, NumFilesPerSnapshot = 2, its own
# particles) and snapshot_0001.h5 joins them with virtual datasets in the one-rank layout: h5py
# reads it as the one-rank snapshot (compare_runs.py: same datasets, ids, fields within 1e-12),
# so does yt where it is installed, `orbita render` draws it, and `orbita info` describes it. A part removed is refused by name,
# with exit code 2, instead of read as zeros.
# Usage: output_ranks.sh ORBITA SOURCE_DIR WORK_DIR
source "$(dirname "$0")/common.sh"
scene="$src/scenes/sedov.toml"
args=(--set run.max_steps=5 --set output.snapshot_every=1 --set 'output.checkpoint_every_wall="0.001s"')
ranks 1 "$scene" "${args[@]}" --out "$work/r1"
ranks 2 "$scene" "${args[@]}" --out "$work/r2"
compare "$work/r1/snapshot_0001.h5" "$work/r2/snapshot_0001.h5" --tol 1e-12
/usr/bin/python3 - "$work/r2" <<'PY'
import glob, sys
import h5py
run = sys.argv[1]
parts = sorted(glob.glob(f"{run}/snapdir_0001/snapshot_0001.*.h5"))
assert len(parts) == 2, parts
joined = h5py.File(f"{run}/snapshot_0001.h5", "r")
total = int(joined["Header"].attrs["NumPart_Total"][0])
assert joined["Header"].attrs["NumFilesPerSnapshot"] == 1
assert joined["PartType0/Coordinates"].is_virtual
n = 0
for p in parts:
    f = h5py.File(p, "r")
    assert f["Header"].attrs["NumFilesPerSnapshot"] == 2
    assert int(f["Header"].attrs["NumPart_Total"][0]) == total
    here = int(f["Header"].attrs["NumPart_ThisFile"][0])
    assert len(f["PartType0/ParticleIDs"]) == here and here > 0
    n += here
assert n == total, (n, total)
ckpt = sorted(glob.glob(f"{run}/ckptdir_*/checkpoint_*.*.h5"))
assert len(ckpt) >= 2, ckpt
print(f"{total} particles in 2 parts of {', '.join(str(len(h5py.File(p)['PartType0/ParticleIDs'])) for p in parts)}; checkpoint parts {len(ckpt)}")
PY
# yt's Gadget frontend (Debian's python3-yt; skipped where it is not installed) reads the joined
# file as the one-rank one: the same count, positions and masses.
/usr/bin/python3 - "$work/r1/snapshot_0001.h5" "$work/r2/snapshot_0001.h5" <<'PY'
import sys
try:
    import numpy as np
    import yt
except ImportError:
    print("yt: not installed, skipped")
    sys.exit(0)
yt.set_log_level(40)
got = []
for name in sys.argv[1:]:
    ad = yt.load(name).all_data()
    order = np.argsort(ad["PartType0", "ParticleIDs"].d)
    got.append((ad["PartType0", "Coordinates"].d[order], ad["PartType0", "Masses"].d[order]))
(xa, ma), (xb, mb) = got
d = float(np.abs(xa - xb).max() / np.abs(xa).max())
assert len(xa) == len(xb) and np.array_equal(ma, mb) and d < 1e-12, (len(xa), len(xb), d)
print(f"yt {yt.__version__}: {len(xb)} gas particles from the joined file, positions within {d:.1e}")
PY
# Without checkpoints (output.checkpoint = false) the joined file has no /Checkpoint, as on one
# rank.
ranks 2 "$scene" --set run.max_steps=1 --set output.checkpoint=false --out "$work/nock"
/usr/bin/python3 -c "
import h5py, sys
f = h5py.File(sys.argv[1], 'r')
assert 'Checkpoint' not in f, 'a /Checkpoint group without output.checkpoint'
print('output.checkpoint = false: no /Checkpoint in the joined file')" "$work/nock/snapshot_0001.h5"
"$orbita" info "$work/r2/snapshot_0001.h5" > "$work/info.txt"
grep -q "32768" "$work/info.txt" || { cat "$work/info.txt"; echo "FAIL: info"; exit 1; }
"$orbita" render "$work/r2" --field rho --mode slice --resolution 64 --no-vtk > "$work/render.log" 2>&1 ||
  { cat "$work/render.log"; exit 1; }
ls "$work/r2/render/"*.png > /dev/null
mv "$work/r2/snapdir_0001/snapshot_0001.1.h5" "$work/part1.h5"
code=0
"$orbita" info "$work/r2/snapshot_0001.h5" > "$work/missing.log" 2>&1 || code=$?
if [ "$code" -ne 2 ] || ! grep -q "snapshot_0001.1.h5" "$work/missing.log"; then
  echo "FAIL: a missing part: exit $code (expected 2), message:"
  cat "$work/missing.log"
  exit 1
fi
echo "missing part refused: $(head -1 "$work/missing.log")"
