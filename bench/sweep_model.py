#!/usr/bin/env python3
"""How a 1000-run sweep of mixed sizes scales over N nodes, modelled from measured run times.

Input: timeline.json files of measured sweeps (grainpulse sweep writes one per sweep): per run its
expected cost (what the scheduler orders by) and how long it held its worker (handed out → row back,
so file writing and dispatch are included). A 1000-run sweep is drawn from those runs (bootstrap:
the measured mix of sizes, with the measured scatter between expected cost and time), then scheduled
the way grainpulse schedules it, on N nodes × C cores (one rank per core):

  dynamic  mpirun across all nodes: rank 0 hands the dearest expected run to whichever rank is free
  file     the same, but in the sweep file's order (what a plain queue would do; in bench/sweeps/mixed_1d.toml
           the smallest columns first), to show what the order buys
  shards   a Slurm job array of N tasks: each task's fixed share (dearest run to the least-loaded
           share, by expected cost), run dynamically on its node's C cores; then --merge

and reports the wall time, speedup, efficiency (run time / (workers × wall)) and the workers' idle
time at the end (waiting for the last runs), medians over --draws bootstrap draws. --check TIMELINE
replays a measured multi-worker sweep's runs through the same model and prints predicted against
measured wall time.

  bench/sweep_model.py T1.json [T2.json …] [--runs 1000] [--cores 2] [--nodes 1,2,4,8,16,32]
                       [--draws 40] [--latency 0.002] [--check T.json]
"""
import argparse
import heapq
import json
import math
import random
import statistics


def load(paths):
    runs = []
    for p in paths:
        t = json.load(open(p))
        for r in t["runs"]:
            if r.get("end_s") is not None and r.get("status") == "completed":
                runs.append((r["expected_cost"], r["end_s"] - r["start_s"], r["id"]))
    if not runs:
        raise SystemExit("sweep_model: no completed runs in " + ", ".join(paths))
    return runs


def bucket(cost):  # the scheduler compares costs in eighths of a factor 2 (src/sweep/schedule.cpp)
    return round(math.log2(max(cost, 1.0)) * 8)


def dearest_first(runs):
    return sorted(runs, key=lambda r: -bucket(r[0]))  # stable: ties keep their order


def list_schedule(runs, workers, latency):
    """Each run to the first free worker, in the given order. Returns (wall, idle at the end)."""
    free = [0.0] * workers
    heapq.heapify(free)
    for _, d, _ in runs:
        t = heapq.heappop(free)
        heapq.heappush(free, t + latency + d)
    wall = max(free)
    return wall, sum(wall - f for f in free)


def shards(runs, n, cores, latency):
    load = [0.0] * n
    parts = [[] for _ in range(n)]
    for r in dearest_first(runs):
        k = min(range(n), key=lambda i: load[i])
        load[k] += 2.0 ** (bucket(r[0]) / 8)
        parts[k].append(r)
    results = [list_schedule(dearest_first(p), cores, latency) for p in parts]
    wall = max(w for w, _ in results)
    idle = sum(i + cores * (wall - w) for w, i in results)
    return wall, idle


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("timelines", nargs="+")
    ap.add_argument("--runs", type=int, default=1000)
    ap.add_argument("--cores", type=int, default=2, help="cores (ranks) per node")
    ap.add_argument("--nodes", default="1,2,4,8,16,32")
    ap.add_argument("--draws", type=int, default=40)
    ap.add_argument("--latency", type=float, default=0.002, help="seconds from a row's arrival to the next hand-out")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--check", help="a measured multi-worker timeline to compare the model with")
    a = ap.parse_args()
    measured = load(a.timelines)
    times = sorted(d for _, d, _ in measured)
    rnd = random.Random(a.seed)
    print(f"Measured runs: {len(measured)} from {len(a.timelines)} sweep(s); time per run median "
          f"{statistics.median(times):.2f} s, mean {statistics.mean(times):.2f} s, max {times[-1]:.2f} s, "
          f"max/mean {times[-1] / statistics.mean(times):.1f}.")
    if a.check:
        t = json.load(open(a.check))
        workers = t["ranks"] * t["jobs"]
        # The same runs, with the 1-worker times, in the scheduler's order.
        by_id = {}
        for c, d, i in measured:
            by_id.setdefault(i, []).append(d)
        ids = [r["id"] for r in t["runs"]]
        replay = [(next(c for c, _, j in measured if j == i), statistics.median(by_id[i]), i) for i in ids if i in by_id]
        wall, idle = list_schedule(dearest_first(sorted(replay, key=lambda r: r[2])), workers, a.latency)
        print(f"Check: {a.check} ({workers} workers): predicted {wall:.1f} s from the 1-worker run times, measured "
              f"{t['wall_s']:.1f} s; idle at the end predicted {idle:.2f} s, measured {t['idle_at_end_s']:.2f} s.")
    print()
    print(f"Model: {a.runs} runs drawn from the measured ones, {a.cores} cores per node, medians of {a.draws} draws.")
    print()
    print("| nodes | ranks | total run time | wall (dynamic, dearest first) | speedup | efficiency | idle at the end | "
          "wall (file order) | wall (Slurm array, N shards) | bound max(Σ/W, longest) |")
    print("|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
    draws = [[rnd.choice(measured) for _ in range(a.runs)] for _ in range(a.draws)]
    base = None
    for n in (int(x) for x in a.nodes.split(",")):
        w = n * a.cores
        dyn, fifo, shard, bound, idle, eff, total = [], [], [], [], [], [], []
        for runs in draws:
            s = sum(d for _, d, _ in runs)
            wall, i = list_schedule(dearest_first(runs), w, a.latency)
            dyn.append(wall), idle.append(i / (w * wall)), eff.append(s / (w * wall)), total.append(s)
            fifo.append(list_schedule(sorted(runs, key=lambda r: r[2]), w, a.latency)[0])
            shard.append(shards(runs, n, a.cores, a.latency)[0])
            bound.append(max(s / w, max(d for _, d, _ in runs)))
        med = statistics.median
        base = base or med(dyn)
        print(f"| {n} | {w} | {med(total):.0f} s | {med(dyn):.1f} s | {base / med(dyn):.1f} | {med(eff):.2f} | "
              f"{100 * med(idle):.1f} % | {med(fifo):.1f} s | {med(shard):.1f} s | {med(bound):.1f} s |")


if __name__ == "__main__":
    main()
