#!/usr/bin/python3
"""grainpulse against an independent engine: the same column run by LAMMPS (gran/hertz/history).

    lammps_arrivals.py --grainpulse BIN --case 1d|2d --out DIR [--tolerance REL]

1. `grainpulse run` a short pristine column (n = 5/2, a = 1e4, g = 0.01, m = 1, weak kick v = 0.01
   of the top grain/row, velocity Verlet at the fixed dt = 1e-3; 2D: W = 8, periodic in x), with its
   defaults otherwise (front sampling interval, front search window).
2. bench/lammps_column.py writes LAMMPS's data file from that run's exact ground state (run.h5) and an
   input that runs `lmp` serially for exactly as many steps and samples, every K steps (K read from
   grainpulse's front track), the free row of largest mean squared speed and its two neighbours.
3. From LAMMPS's samples the front is formed with grainpulse's definition (PulseTracker: the fastest
   row, refined by a parabola through the speeds of it and its neighbours; depth = rows above it), and
   the arrival time at depth z is the first time the front's running maximum reaches z, linearly
   interpolated between samples (observers/speed_profile.cpp). grainpulse's arrival times are its own
   /observables/arrival_time. Both must agree at three depths within --tolerance (relative).

Exit 0: agreement; 1: disagreement or a broken run; 77: skipped (no `lmp`, or no h5py/numpy), with the
reason printed. GP_LMP=/path/to/lmp overrides the LAMMPS binary found on PATH (a missing file skips).
"""
import argparse
import json
import math
import os
import shutil
import subprocess
import sys
import time
import tomllib

SKIP = 77
HERE = os.path.dirname(os.path.abspath(__file__))
SOURCE = os.path.abspath(os.path.join(HERE, "..", ".."))
LAMMPS_COLUMN = os.path.join(SOURCE, "bench", "lammps_column.py")

# The two columns. Depths: three per column, spread over the run, all well below the surface
# layer where the weak kick is still a nonlinear solitary wave.
CASES = {
    "1d": dict(keys=["column.dimension=1", "column.grains=2000", "run.until_depth=1520"],
               depths=[300, 900, 1500]),
    "2d": dict(keys=["column.dimension=2", "column.width=8", "column.grains=400", "run.until_depth=320"],
               depths=[100, 200, 300]),
}
COMMON = ["physics.n=2.5", "physics.a=1e4", "physics.g=0.01", "physics.mass=1", "impulse.velocity=0.01",
          "integrator.method=verlet", "integrator.dt=1e-3", "run.threads=1", "render.snapshots=false"]


def skip(reason):
    print(f"SKIPPED: {reason}")
    sys.exit(SKIP)


def fail(reason):
    print(f"FAILED: {reason}")
    sys.exit(1)


def find_lmp():
    override = os.environ.get("GP_LMP")
    if override is not None:
        if not (os.path.isfile(override) and os.access(override, os.X_OK)):
            skip(f"GP_LMP={override} is not an executable file (LAMMPS absent); "
                 "scripts/install-deps.sh installs Debian's lammps")
        return override
    lmp = shutil.which("lmp")
    if lmp is None:
        skip("LAMMPS (`lmp`) is not on PATH; scripts/install-deps.sh installs Debian's lammps")
    return lmp


def front_from_lammps(path, W, rows, dt, mass):
    """(step, time, depth, row) per sample, exactly as PulseTracker::sample forms it from the row speeds.
    front_rows.txt holds row sums of m v²/2: the row mean of v² is 2 sum/(m W)."""
    track = []
    for line in open(path):
        if line.startswith("#") or not line.strip():
            continue
        step, gid, ke_best, ke_below, ke_above = line.split()
        step = int(step)
        best = (int(float(gid)) - 1) // W  # 0-based row from the bottom, as in grainpulse
        s0 = math.sqrt(2.0 * float(ke_best) / (mass * W))  # row mean of v², then the speed
        offset = 0.0
        if 1 < best < rows - 1:
            sm = math.sqrt(2.0 * float(ke_below) / (mass * W))
            sp = math.sqrt(2.0 * float(ke_above) / (mass * W))
            denom = sm - 2.0 * s0 + sp
            if denom < 0.0:
                offset = min(max(0.5 * (sm - sp) / denom, -0.5), 0.5)
        track.append((step, step * dt, float(rows - 1 - best) - offset, best))
    return track


def arrival_times(track, depths):
    """observers/speed_profile.cpp arrival_times(): first time the running maximum of the depth reaches z."""
    out = {}
    reached, t_prev = track[0][2], track[0][1]
    todo = sorted(depths)
    for z in list(todo):
        if z <= reached:
            out[z] = t_prev
            todo.remove(z)
    for _, t, d, _ in track[1:]:
        if d > reached:
            for z in list(todo):
                if z <= d:
                    out[z] = t_prev + (z - reached) / (d - reached) * (t - t_prev)
                    todo.remove(z)
            reached = d
        t_prev = t
    return [out.get(z, float("nan")) for z in depths]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--grainpulse", required=True)
    ap.add_argument("--case", choices=sorted(CASES), required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("--tolerance", type=float, required=True, help="bound on |t_lammps/t_grainpulse - 1|")
    args = ap.parse_args()

    lmp = find_lmp()
    try:
        import h5py  # noqa: F401  (lammps_column.py needs it too)
        import numpy as np
    except ImportError as e:
        skip(f"python3 lacks {e.name} (apt-get install python3-h5py python3-numpy; scripts/install-deps.sh)")

    case = CASES[args.case]
    out = os.path.abspath(os.path.join(args.out, args.case))
    shutil.rmtree(out, ignore_errors=True)
    os.makedirs(out)
    t_start = time.monotonic()

    # --- grainpulse -----------------------------------------------------------------------------------
    gp_dir = os.path.join(out, "grainpulse")
    cmd = [args.grainpulse, "run", "--out", gp_dir, "--quiet"]
    for k in COMMON + case["keys"]:
        cmd += ["--set", k]
    t0 = time.monotonic()
    r = subprocess.run(cmd, capture_output=True, text=True)
    t_gp = time.monotonic() - t0
    if r.returncode != 0:
        fail(f"grainpulse run exited {r.returncode}:\n{r.stdout}{r.stderr}")
    summary = json.load(open(os.path.join(gp_dir, "summary.json")))
    if summary.get("status") != "completed":
        fail(f"grainpulse run: status {summary.get('status')}")
    steps = int(summary["steps"])
    with h5py.File(os.path.join(gp_dir, "run.h5"), "r") as f:
        T_gp = f["observables/arrival_time"][:]
        gp_steps = f["observables/pulse_front/depth/step"][:]
        gp_depth = f["observables/pulse_front/depth/value"][:]
        raw = f["parameters"].attrs["scene"]
        scene = tomllib.loads(raw.decode() if isinstance(raw, bytes) else raw)
    K = int(gp_steps[1] - gp_steps[0])
    if not np.all(np.diff(gp_steps) == K) or gp_steps[0] != 0:
        fail(f"grainpulse's front samples are not every {K} steps from step 0")

    # --- LAMMPS -----------------------------------------------------------------------------------------
    lmp_dir = os.path.join(out, "lammps")
    r = subprocess.run([sys.executable, LAMMPS_COLUMN, os.path.join(gp_dir, "run.h5"), lmp_dir,
                        "--steps", str(steps), "--sample-every", str(K), "--trace-rows"],
                       capture_output=True, text=True)
    if r.returncode != 0:
        fail(f"lammps_column.py exited {r.returncode}:\n{r.stdout}{r.stderr}")
    meta = dict(line.split() for line in open(os.path.join(lmp_dir, "meta.txt")))
    W, rows, dt, mass = int(meta["W"]), int(meta["rows"]), float(meta["dt"]), float(meta["mass"])
    t0 = time.monotonic()
    r = subprocess.run([lmp, "-in", "in.column", "-log", "log.lammps", "-echo", "none", "-screen", "none"],
                       cwd=lmp_dir, capture_output=True, text=True)
    t_lmp = time.monotonic() - t0
    if r.returncode != 0:
        log = os.path.join(lmp_dir, "log.lammps")
        tail = "".join(open(log).readlines()[-5:]) if os.path.exists(log) else ""
        fail(f"{lmp} exited {r.returncode}:\n{r.stdout}{r.stderr}{tail}(log: {log})")
    track = front_from_lammps(os.path.join(lmp_dir, "front_rows.txt"), W, rows, dt, mass)
    if len(track) != len(gp_steps) or any(s != g for (s, _, _, _), g in zip(track, gp_steps)):
        fail(f"LAMMPS sampled {len(track)} times, grainpulse {len(gp_steps)}: not the same steps")

    # grainpulse searches a window around the last front (analysis.track_window rows ahead, 16 behind);
    # the LAMMPS samples are the global fastest row. They are the same definition exactly when the global
    # fastest row always lies inside that window: check it rather than assume it.
    window = int(scene["analysis"]["track_window"])
    prev = rows - 1
    for step, _, _, best in track:
        if window > 0 and not (prev - window <= best <= prev + min(window, 16)):
            fail(f"step {step}: LAMMPS's fastest row {best} lies outside grainpulse's search window "
                 f"around row {prev}: the two fronts are not the same observable here")
        prev = best

    T_lmp = arrival_times(track, case["depths"])
    rels = []
    print(f"== {args.case}: {' '.join(case['keys'])}; {steps} steps, front sampled every {K} steps")
    print(f"   wall: grainpulse {t_gp:.2f} s, LAMMPS {t_lmp:.2f} s ({lmp}, serial)")
    dmax = float(np.max(np.abs(np.array([d for _, _, d, _ in track]) - gp_depth)))
    print(f"   front track, largest |depth_lammps - depth_grainpulse| over {len(track)} samples: {dmax:.3e} rows")
    for z, tl in zip(case["depths"], T_lmp):
        tg = float(T_gp[z]) if z < len(T_gp) else float("nan")
        rel = abs(tl / tg - 1.0) if tg > 0 else float("nan")
        rels.append(rel)
        print(f"   depth {z:5d}: t_lammps = {tl:.12f}  t_grainpulse = {tg:.12f}  |t_lammps/t_gp - 1| = {rel:.3e}")
    worst = float("nan") if any(math.isnan(x) for x in rels) else max(rels)
    print(f"   largest relative difference {worst:.3e}, tolerance {args.tolerance:.1e}; total {time.monotonic() - t_start:.1f} s")
    if not (worst <= args.tolerance):
        fail(f"arrival times differ by {worst:.3e} > {args.tolerance:.1e}")
    print("PASSED")


if __name__ == "__main__":
    main()
