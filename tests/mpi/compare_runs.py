#!/usr/bin/env python3
"""Compares the gas of two Orbita snapshots particle by particle (matched by id).

usage: compare_runs.py A.h5 B.h5 [--tol REL] [--exact]

Fails (exit 1) unless both files have the same groups and datasets (the one-rank layout), and in
every particle group (gas, bodies, ...) the same count and ids, the gas the same total mass
exactly, and every floating field agrees to REL relative to the field's largest magnitude
(--exact: bit for bit).
"""
import sys

import h5py
import numpy as np


def datasets(f):
    names = []
    f.visit(lambda n: names.append(n) if isinstance(f[n], h5py.Dataset) else None)
    return sorted(names)


def particles(f, group):
    g = f[group]
    order = np.argsort(g["ParticleIDs"][:])
    return {k: g[k][:][order] for k in g.keys()}


def compare_group(fa, fb, group, tol, exact, problems):
    """Returns the largest relative difference of the group's floating fields."""
    a, b = particles(fa, group), particles(fb, group)
    if len(a["ParticleIDs"]) != len(b["ParticleIDs"]):
        problems.append(f"{group}: counts {len(a['ParticleIDs'])} and {len(b['ParticleIDs'])}")
        return 0.0
    if not np.array_equal(a["ParticleIDs"], b["ParticleIDs"]):
        problems.append(f"{group}: ids differ")
        return 0.0
    if "Masses" in a and a["Masses"].sum() != b["Masses"].sum() and group == "PartType0":
        problems.append(f"{group}: mass {a['Masses'].sum()!r} and {b['Masses'].sum()!r}")
    worst = 0.0
    for k in sorted(a):
        x, y = a[k], b[k]
        if x.dtype.kind != "f":
            if not np.array_equal(x, y):
                problems.append(f"{group}/{k} differs")
            continue
        scale = max(float(np.max(np.abs(x))), 1e-300) if x.size else 1.0
        d = float(np.max(np.abs(x - y))) / scale if x.size else 0.0
        worst = max(worst, d)
        if (exact and not np.array_equal(x, y)) or d > tol:
            problems.append(f"{group}/{k}: max relative difference {d:.3e}")
    return worst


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
    groups = sorted(g for g in fa.keys() if g.startswith("PartType") and "ParticleIDs" in fa[g])
    worst = 0.0
    for group in groups:
        if group not in fb:
            problems.append(f"{group} missing in {b_path}")
            continue
        worst = max(worst, compare_group(fa, fb, group, tol, exact, problems))
    n = len(fa["PartType0"]["ParticleIDs"]) if "PartType0" in fa else 0
    print(f"{a_path} vs {b_path}: {n} gas particles, groups {', '.join(groups)}, largest relative "
          f"difference {worst:.3e} ({'exact' if exact else f'tol {tol:g}'})")
    for p in problems:
        print("FAIL:", p)
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
