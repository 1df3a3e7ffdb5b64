#!/usr/bin/env python3
"""Opens a map file of `orbita render` with h5py, as users do, and checks its contract.

check_map.py MAP.h5 SNAPSHOT.h5: axes are the pixel centres of the extent, units are named on the
map, the axes and the file, the time is the snapshot's, and a column-density map of a run whose
view holds every kernel (a periodic box seen face on) integrates to the snapshot's gas mass.
"""
import sys

import h5py
import numpy as np

map_path, snap_path = sys.argv[1], sys.argv[2]
errors = []


def text(v):
    """Orbita writes fixed-length string attributes, which h5py returns as bytes."""
    return v.decode() if isinstance(v, bytes) else str(v)


def check(ok, what):
    if not ok:
        errors.append(what)


with h5py.File(map_path, "r") as f, h5py.File(snap_path, "r") as s:
    m, x, y = f["map"][...], f["x"][...], f["y"][...]
    a = f.attrs
    check(m.ndim == 2 and m.shape == (len(y), len(x)), f"map shape {m.shape} vs axes")
    x0, x1, y0, y1 = a["extent"]
    dx, dy = a["pixel_size"]
    check(np.allclose(x, x0 + (np.arange(len(x)) + 0.5) * dx, rtol=0, atol=1e-12 * abs(x1 - x0)),
          "x is not the pixel centres")
    check(np.allclose(y, y0 + (np.arange(len(y)) + 0.5) * dy, rtol=0, atol=1e-12 * abs(y1 - y0)),
          "y is not the pixel centres")
    for key in ("field", "quantity", "kind", "projection_axis", "units", "length_units", "time",
                "time_units", "plane_position", "snapshot"):
        check(key in a, "attribute " + key)
    kind, field = text(a["kind"]), text(a["field"])
    check(kind in ("column", "slice"), "kind " + kind)
    check(f["map"].attrs["units"] == a["units"], "map units")
    check(f["x"].attrs["units"] == a["length_units"], "x units")
    check(f["y"].attrs["units"] == a["length_units"], "y units")
    check(f["x"].attrs["axis"] != f["y"].attrs["axis"], "x and y axes")
    check(a["time"] == s["Header"].attrs["Time"], "time is not the snapshot's")
    check(np.all(np.isfinite(m)), "non-finite map values")
    check(kind != "column" or field != "Density" or text(a["weight"]) == "mass", "weight")
    if kind == "column" and field == "Density":
        # Pixels hold exact averages of the projected kernel: the integral is the mass to
        # rounding (1e-9 relative leaves room for the sums over pixels and particles).
        mass = float(np.sum(s["PartType0/Masses"][...]))
        integral = float(np.sum(m)) * dx * dy
        check(abs(integral - mass) <= 1e-9 * mass, f"integral {integral!r} vs gas mass {mass!r}")
        print(f"{map_path}: integral {integral!r}, gas mass {mass!r}")
if errors:
    print("map contract broken: " + "; ".join(errors))
    sys.exit(1)
