#!/usr/bin/python3
"""Helpers for compare-lammps.sh (parsing and statistics only; no timing happens here).

  compare_lammps_stats.py lammps-rate LOG META          -> "rate steps loop_s cpu_s" (free grains × steps / loop time)
  compare_lammps_stats.py ours-rate SUMMARY.json        -> "real effective steps wall_step_s"
  compare_lammps_stats.py arrival-lammps FRONT META D…  -> arrival times at depths D (tracker's definition)
  compare_lammps_stats.py arrival-ours RUN.h5 D…        -> arrival times at depths D from /observables/arrival_time
  compare_lammps_stats.py report RESULTS.tsv ARRIVALS.tsv
"""
import json
import re
import statistics
import sys


def meta(path):
    m = {}
    for line in open(path):
        k, v = line.split()
        m[k] = v
    return m


def lammps_rate(log, meta_path):
    mt = meta(meta_path)
    text = open(log).read()
    hits = re.findall(r"Loop time of ([0-9.eE+-]+) on (\d+) procs for (\d+) steps with (\d+) atoms", text)
    if not hits:
        sys.exit(f"compare_lammps_stats.py: no 'Loop time' line in {log}")
    loop_s, procs, steps, atoms = hits[-1]
    loop_s, steps = float(loop_s), int(steps)
    free = int(mt["free"])
    cpu = re.findall(r"([0-9.]+)% CPU use with", text)
    cpu_s = loop_s * float(cpu[-1]) / 100.0 if cpu else loop_s
    print(f"{free * steps / loop_s:.6e} {steps} {loop_s:.6f} {cpu_s:.6f}")


def ours_rate(summary):
    j = json.load(open(summary))
    if j.get("status") != "completed":
        sys.exit(f"compare_lammps_stats.py: {summary}: status {j.get('status')}")
    print(f"{j['grain_steps_per_s']:.6e} {j['grain_steps_per_s_effective']:.6e} {j['steps']} {j['wall_step_s']:.6f}")


def envelope_arrivals(samples, depths):
    """samples: (time, depth) in time order. First time the running maximum of the front depth reaches each
    depth, linearly interpolated between samples, exactly as grainpulse's arrival_times() does."""
    out = {}
    reached, t_prev = samples[0][1], samples[0][0]
    todo = sorted(depths)
    for d in list(todo):
        if d <= reached:
            out[d] = t_prev
            todo.remove(d)
    for t, d in samples[1:]:
        if d > reached:
            for z in list(todo):
                if z <= d:
                    out[z] = t_prev + (z - reached) / (d - reached) * (t - t_prev)
                    todo.remove(z)
            reached = d
        t_prev = t
    return [out.get(d, float("nan")) for d in depths]


def arrival_lammps(front, meta_path, depths):
    mt = meta(meta_path)
    W, rows, dt = int(mt["W"]), int(mt["rows"]), float(mt["dt"])
    samples = []
    for line in open(front):
        if line.startswith("#"):
            continue
        step, gid, _speed2 = line.split()
        row = (int(float(gid)) - 1) // W
        samples.append((int(step) * dt, rows - 1 - row))
    print(" ".join(f"{t:.6f}" for t in envelope_arrivals(samples, depths)))


def arrival_ours(run_h5, depths):
    import h5py
    with h5py.File(run_h5, "r") as f:
        T = f["observables/arrival_time"][:]
    print(" ".join(f"{T[int(d)]:.6f}" if int(d) < len(T) else "nan" for d in depths))


def report(results, arrivals):
    rows = [l.split() for l in open(results) if l.strip() and not l.startswith("#")]
    cases = []
    for r in rows:
        if r[0] not in cases:
            cases.append(r[0])
    ok = True
    for case in cases:
        R = [r for r in rows if r[0] == case]
        by, cpu = {}, {}
        for r in R:
            variant, pair, real, eff, steps = r[1], int(r[2]), float(r[3]), float(r[4]), int(r[5])
            by.setdefault(variant, {})[pair] = (real, eff)
            if len(r) > 7:
                cpu.setdefault(variant, {})[pair] = float(r[7]) / steps  # CPU seconds per step
        lam = by["lammps"]
        pairs = sorted(lam)
        print(f"\n== {case}: grain-steps/s per run (pair: " + ", ".join(map(str, pairs)) + ")")
        for variant in ("lammps", "ours-full", "ours-active"):
            if variant not in by:
                continue
            reals = [by[variant][p][0] for p in pairs]
            effs = [by[variant][p][1] for p in pairs]
            line = f"  {variant:12s} real " + " ".join(f"{x:.3e}" for x in reals) + f"   median {statistics.median(reals):.3e}"
            if variant == "ours-active":
                line += "\n  " + " " * 12 + " eff  " + " ".join(f"{x:.3e}" for x in effs) + f"   median {statistics.median(effs):.3e}"
            print(line)
        print("  median of the per-pair ratios (ours / LAMMPS, same pair):")
        if "ours-full" in by:
            q = statistics.median(by["ours-full"][p][0] / lam[p][0] for p in pairs)
            print(f"    like for like, every grain integrated (run.active_region=false): {q:7.1f}x")
        if "ours-active" in by:
            q = statistics.median(by["ours-active"][p][0] / lam[p][0] for p in pairs)
            qe = statistics.median(by["ours-active"][p][1] / lam[p][0] for p in pairs)
            print(f"    active region, grains actually integrated per second:          {q:7.1f}x")
            print(f"    active region, effective (as if all grains integrated):        {qe:7.1f}x   (time-to-answer ratio)")
        if "lammps" in cpu and "ours-full" in cpu:
            q = statistics.median(cpu["lammps"][p] / cpu["ours-full"][p] for p in pairs)
            qa = statistics.median(cpu["lammps"][p] / cpu["ours-active"][p] for p in pairs) if "ours-active" in cpu else float("nan")
            print("  median CPU-time ratios (LAMMPS loop CPU / grainpulse whole-process CPU, per step; grainpulse CPU includes start-up and output):")
            print(f"    like for like (run.active_region=false): {q:7.1f}x     active region: {qa:7.1f}x")
    print("\n== pulse arrival times (front = fastest grain/row, first arrival, same definition on both sides)")
    for l in open(arrivals):
        if not l.strip() or l.startswith("#"):
            continue
        case, depth, t_lmp, t_ours = l.split()
        t_lmp, t_ours = float(t_lmp), float(t_ours)
        rel = abs(t_ours - t_lmp) / t_lmp if t_lmp == t_lmp and t_lmp > 0 else float("nan")
        tol = 1e-3 if case == "3d" else 5e-3  # issue 14 asks 1e-3 of the 3D column
        good = rel <= tol
        ok &= good
        print(f"  {case:4s} depth {depth:>5s}: LAMMPS t = {t_lmp:10.4f}   grainpulse t = {t_ours:10.4f}   "
              f"rel. diff {rel:.2e}  {f'ok (<= {tol:g})' if good else f'DISAGREE (> {tol:g})'}")
    return 0 if ok else 1


if __name__ == "__main__":
    cmd, args = sys.argv[1], sys.argv[2:]
    if cmd == "lammps-rate":
        lammps_rate(*args)
    elif cmd == "ours-rate":
        ours_rate(*args)
    elif cmd == "arrival-lammps":
        arrival_lammps(args[0], args[1], [float(d) for d in args[2:]])
    elif cmd == "arrival-ours":
        arrival_ours(args[0], [float(d) for d in args[1:]])
    elif cmd == "report":
        sys.exit(report(*args))
    else:
        sys.exit(__doc__)
