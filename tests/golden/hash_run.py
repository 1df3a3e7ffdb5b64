#!/usr/bin/env python3
"""Prints one line per HDF5 object of a run's last snapshot and its time series:

    <file>:<object path> <sha256 of the contents>

Datasets are hashed with their type, shape and raw bytes; attributes (of groups and datasets)
with their type, shape and value. Used by scripts/golden.sh to show that a change of structure
leaves every output byte as it was.
"""
import hashlib
import sys
from pathlib import Path

import h5py
import numpy as np


def digest(value):
    h = hashlib.sha256()
    if isinstance(value, (bytes, str)):
        h.update(b"str:" + (value.encode() if isinstance(value, str) else value))
        return h.hexdigest()
    a = np.asarray(value)
    if a.dtype.kind in "OSU":  # strings, variable or fixed length
        h.update(f"strs{a.shape}:".encode())
        for s in a.ravel():
            h.update((s.decode() if isinstance(s, bytes) else str(s)).encode() + b"\0")
        return h.hexdigest()
    h.update(f"{a.dtype.str}{a.shape}:".encode())
    h.update(np.ascontiguousarray(a).tobytes())
    return h.hexdigest()


def lines_of(path, label):
    out = []
    with h5py.File(path, "r") as f:
        def attrs(name, obj):
            for k in sorted(obj.attrs.keys()):
                out.append(f"{label}:{name}@{k} {digest(obj.attrs[k])}")

        attrs("/", f)

        def visit(name, obj):
            if isinstance(obj, h5py.Dataset):
                out.append(f"{label}:/{name} {digest(obj[()])}")
            attrs("/" + name, obj)

        f.visititems(visit)
    return out


def main():
    run = Path(sys.argv[1])
    snaps = sorted(run.glob("snapshot_*.h5"))
    if not snaps:
        sys.exit(f"hash_run: no snapshot in {run}")
    lines = lines_of(snaps[-1], "last_snapshot") + lines_of(run / "timeseries.h5", "timeseries")
    print("\n".join(sorted(lines)))


if __name__ == "__main__":
    main()
