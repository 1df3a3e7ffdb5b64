#!/usr/bin/python3
"""Independent writer of GADGET (format 3) and SWIFT HDF5 initial conditions for Orbita's tests.

Usage: write_gadget_ics.py MODE[,MODE...] OUTDIR
  gadget     ics_gadget.hdf5: types 0, 1, 2, 4, 5; float32 coordinates and velocities, u32 ids,
             type 1 masses from MassTable, GADGET unit attributes in /Header
  swift      ics_swift.hdf5: types 0, 1, 4; /Units (U_L, U_M, U_t), SWIFT dataset names,
             7-entry header arrays, BoxSize as 3 entries, /Cosmology "Cosmological run" = 0
  multi      ics_multi.0.hdf5, ics_multi.1.hdf5: the gadget content split over two parts
  gas        ics_gas.hdf5: a gas sphere only, no units, no SmoothingLength (a run's input)
  bad        bad_missing.hdf5 (no /PartType1/Velocities), bad_rows.hdf5 (/PartType0/Masses one
             row short), bad_cosmo.hdf5 (Omega0 = 0.3, Time = 0.02), bad_entropy.hdf5,
             bad_no_u.hdf5 (no /PartType0/InternalEnergy)
Every value written is also listed in OUTDIR/<file stem>.values: one line per dataset,
"PartTypeN/Name v0 v1 ..." (row-major, Python repr: exact for float32 and float64).
"""
import sys
import numpy as np
import h5py

N = {0: 40, 1: 30, 2: 20, 3: 0, 4: 10, 5: 2}
TYPE1_MASS = 0.0025


def particles(seed):
    rng = np.random.default_rng(seed)
    out = {}
    first_id = 1
    for t, n in N.items():
        if n == 0:
            continue
        d = {
            "Coordinates": rng.uniform(-5, 5, (n, 3)).astype(np.float32),
            "Velocities": rng.normal(0, 1, (n, 3)).astype(np.float32),
            "ParticleIDs": np.arange(first_id, first_id + n, dtype=np.uint32),
        }
        first_id += n
        if t != 1:
            d["Masses"] = rng.uniform(1e-3, 2e-3, n).astype(np.float64 if t == 5 else np.float32)
        if t == 0:
            d["InternalEnergy"] = rng.uniform(10, 20, n).astype(np.float32)
            d["SmoothingLength"] = rng.uniform(0.5, 1.0, n).astype(np.float32)
        out[t] = d
    return out


def write_values(path, groups):
    with open(path, "w") as f:
        for t, d in groups.items():
            for name, v in d.items():
                flat = np.asarray(v).reshape(-1)
                f.write(f"PartType{t}/{name} " + " ".join(repr(float(x)) if v.dtype.kind == "f"
                                                        else str(int(x)) for x in flat) + "\n")


def gadget_header(f, this_file, total, files=1, time=0.0, omega0=0.0, entropy=0, units=True):
    h = f.create_group("Header")
    h.attrs["NumPart_ThisFile"] = np.array(this_file, dtype=np.uint32)
    h.attrs["NumPart_Total"] = np.array(total, dtype=np.uint32)
    h.attrs["NumPart_Total_HighWord"] = np.zeros(6, dtype=np.uint32)
    h.attrs["MassTable"] = np.array([0, TYPE1_MASS, 0, 0, 0, 0], dtype=np.float64)
    h.attrs["Time"] = time
    h.attrs["Redshift"] = 0.0
    h.attrs["BoxSize"] = 0.0
    h.attrs["NumFilesPerSnapshot"] = np.int32(files)
    h.attrs["Omega0"] = omega0
    h.attrs["OmegaLambda"] = 0.0
    h.attrs["HubbleParam"] = 1.0
    h.attrs["Flag_Entropy_ICs"] = np.int32(entropy)
    if units:
        h.attrs["UnitLength_in_cm"] = 3.085678e21
        h.attrs["UnitMass_in_g"] = 1.989e43
        h.attrs["UnitVelocity_in_cm_per_s"] = 1e5


def write_groups(f, groups, rows=None):
    for t, d in groups.items():
        g = f.create_group(f"PartType{t}")
        for name, v in d.items():
            g.create_dataset(name, data=v if rows is None else v[rows])


def counts(groups, rows=None):
    c = [0] * 6
    for t, d in groups.items():
        n = len(d["ParticleIDs"])
        c[t] = n if rows is None else len(range(n)[rows])
    return c


def gadget(out):
    g = particles(1)
    with h5py.File(f"{out}/ics_gadget.hdf5", "w") as f:
        gadget_header(f, counts(g), counts(g))
        write_groups(f, g)
    write_values(f"{out}/ics_gadget.values", g)


def multi(out):
    g = particles(1)
    halves = [slice(0, None, 2), slice(1, None, 2)]
    for k, rows in enumerate(halves):
        with h5py.File(f"{out}/ics_multi.{k}.hdf5", "w") as f:
            gadget_header(f, counts(g, rows), counts(g), files=2)
            write_groups(f, g, rows)
    both = {t: {n: np.concatenate([v[halves[0]], v[halves[1]]]) for n, v in d.items()}
            for t, d in g.items()}
    write_values(f"{out}/ics_multi.values", both)


def swift(out):
    rng = np.random.default_rng(2)
    n = {0: 25, 1: 15, 4: 5}
    g = {}
    first = 1000
    for t, k in n.items():
        d = {"Coordinates": rng.uniform(0, 3, (k, 3)), "Velocities": rng.normal(0, 2, (k, 3)),
             "ParticleIDs": np.arange(first, first + k, dtype=np.uint64),
             "Masses": rng.uniform(1, 2, k)}
        first += k
        if t == 0:
            d["InternalEnergies"] = rng.uniform(1, 3, k)
            d["SmoothingLengths"] = rng.uniform(0.2, 0.4, k)
            d["Densities"] = rng.uniform(5, 6, k)
        else:
            d["Softenings"] = np.full(k, 0.05)
        g[t] = d
    with h5py.File(f"{out}/ics_swift.hdf5", "w") as f:
        c = [n.get(t, 0) for t in range(7)]
        h = f.create_group("Header")
        h.attrs["NumPart_ThisFile"] = np.array(c, dtype=np.int64)
        h.attrs["NumPart_Total"] = np.array(c, dtype=np.int64)
        h.attrs["NumPart_Total_HighWord"] = np.zeros(7, dtype=np.int64)
        h.attrs["MassTable"] = np.zeros(7)
        h.attrs["Time"] = 0.5
        h.attrs["Redshift"] = 0.0
        h.attrs["BoxSize"] = np.array([3.0, 3.0, 3.0])
        h.attrs["NumFilesPerSnapshot"] = np.int32(1)
        h.attrs["Dimension"] = np.int32(3)
        u = f.create_group("Units")
        u.attrs["Unit length in cgs (U_L)"] = 3.08567758149e24  # Mpc
        u.attrs["Unit mass in cgs (U_M)"] = 1.98841e43
        u.attrs["Unit time in cgs (U_t)"] = 3.08567758149e19
        u.attrs["Unit current in cgs (U_I)"] = 1.0
        u.attrs["Unit temperature in cgs (U_T)"] = 1.0
        f.create_group("Cosmology").attrs["Cosmological run"] = np.int32(0)
        f.create_group("Code").attrs["Code"] = np.bytes_("SWIFT")
        write_groups(f, g)
    write_values(f"{out}/ics_swift.values", g)


def gas(out):
    rng = np.random.default_rng(3)
    n = 400
    r = rng.uniform(0, 1, n) ** (1 / 3)
    d = rng.normal(size=(n, 3))
    d /= np.linalg.norm(d, axis=1)[:, None]
    g = {0: {"Coordinates": (d * r[:, None]).astype(np.float64),
             "Velocities": np.zeros((n, 3)),
             "ParticleIDs": np.arange(1, n + 1, dtype=np.uint64),
             "Masses": np.full(n, 1.0 / n),
             "InternalEnergy": np.full(n, 0.05)}}
    with h5py.File(f"{out}/ics_gas.hdf5", "w") as f:
        gadget_header(f, counts(g), counts(g), units=False)
        f["Header"].attrs["MassTable"] = np.zeros(6)
        write_groups(f, g)
    write_values(f"{out}/ics_gas.values", g)


def bad(out):
    g = particles(1)
    with h5py.File(f"{out}/bad_missing.hdf5", "w") as f:
        gadget_header(f, counts(g), counts(g))
        write_groups(f, g)
        del f["PartType1/Velocities"]
    with h5py.File(f"{out}/bad_rows.hdf5", "w") as f:
        gadget_header(f, counts(g), counts(g))
        write_groups(f, g)
        m = f["PartType0/Masses"][:-1]
        del f["PartType0/Masses"]
        f["PartType0/Masses"] = m
    with h5py.File(f"{out}/bad_cosmo.hdf5", "w") as f:
        gadget_header(f, counts(g), counts(g), time=0.02, omega0=0.3)
        write_groups(f, g)
    with h5py.File(f"{out}/bad_entropy.hdf5", "w") as f:
        gadget_header(f, counts(g), counts(g), entropy=1)
        write_groups(f, g)
    with h5py.File(f"{out}/bad_no_u.hdf5", "w") as f:
        gadget_header(f, counts(g), counts(g))
        write_groups(f, g)
        del f["PartType0/InternalEnergy"]


if __name__ == "__main__":
    for mode in sys.argv[1].split(","):
        {"gadget": gadget, "swift": swift, "multi": multi, "gas": gas, "bad": bad}[mode](
            sys.argv[2])
