#!/usr/bin/python3
"""Opens an Orbita snapshot with yt's Gadget HDF5 frontend and checks what it reads.

Usage: check_yt.py SNAPSHOT EXPECTED.values
EXPECTED.values lists, as the C++ test wrote them, "PartTypeN/Coordinates x0 y0 z0 ..." and
"PartTypeN/Velocities ...", "PartTypeN/Masses ...", plus "length_cgs L", "mass_cgs M" and
"time_cgs T". Checks for every type: yt's ("PartTypeN", "Coordinates"), "Velocities" and
"Masses" in cgs equal value * unit (relative
1e-12; yt's particle order is the file's). Exit 0 when all agree, 1 when not, 77 without yt.

yt 4.1's GadgetHDF5Dataset reads no units from a file: without `unit_base` it assumes GADGET's
defaults (kpc, 1e10 Msun, km/s). So the snapshot is loaded as a user should load one, with
unit_base from its /Units group (GADGET spelling), and, for the record, once without.
"""
import sys

try:
    import numpy as np
    import yt
except ImportError:
    sys.exit(77)

yt.set_log_level(40)
expected = {}
with open(sys.argv[2]) as f:
    for line in f:
        key, *vals = line.split()
        expected[key] = np.array([float(v) for v in vals])
L = expected.pop("length_cgs")[0]
M = expected.pop("mass_cgs")[0]
T = expected.pop("time_cgs")[0]
cgs = {"Coordinates": ("cm", L), "Velocities": ("cm/s", L / T), "Masses": ("g", M)}

import h5py

with h5py.File(sys.argv[1], "r") as f:
    unit_base = {k: float(f["Units"].attrs[k])
                 for k in ("UnitLength_in_cm", "UnitMass_in_g", "UnitVelocity_in_cm_per_s")}

plain = yt.load(sys.argv[1])
print("yt", yt.__version__, "without unit_base:", type(plain).__name__, "length unit",
      plain.length_unit.to("cm"), "mass unit", plain.mass_unit.to("g"))
ds = yt.load(sys.argv[1], unit_base=unit_base)
ad = ds.all_data()
print("with unit_base from /Units:", type(ds).__name__, "particle types",
      sorted(ds.particle_types_raw), "length unit", ds.length_unit.to("cm"))
ok = True
for key, want in expected.items():
    ptype, field = key.split("/")
    got = ad[(ptype, field)]
    unit, scale = cgs[field]
    got_cgs = got.to(unit).d.reshape(-1)
    want_cgs = want * scale
    err = np.max(np.abs(got_cgs - want_cgs) / np.maximum(np.abs(want_cgs), 1e-300 + scale * 1e-12))
    good = got_cgs.shape == want_cgs.shape and err < 1e-12
    print(f"{ptype} {field}: {got.shape[0]} rows, in {got.units}, max rel. error {err:.2e}",
          "ok" if good else "WRONG")
    ok = ok and good
sys.exit(0 if ok else 1)
