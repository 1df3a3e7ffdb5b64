#!/usr/bin/env bash
# Particles that cross several rank borders in one run keep every field: gas in a periodic unit
# box (16^3 = 4,096 particles on a jittered lattice, u = 1) streaming with a bulk velocity of
# (2, 1.3, 0.7) plus random motions of 0.3, so that each particle crosses the box about once
# along x by t = 0.5 (~50 steps) and passes through the domains of all three ranks. On 1 and 3
# ranks: the same particles and ids, and every field within 1e-10 relative at the end (the
# jitter makes the forces those of a real flow, not cancelling lattice sums). From the parts of
# the 3-rank snapshots (one every 0.05, in rank order) the test counts, per particle, the ranks
# that held it and the times it changed rank: it fails unless particles were held by all three
# ranks and some changed rank at least three times.
# Usage: crossing_ranks.sh ORBITA SOURCE_DIR WORK_DIR
source "$(dirname "$0")/common.sh"
/usr/bin/python3 - "$work/stream.hdf5" << 'EOF'
import sys
import numpy as np
import h5py

n = 16
rng = np.random.default_rng(7)
g = (np.arange(n) + 0.5) / n
x = np.stack(np.meshgrid(g, g, g, indexing="ij"), axis=-1).reshape(-1, 3)
x = (x + rng.uniform(-0.15, 0.15, x.shape) / n) % 1.0
v = np.array([2.0, 1.3, 0.7]) + rng.normal(0, 0.3, x.shape)
count = len(x)
with h5py.File(sys.argv[1], "w") as f:
    h = f.create_group("Header")
    h.attrs["NumPart_ThisFile"] = np.array([count, 0, 0, 0, 0, 0], dtype=np.uint32)
    h.attrs["NumPart_Total"] = np.array([count, 0, 0, 0, 0, 0], dtype=np.uint32)
    h.attrs["NumPart_Total_HighWord"] = np.zeros(6, dtype=np.uint32)
    h.attrs["MassTable"] = np.zeros(6)
    h.attrs["Time"] = 0.0
    h.attrs["Redshift"] = 0.0
    h.attrs["BoxSize"] = 1.0
    h.attrs["NumFilesPerSnapshot"] = np.int32(1)
    h.attrs["Omega0"] = 0.0
    h.attrs["OmegaLambda"] = 0.0
    h.attrs["HubbleParam"] = 1.0
    h.attrs["Flag_Entropy_ICs"] = np.int32(0)
    # Units in which G = 1 with the velocity unit 1 cm/s: the file's values are the run's.
    h.attrs["UnitLength_in_cm"] = 1.0
    h.attrs["UnitMass_in_g"] = 1.0 / 6.6743e-8
    h.attrs["UnitVelocity_in_cm_per_s"] = 1.0
    p = f.create_group("PartType0")
    p.create_dataset("Coordinates", data=x)
    p.create_dataset("Velocities", data=v)
    p.create_dataset("ParticleIDs", data=np.arange(1, count + 1, dtype=np.uint64))
    p.create_dataset("Masses", data=np.full(count, 1.0 / count))
    p.create_dataset("InternalEnergy", data=np.ones(count))
EOF
cat > "$work/stream.toml" << 'EOF'
title = "Streaming gas across rank borders"
[run]
t_end = 0.5
[output]
snapshot_every = 0.05
checkpoint = false
[setup]
type = "file"
path = "stream.hdf5"
periodic = true
[gravity]
enabled = false
[sph]
kernel = "cubic"
h_mode = "adaptive"
[eos]
type = "adiabatic"
gamma = 1.6666666666666667
[integrator]
type = "leapfrog"
EOF
ranks 1 "$work/stream.toml" --out "$work/r1"
ranks 3 "$work/stream.toml" --out "$work/r3"
last="$(cd "$work/r1" && ls snapshot_*.h5 | tail -1)"
compare "$work/r1/$last" "$work/r3/$last" --tol 1e-10
/usr/bin/python3 - "$work/r3" << 'EOF'
import glob
import sys
import h5py
import numpy as np

run = sys.argv[1]
held = {}  # id -> ranks that held it, one entry per output
for snapdir in sorted(glob.glob(f"{run}/snapdir_*")):
    parts = sorted(glob.glob(f"{snapdir}/snapshot_*.*.h5"), key=lambda p: int(p.split(".")[-2]))
    if len(parts) != 3:
        sys.exit(f"{snapdir}: {len(parts)} parts, expected 3")
    for rank, part in enumerate(parts):
        with h5py.File(part, "r") as f:
            for i in f["PartType0/ParticleIDs"][:]:
                held.setdefault(int(i), []).append(rank)
outputs = len(glob.glob(f"{run}/snapdir_*"))
all_three = sum(1 for r in held.values() if len(set(r)) == 3)
changes = [sum(1 for a, b in zip(r, r[1:]) if a != b) for r in held.values()]
print(f"3 ranks, {outputs} outputs: {all_three} of {len(held)} particles held by all three "
      f"ranks; rank changes per particle: max {max(changes)}, mean {np.mean(changes):.2f}")
sys.exit(0 if all_three > 0 and max(changes) >= 3 else 1)
EOF
