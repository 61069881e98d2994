#!/usr/bin/python3
"""grainpulse's exported files opened by the field's own readers (Debian's packages).

    readers.py --grainpulse BIN --reader h5md|ase-extxyz|ase-lammps|vtk|mdanalysis --case 1d|2d|3d --out DIR

1. `grainpulse run` a short column of the case with [store] asking for snapshots (every 0.2), their
   per-grain kinetic energy and contact forces.
2. `grainpulse export` it in the reader's format, and open the file with that reader:
   ASE (python3-ase) for extended XYZ and the LAMMPS dump, VTK (python3-vtk9) for the legacy VTK
   files, MDAnalysis (python3-mdanalysis) and h5py for run.h5 itself.
3. Compare against values computed here from the scene and from run.h5 as h5py reads it: the number
   of grains (the scene's), the box (W r_c across, periodic there only), positions and velocities
   (run.h5's, to 1e-12), kinetic energy (1/2 m v^2 of those velocities) and the contact forces
   (a n delta^(n-1) along each bond, from run.h5's positions and contact list, summed per grain).

Exit 0: every check holds; 1: one failed; 77: skipped (a reader is not installed, or refuses
run.h5 for a limitation of its own it documents), with the reason printed.
"""
import argparse
import os
import shutil
import subprocess
import sys

SKIP = 77
A, N_EXP, G, W, B = 1e4, 2.5, 0.01, 8, 4  # physics.a, physics.n, physics.g; column.width, column.breadth
CASES = {
    "1d": dict(rows=60, keys=["column.dimension=1", "column.grains=60"]),
    "2d": dict(rows=30, keys=["column.dimension=2", f"column.width={W}", "column.grains=30"]),
    "3d": dict(rows=24, keys=["column.dimension=3", "column.width=4", f"column.breadth={B}", "column.grains=24"]),
}
STORE = ["store.snapshots=true", "store.every=0.2", "store.kinetic_energy=true", "store.contact_forces=true"]
FORMAT = {"ase-extxyz": "extxyz", "ase-lammps": "lammps-dump", "vtk": "vtk"}


def skip(reason):
    print(f"SKIPPED: {reason}")
    sys.exit(SKIP)


failures = []


def check(ok, what):
    print(("ok      " if ok else "FAILED  ") + what)
    if not ok:
        failures.append(what)


def need(module):
    try:
        return __import__(module)
    except ImportError as e:
        skip(f"python module {module} is not installed ({e}); scripts/install-deps.sh installs it")


def grains_of(case):
    c = CASES[case]
    return {"1d": c["rows"], "2d": W * c["rows"], "3d": 4 * B * c["rows"]}[case]


def box_x(case):
    return {"1d": None, "2d": float(W), "3d": 4.0}[case]


def run(args):
    p = subprocess.run(args, capture_output=True, text=True)
    if p.returncode != 0:
        print(p.stdout, p.stderr)
        check(False, " ".join(args) + f" exited {p.returncode}")
        sys.exit(1)
    return p


def expected(h5, np, case):
    """What run.h5 holds, in three components, and the contact forces from its positions."""
    pos = h5["particles/column/position/value"][:]
    vel = h5["particles/column/velocity/value"][:]
    dim = pos.shape[2]
    pad = lambda a: np.concatenate([a[..., :dim - 1], np.zeros(a.shape[:2] + (3 - dim,)), a[..., dim - 1:]], axis=2)
    p3, v3 = pad(pos), pad(vel)
    mass = h5["particles/column/mass"][:]
    ke = 0.5 * mass[None, :] * (v3 ** 2).sum(axis=2)
    contacts = h5["observables/ground_state/contacts"][:]
    a, b = contacts[:, 0], contacts[:, 1]
    # The periodic sides as run.h5's box gives them (3D: the y side is B rows of a triangular layer).
    edges = h5["particles/column/box/edges"][:] if "edges" in h5["particles/column/box"] else []
    period = np.array([edges[0] if dim >= 2 else 0.0, edges[1] if dim >= 3 else 0.0, 0.0])
    d = p3[:, b, :] - p3[:, a, :]
    for k in range(2):
        if period[k] > 0:
            d[..., k] -= period[k] * np.round(d[..., k] / period[k])  # the nearest periodic image
    r = np.sqrt((d ** 2).sum(axis=2))
    delta = 1.0 - r
    f = np.where(delta > 0, A * N_EXP * np.clip(delta, 0, None) ** (N_EXP - 1), 0.0)
    fvec = f[..., None] * d / r[..., None]
    net = np.zeros_like(p3)
    for t in range(p3.shape[0]):
        np.add.at(net[t], b, fvec[t])
        np.subtract.at(net[t], a, fvec[t])
    return dict(pos=p3, vel=v3, mass=mass, ke=ke, force=f, net=net, times=h5["particles/column/position/time"][:])


def close(np, x, y, tol):
    x, y = np.asarray(x, float), np.asarray(y, float)
    return x.shape == y.shape and bool(np.all(np.abs(x - y) <= tol * (1 + np.abs(y))))


def check_h5md(h5, np, case):
    box = h5["particles/column/box"]
    dim = {"1d": 1, "2d": 2, "3d": 3}[case]
    check(np.ndim(box.attrs["dimension"]) == 0 and int(box.attrs["dimension"]) == dim, f"box dimension is the scalar {dim}")
    want = {"1d": ["none"], "2d": ["periodic", "none"], "3d": ["periodic", "periodic", "none"]}[case]
    check([s.decode() for s in box.attrs["boundary"]] == want, f"box boundary is {want}")
    if case != "1d":
        edges = box["edges"][:]
        check(edges.shape == (dim,) and edges[0] == box_x(case), f"box edges [{dim}] start with the periodic side {box_x(case)}")
    for path, unit in [("particles/column/position/value", "r_c"), ("particles/column/position/time", "tau"),
                       ("particles/column/velocity/value", "r_c tau-1"), ("particles/column/mass", "m_0"),
                       ("particles/column/kinetic_energy/value", "m_0 r_c+2 tau-2"),
                       ("observables/contacts/force/value", "m_0 r_c tau-2"), ("observables/energy/total/value", "m_0 r_c+2 tau-2"),
                       ("observables/c_of_z/c", "row tau-1"), ("observables/arrival_time", "tau")]:
        u = h5[path].attrs.get("unit")
        check(u is not None and u.decode() == unit, f"{path} has unit '{unit}' (got {u!r})")
    ex = expected(h5, np, case)
    check(close(np, h5["particles/column/kinetic_energy/value"][:], ex["ke"], 1e-12), "stored kinetic energy = 1/2 m v^2")
    check(close(np, h5["observables/contacts/force/value"][:], ex["force"], 1e-8), "stored contact forces = a n delta^(n-1)")


def check_ase(frames, ex, np, case, lammps):
    check(len(frames) == len(ex["times"]), f"{len(frames)} frames read, {len(ex['times'])} stored")
    n = grains_of(case)
    check(all(len(f) == n for f in frames), f"every frame has the scene's {n} grains")
    f0 = frames[-1]
    if box_x(case):
        check(abs(f0.cell[0][0] - box_x(case)) < 1e-12, f"cell's x side is the box width {box_x(case)}")
    check(list(f0.pbc) == [case != "1d", case == "3d", False], f"pbc {list(f0.pbc)}: periodic across the column only")
    pos = f0.get_positions()
    if box_x(case) and lammps:  # ASE wraps a dump's positions into the periodic cell
        pos[:, 0] = np.mod(pos[:, 0], box_x(case))
        ex["pos"][-1][:, 0] = np.mod(ex["pos"][-1][:, 0], box_x(case))
    check(close(np, pos, ex["pos"][-1], 1e-12), "positions equal run.h5's")
    if lammps:
        from ase.calculators.lammps import convert
        vel = convert(f0.get_velocities(), "velocity", "ASE", "metal")  # ASE reads a dump in LAMMPS metal units
        check(close(np, vel, ex["vel"][-1], 1e-9), "velocities equal run.h5's")
        check(close(np, f0.get_forces(), ex["net"][-1], 1e-8), "fx fy fz = the contact forces from run.h5's positions")
    else:
        check(close(np, f0.arrays["velocities"], ex["vel"][-1], 1e-12), "velocities equal run.h5's")
        check(close(np, f0.arrays["kinetic_energy"], ex["ke"][-1], 1e-12), "kinetic_energy = 1/2 m v^2")
        check(close(np, f0.arrays["contact_force"], ex["net"][-1], 1e-8), "contact_force = the contact forces from run.h5's positions")
        check(abs(f0.info["time"] - ex["times"][-1]) < 1e-12, "the frame's time is run.h5's")
        check("length r_c" in f0.info["units"], "units named in the frame")


def check_vtk(out, ex, np, case):
    vtk = need("vtk")
    from vtk.util.numpy_support import vtk_to_numpy
    files = sorted(x for x in os.listdir(out) if x.startswith("grains_"))
    check(len(files) == len(ex["times"]), f"{len(files)} grain files, {len(ex['times'])} stored")

    def read(name):
        r = vtk.vtkPolyDataReader()
        r.SetFileName(os.path.join(out, name))
        r.ReadAllVectorsOn()
        r.ReadAllScalarsOn()
        r.Update()
        return r.GetOutput()

    grains = read(files[-1])
    n = grains_of(case)
    check(grains.GetNumberOfPoints() == n and grains.GetNumberOfVerts() == n, f"{n} points, one vertex each")
    check(close(np, vtk_to_numpy(grains.GetPoints().GetData()), ex["pos"][-1], 1e-12), "points equal run.h5's positions")
    pd = grains.GetPointData()
    check(close(np, vtk_to_numpy(pd.GetArray("velocity")), ex["vel"][-1], 1e-12), "velocity equals run.h5's")
    check(close(np, vtk_to_numpy(pd.GetArray("kinetic_energy")), ex["ke"][-1], 1e-12), "kinetic_energy = 1/2 m v^2")
    check(close(np, vtk_to_numpy(pd.GetArray("contact_force")), ex["net"][-1], 1e-8), "contact_force from run.h5's positions")
    chains = read(files[-1].replace("grains_", "force_chains_"))
    c = ex["force"].shape[1]
    check(chains.GetNumberOfLines() == c, f"{c} force-chain lines, one per contact")
    check(close(np, vtk_to_numpy(chains.GetCellData().GetArray("force")), ex["force"][-1], 1e-8), "line force = a n delta^(n-1)")


def check_mdanalysis(path, ex, np, case):
    need("MDAnalysis")
    from MDAnalysis.coordinates.H5MD import H5MDReader
    try:
        r = H5MDReader(path, convert_units=False)
    except (ValueError, RuntimeError) as e:
        # MDAnalysis 2.4's H5MD reader takes 3D boxes only and units from its own table (nm, ps, ...);
        # run.h5 is H5MD in the column's dimension and its reduced units (r_c, tau), as the spec allows.
        if "3-dimensional" in str(e) or "not recognized" in str(e):
            skip(f"MDAnalysis {sys.modules['MDAnalysis'].__version__} refuses run.h5 for a limitation of its H5MD reader: {e}")
        raise
    check(r.n_atoms == grains_of(case), "MDAnalysis reads the scene's grains")
    check(r.n_frames == len(ex["times"]), "MDAnalysis reads every stored frame")
    r[len(ex["times"]) - 1]
    check(close(np, r.ts.positions, ex["pos"][-1], 1e-6), "MDAnalysis's positions equal run.h5's (float32)")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--grainpulse", required=True)
    ap.add_argument("--reader", required=True, choices=["h5md", "ase-extxyz", "ase-lammps", "vtk", "mdanalysis"])
    ap.add_argument("--case", required=True, choices=list(CASES))
    ap.add_argument("--out", required=True)
    opt = ap.parse_args()
    np = need("numpy")
    h5py = need("h5py")
    if opt.reader.startswith("ase"):
        need("ase")
        import ase.io
    out = os.path.join(opt.out, f"{opt.reader}-{opt.case}")
    shutil.rmtree(out, ignore_errors=True)
    keys = CASES[opt.case]["keys"] + STORE + ["run.until_depth=%d" % (CASES[opt.case]["rows"] * 2 // 3)]
    args = [opt.grainpulse, "run", "--quiet", "--out", os.path.join(out, "run")]
    for k in keys:
        args += ["--set", k]
    run(args)
    path = os.path.join(out, "run", "run.h5")
    with h5py.File(path, "r") as h5:
        ex = expected(h5, np, opt.case)
        if opt.reader == "h5md":
            check_h5md(h5, np, opt.case)
    check(len(ex["times"]) >= 3, f"{len(ex['times'])} snapshots stored (store.every = 0.2)")
    if opt.reader in FORMAT:
        exp = os.path.join(out, "export")
        run([opt.grainpulse, "export", path, "--format", FORMAT[opt.reader], "--out", exp, "--quiet"])
        if opt.reader == "vtk":
            check_vtk(exp, ex, np, opt.case)
        else:
            name = "snapshots.extxyz" if opt.reader == "ase-extxyz" else "snapshots.lammpstrj"
            fmt = "extxyz" if opt.reader == "ase-extxyz" else "lammps-dump-text"
            check_ase(ase.io.read(os.path.join(exp, name), index=":", format=fmt), ex, np, opt.case, opt.reader == "ase-lammps")
            # --times: the nearest stored snapshot, alone.
            one = os.path.join(out, "one")
            t = ex["times"][1] + 0.01
            run([opt.grainpulse, "export", path, "--format", FORMAT[opt.reader], "--times", str(t), "--out", one, "--quiet"])
            frames = ase.io.read(os.path.join(one, name), index=":", format=fmt)
            check(len(frames) == 1, f"--times {t} exports one frame")
    if opt.reader == "mdanalysis":
        check_mdanalysis(path, ex, np, opt.case)
    if failures:
        print(f"{len(failures)} check(s) failed")
        sys.exit(1)


if __name__ == "__main__":
    main()
