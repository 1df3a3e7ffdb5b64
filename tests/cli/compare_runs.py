#!/usr/bin/env python3
"""Compares two run directories: every dataset of the last snapshot and of timeseries.h5.

    compare_runs.py RUN_A RUN_B            exit 1 unless every dataset has identical bytes
    compare_runs.py --report RUN_A RUN_B   print the largest relative difference of each dataset

The relative difference of a dataset is max |a - b| / max(|a|, |b|) over its elements (0 where
both are 0). Datasets that differ in type or shape, or exist in one run only, are reported as such.
"""
import sys
from pathlib import Path

import h5py
import numpy as np


def datasets(path):
    out = {}
    with h5py.File(path, "r") as f:
        def visit(name, obj):
            if isinstance(obj, h5py.Dataset):
                out[name] = obj[()]
        f.visititems(visit)
    return out


def files_of(run):
    run = Path(run)
    snaps = sorted(run.glob("snapshot_*.h5"))
    if not snaps:
        sys.exit(f"compare_runs: no snapshot in {run}")
    return {"last_snapshot": snaps[-1], "timeseries": run / "timeseries.h5"}


def rel_diff(a, b):
    a = np.asarray(a, dtype=float)
    b = np.asarray(b, dtype=float)
    scale = np.maximum(np.abs(a), np.abs(b))
    with np.errstate(invalid="ignore", divide="ignore"):
        r = np.where(scale > 0, np.abs(a - b) / scale, 0.0)
    r = np.where(np.isnan(a) & np.isnan(b), 0.0, r)
    return float(np.nanmax(r)) if r.size else 0.0


def main():
    args = sys.argv[1:]
    report = args and args[0] == "--report"
    if report:
        args = args[1:]
    fa, fb = files_of(args[0]), files_of(args[1])
    different = 0
    for label in fa:
        da, db = datasets(fa[label]), datasets(fb[label])
        for name in sorted(set(da) | set(db)):
            if name not in da or name not in db:
                print(f"{label}:/{name}: only in one run")
                different += 1
                continue
            a, b = np.asarray(da[name]), np.asarray(db[name])
            if a.dtype != b.dtype or a.shape != b.shape:
                print(f"{label}:/{name}: {a.dtype}{a.shape} vs {b.dtype}{b.shape}")
                different += 1
                continue
            if a.dtype.kind == "O":  # variable-length strings: compare the strings
                same = a.tolist() == b.tolist()
            else:
                same = np.ascontiguousarray(a).tobytes() == np.ascontiguousarray(b).tobytes()
            if not same:
                different += 1
            if report and a.dtype.kind in "fiu":
                print(f"{label}:/{name}: {'identical' if same else f'max rel diff {rel_diff(a, b):.3e}'}")
            elif not same:
                print(f"{label}:/{name}: bytes differ")
    if not report:
        print(f"compare_runs: {different} datasets differ")
    sys.exit(1 if different and not report else 0)


if __name__ == "__main__":
    main()
