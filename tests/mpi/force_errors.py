#!/usr/bin/env python3
"""Median and 99th-percentile relative error of the gas accelerations of snapshots against a
reference snapshot (particles matched by id): |a - a_ref| / |a_ref|.

usage: force_errors.py REF.h5 A.h5 [B.h5 ...]   prints "median p99" per file, one line each
"""
import sys

import h5py
import numpy as np


def accelerations(path):
    with h5py.File(path, "r") as f:
        g = f["PartType0"]
        order = np.argsort(g["ParticleIDs"][:])
        return g["ParticleIDs"][:][order], g["Acceleration"][:][order]


def main(argv):
    if len(argv) < 3:
        print(__doc__, file=sys.stderr)
        return 2
    ids, ref = accelerations(argv[1])
    norm = np.linalg.norm(ref, axis=1)
    for path in argv[2:]:
        other_ids, a = accelerations(path)
        if not np.array_equal(ids, other_ids):
            print(f"{path}: other particles than {argv[1]}", file=sys.stderr)
            return 1
        e = np.linalg.norm(a - ref, axis=1) / norm
        print(f"{np.quantile(e, 0.5):.6e} {np.quantile(e, 0.99):.6e}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
