#!/usr/bin/python3
"""Write a LAMMPS input + data file for the column a grainpulse run built.

    lammps_column.py RUN.h5 OUTDIR --steps S [--sample-every K] [--trace] [--trace-rows]

1D, 2D and 3D columns (3D: H5MD dimension 3, periodic in x and y, gravity along −z).

The positions are grainpulse's exact ground state (/particles/column/ground_state/position),
written with 17 significant digits, and every physical parameter (n, a, g, mass, dt, impulse)
is read from the scene stored in run.h5 (/parameters attribute `scene`), so both programs run
the same column from the same numbers. Only n = 5/2 (Hertz) maps onto a LAMMPS pair style:

    pair_style gran/hertz/history  Kn 0 0 0 0 0   (no tangential force, no damping, no friction)

LAMMPS's Hertz force is Kn · δ · sqrt(δ R_i R_j/(R_i + R_j)); with diameters r_c = 1 that is
(Kn/2) δ^1.5, so Kn = 2 a n gives grainpulse's a n δ^(n-1).  compare-lammps.sh checks the force
of one overlapping pair against a n δ^1.5 before it times anything.

With --trace the input also writes front.txt: every K steps the id and squared speed of the
fastest free grain (compute reduce max ... replace), from which the pulse's arrival time at
each depth is read exactly as grainpulse's tracker defines it (the depth of the fastest grain).

With --trace-rows the input also writes front_rows.txt: every K steps (step 0 included) the id of
a grain in the free row of largest kinetic energy (m (vx² + vy²)/2 summed over the row's W grains,
i.e. of largest mean squared speed in a pristine column) and the row sums of that row and of the
rows just below and above it (clamped to the bottom and top rows; meaningless there). That is what grainpulse's PulseTracker reads (the fastest row and its
two neighbours, for the parabolic sub-row refinement), so the front and the arrival times can be
computed from LAMMPS's trajectory with grainpulse's own definition (tests/lammps/lammps_arrivals.py).
"""
import argparse
import math
import os
import sys
import tomllib

import h5py
import numpy as np


def scene_of(f):
    raw = f["parameters"].attrs["scene"]
    if isinstance(raw, bytes):
        raw = raw.decode()
    return tomllib.loads(raw)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("run_h5")
    ap.add_argument("outdir")
    ap.add_argument("--steps", type=int, required=True)
    ap.add_argument("--sample-every", type=int, default=10)
    ap.add_argument("--trace", action="store_true", help="write the fastest grain every K steps to front.txt")
    ap.add_argument("--trace-rows", action="store_true",
                    help="write the fastest row and its neighbours' speed sums every K steps to front_rows.txt")
    ap.add_argument("--neighbor-skin", type=float, default=0.05)
    args = ap.parse_args()

    with h5py.File(args.run_h5, "r") as f:
        sc = scene_of(f)
        pos = f["particles/column/ground_state/position"][:]
        mass = f["particles/column/mass"][:]
        present = f["particles/column/present"][:]

    col, phys = sc["column"], sc["physics"]
    dim = int(col["dimension"])
    n, a, g = float(phys["n"]), float(phys["a"]), float(phys["g"])
    if abs(n - 2.5) > 1e-12:
        sys.exit(f"lammps_column.py: physics.n = {n}: only n = 5/2 (Hertz) has a LAMMPS pair style")
    if not np.all(present == 1):
        sys.exit("lammps_column.py: the column has voids; only pristine columns are compared")
    dt = sc["integrator"]["dt"]
    if isinstance(dt, str):
        sys.exit("lammps_column.py: integrator.dt must be a number (the same dt for both programs)")
    v = float(sc["impulse"]["velocity"])
    # A layer: 1 grain (1D), a row of W (2D), W × B grains (3D, H5MD dimension 3: x, y, z).
    W = int(col["width"]) if dim >= 2 else 1
    B = int(col["breadth"]) if dim == 3 else 1
    per_layer = W * B
    N = pos.shape[0]
    rows = N // per_layer
    x = pos[:, 0] if dim >= 2 else np.zeros(N)
    y = pos[:, 1] if dim == 3 else np.zeros(N)
    z = pos[:, -1]

    os.makedirs(args.outdir, exist_ok=True)
    # Box: periodic in x (width W r_c) for the lattice; the 1D chain sits at x = 0 in a wide box.
    # LAMMPS 2D needs a periodic z; y is fixed with a margin the weak pulse never reaches.
    # 3D: periodic in x and y (the builder's box W r_c × B (√3/2) r_c), gravity along −z as in grainpulse.
    if dim >= 2:
        xlo, xhi, xb = 0.0, float(W), "p"
        x = np.mod(x, W)
    else:
        xlo, xhi, xb = -2.0, 2.0, "f"
    if dim == 3:
        box_y = B * (0.5 * math.sqrt(3.0))
        y = np.mod(y, box_y)
        lo_hi = [(xlo, xhi), (0.0, box_y), (float(z.min()) - 2.0, float(z.max()) + 2.0)]
        coords = np.stack([x, y, z], axis=1)
        bounds = f"boundary p p f"
    else:
        lo_hi = [(xlo, xhi), (float(z.min()) - 2.0, float(z.max()) + 2.0), (-0.5, 0.5)]
        coords = np.stack([x, z, np.zeros(N)], axis=1)
        bounds = f"boundary {xb} f p"
    down = 2 if dim == 3 else 1  # the vertical axis: LAMMPS z in 3D, y in its 2D runs

    data = os.path.join(args.outdir, "column.data")
    with open(data + ".tmp", "w") as out:
        out.write(f"grainpulse ground state: dim {dim}, W {W}, B {B}, rows {rows}, n {n}, a {a}, g {g}\n\n")
        out.write(f"{N} atoms\n1 atom types\n\n")
        for (lo, hi), ax in zip(lo_hi, "xyz"):
            out.write(f"{lo:.17g} {hi:.17g} {ax}lo {ax}hi\n")
        out.write("\nAtoms # sphere\n\n")
        for i in range(N):
            # id type diameter density x y z; mass is set per atom afterwards (set ... mass)
            out.write(f"{i + 1} 1 1.0 1.0 {coords[i, 0]:.17g} {coords[i, 1]:.17g} {coords[i, 2]:.17g}\n")
        out.write("\nVelocities\n\n")
        for i in range(N):
            vel = [0.0, 0.0, 0.0]
            vel[down] = -v if i // per_layer == rows - 1 else 0.0
            out.write(f"{i + 1} {vel[0]:.17g} {vel[1]:.17g} {vel[2]:.17g} 0.0 0.0 0.0\n")
    os.replace(data + ".tmp", data)

    masses = np.unique(mass)
    if masses.size != 1:
        sys.exit("lammps_column.py: mass defects are not compared")
    kn = 2.0 * a * n  # (Kn/2) δ^1.5 = a n δ^1.5 for unit diameters
    K = args.sample_every
    kind = {1: "1D chain", 2: f"2D triangular column W = {W}", 3: f"3D {col.get('stacking', 'fcc')} column {W} x {B}"}[dim]
    gravity = "0 0 -1" if dim == 3 else "0 -1 0"
    lines = [
        f"# grainpulse column for LAMMPS: {kind}, {rows} layers",
        "units lj", f"dimension {3 if dim == 3 else 2}", bounds, "atom_style sphere", "atom_modify map array",
        "comm_modify vel yes", f"read_data {os.path.basename(data)}", f"set type 1 mass {masses[0]:.17g}",
        f"group bottom id <= {per_layer}", "group free subtract all bottom",
        f"pair_style gran/hertz/history {kn:.17g} 0.0 0.0 0.0 0.0 0", "pair_coeff * *",
        f"neighbor {args.neighbor_skin} bin", "neigh_modify delay 0 every 1 check yes",
        # bottom grain(s) fixed: not integrated, no gravity; velocity Verlet on the rest
        "fix integrate free nve", f"fix weight free gravity {g:.17g} vector {gravity}",
        f"timestep {dt:.17g}",
    ]
    if args.trace:
        lines += ["variable gid atom id", "variable speed2 atom vx*vx+vy*vy" + ("+vz*vz" if dim == 3 else ""),
                  "compute front free reduce max v_gid v_speed2 replace 1 2",
                  f"fix front all ave/time {K} 1 {K} c_front[1] c_front[2] file front.txt"]
    if args.trace_rows and dim == 3:
        sys.exit("lammps_column.py: --trace-rows is written for 1D and 2D columns")
    if args.trace_rows:
        # Rows numbered 1..rows from the bottom (LAMMPS chunk ids start at 1); ids are grainpulse's
        # indices + 1, so row = floor((id - 1)/W) + 1, assigned once ("ids once"). Compiled computes
        # only (ke/atom, reduce/chunk): atom-style variables evaluated every K steps would cost more
        # than the force loop. Row sums are of ke = m v²/2 (the driver converts them back to v²).
        lines += [f"variable row atom floor((id-1)/{W})+1",
                  "compute rows all chunk/atom v_row nchunk once ids once discard no compress no",
                  "compute ke all ke/atom", "compute gid all property/atom id",
                  "compute rowke all reduce/chunk rows sum c_ke",
                  "compute rowke_atom all chunk/spread/atom rows c_rowke",
                  "compute frontrow free reduce max c_gid c_rowke_atom replace 1 2",
                  f"variable frow equal floor((c_frontrow[1]-1)/{W})+1",
                  "variable rbelow equal v_frow-1+(v_frow==1)", f"variable rabove equal v_frow+1-(v_frow=={rows})",
                  "variable kebelow equal c_rowke[v_rbelow]", "variable keabove equal c_rowke[v_rabove]",
                  f"fix frontrows all ave/time {K} 1 {K} c_frontrow[1] c_frontrow[2] v_kebelow v_keabove"
                  " file front_rows.txt format \" %.17g\""]
    lines += [f"thermo {max(args.steps // 10, 1)}", "thermo_style custom step time pe ke", f"run {args.steps}"]
    with open(os.path.join(args.outdir, "in.column"), "w") as out:
        out.write("\n".join(lines) + "\n")
    with open(os.path.join(args.outdir, "meta.txt"), "w") as out:
        # W: grains per layer, as the arrival helpers count ids into layers.
        out.write(f"dim {dim}\nW {per_layer}\nrows {rows}\nfree {N - per_layer}\ndt {dt!r}\nmass {float(masses[0])!r}\n")


if __name__ == "__main__":
    main()
