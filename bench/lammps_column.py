#!/usr/bin/python3
"""Write a LAMMPS input + data file for the column a grainpulse run built.

    lammps_column.py RUN.h5 OUTDIR --steps S [--sample-every K] [--trace] [--trace-rows]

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
    W = int(col["width"]) if dim == 2 else 1
    N = pos.shape[0]
    rows = N // W
    x = pos[:, 0] if dim == 2 else np.zeros(N)
    z = pos[:, -1]

    os.makedirs(args.outdir, exist_ok=True)
    # Box: periodic in x (width W r_c) for the lattice; the 1D chain sits at x = 0 in a wide box.
    # LAMMPS 2D needs a periodic z; y is fixed with a margin the weak pulse never reaches.
    if dim == 2:
        xlo, xhi, xb = 0.0, float(W), "p"
        x = np.mod(x, W)
    else:
        xlo, xhi, xb = -2.0, 2.0, "f"
    ylo, yhi = float(z.min()) - 2.0, float(z.max()) + 2.0

    data = os.path.join(args.outdir, "column.data")
    with open(data + ".tmp", "w") as out:
        out.write(f"grainpulse ground state: dim {dim}, W {W}, rows {rows}, n {n}, a {a}, g {g}\n\n")
        out.write(f"{N} atoms\n1 atom types\n\n")
        out.write(f"{xlo:.17g} {xhi:.17g} xlo xhi\n{ylo:.17g} {yhi:.17g} ylo yhi\n-0.5 0.5 zlo zhi\n\nAtoms # sphere\n\n")
        for i in range(N):
            # id type diameter density x y z; mass is set per atom afterwards (set ... mass)
            out.write(f"{i + 1} 1 1.0 1.0 {x[i]:.17g} {z[i]:.17g} 0.0\n")
        out.write("\nVelocities\n\n")
        for i in range(N):
            vy = -v if i // W == rows - 1 else 0.0
            out.write(f"{i + 1} 0.0 {vy:.17g} 0.0 0.0 0.0 0.0\n")
    os.replace(data + ".tmp", data)

    masses = np.unique(mass)
    if masses.size != 1:
        sys.exit("lammps_column.py: mass defects are not compared")
    kn = 2.0 * a * n  # (Kn/2) δ^1.5 = a n δ^1.5 for unit diameters
    K = args.sample_every
    lines = [
        f"# grainpulse column for LAMMPS: {'1D chain' if dim == 1 else f'2D triangular column W = {W}'}, {rows} rows",
        "units lj", "dimension 2", f"boundary {xb} f p", "atom_style sphere", "atom_modify map array",
        "comm_modify vel yes", f"read_data {os.path.basename(data)}", f"set type 1 mass {masses[0]:.17g}",
        f"group bottom id <= {W}", "group free subtract all bottom",
        f"pair_style gran/hertz/history {kn:.17g} 0.0 0.0 0.0 0.0 0", "pair_coeff * *",
        f"neighbor {args.neighbor_skin} bin", "neigh_modify delay 0 every 1 check yes",
        # bottom grain(s) fixed: not integrated, no gravity; velocity Verlet on the rest
        "fix integrate free nve", f"fix weight free gravity {g:.17g} vector 0 -1 0",
        f"timestep {dt:.17g}",
    ]
    if args.trace:
        lines += ["variable gid atom id", "variable speed2 atom vx*vx+vy*vy",
                  "compute front free reduce max v_gid v_speed2 replace 1 2",
                  f"fix front all ave/time {K} 1 {K} c_front[1] c_front[2] file front.txt"]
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
        out.write(f"dim {dim}\nW {W}\nrows {rows}\nfree {N - W}\ndt {dt!r}\nmass {float(masses[0])!r}\n")


if __name__ == "__main__":
    main()
