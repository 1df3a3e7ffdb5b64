#!/usr/bin/env python3
"""Compares the gas of two Orbita snapshots particle by particle (matched by id).

usage: compare_runs.py A.h5 B.h5 [--tol REL] [--exact]

Fails (exit 1) unless both files have the same groups and datasets (the one-rank layout), the
same particle count, ids and total mass exactly, and every floating field agrees to REL relative
to the field's largest magnitude (--exact: bit for bit).
"""
import sys

import h5py
import numpy as np


def datasets(f):
    names = []
    f.visit(lambda n: names.append(n) if isinstance(f[n], h5py.Dataset) else None)
    return sorted(names)


def gas(f):
    g = f["PartType0"]
    order = np.argsort(g["ParticleIDs"][:])
    return {k: g[k][:][order] for k in g.keys()}


def main():
    a_path, b_path = sys.argv[1], sys.argv[2]
    tol = float(sys.argv[sys.argv.index("--tol") + 1]) if "--tol" in sys.argv else 1e-10
    exact = "--exact" in sys.argv
    fa, fb = h5py.File(a_path, "r"), h5py.File(b_path, "r")
    problems = []
    la, lb = datasets(fa), datasets(fb)
    # /Checkpoint/mpi_counts is the one entry a run on several ranks adds.
    lb_cmp = [n for n in lb if not n.endswith("mpi_counts")]
    la_cmp = [n for n in la if not n.endswith("mpi_counts")]
    if la_cmp != lb_cmp:
        problems.append(f"layouts differ: {sorted(set(la_cmp) ^ set(lb_cmp))}")
    a, b = gas(fa), gas(fb)
    if len(a["ParticleIDs"]) != len(b["ParticleIDs"]):
        problems.append(f"counts {len(a['ParticleIDs'])} and {len(b['ParticleIDs'])}")
    elif not np.array_equal(a["ParticleIDs"], b["ParticleIDs"]):
        problems.append("ids differ")
    else:
        if a["Masses"].sum() != b["Masses"].sum():
            problems.append(f"mass {a['Masses'].sum()!r} and {b['Masses'].sum()!r}")
        worst = 0.0
        for k in sorted(a):
            x, y = a[k], b[k]
            if x.dtype.kind != "f":
                if not np.array_equal(x, y):
                    problems.append(f"{k} differs")
                continue
            scale = max(float(np.max(np.abs(x))), 1e-300)
            d = float(np.max(np.abs(x - y))) / scale
            worst = max(worst, d)
            if (exact and not np.array_equal(x, y)) or d > tol:
                problems.append(f"{k}: max relative difference {d:.3e}")
        print(f"{a_path} vs {b_path}: {len(a['ParticleIDs'])} particles, "
              f"largest relative difference {worst:.3e} ({'exact' if exact else f'tol {tol:g}'})")
    for p in problems:
        print("FAIL:", p)
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
