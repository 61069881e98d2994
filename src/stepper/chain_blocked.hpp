// Temporal blocking for the 1D chain's Verlet step: several steps per pass over
// a cache-sized stretch of the chain, so a chain too large for the cache streams
// through memory once per pass instead of once per step.
//
// A grain's state after a step depends on its own state and its two neighbours'
// before it (the dependency reaches one grain per step). Two schemes use that:
//
// - One thread sweeps the chain once, in place (chain_verlet_pass_sweep): step
//   τ + 1 trails step τ by two grains, so the few hundred grains between the
//   first and the last step of the pass stay in L1.
// - A team cannot sweep in place across its parts' borders, so each thread
//   copies tiles (chain_verlet_pass_part): a tile [p, q) advanced by K steps needs
//   the state of [p − K, q + K) at the start, so it is copied with a halo of K + 1
//   grains each side into a buffer, where step τ integrates
//   [p − K + τ − 1, q + K − τ + 1) (a trapezoid: its edge grains read a neighbour one
//   step behind and are recomputed by the tile next to it), and [p, q) is copied
//   back. At the chain's real edges (the grain below the active region, which does
//   not move; the free surface) the trapezoid does not shrink. A halo must be read
//   before the tile next to it is copied back: each thread keeps the tile below in
//   its buffer until it has read the next one, and its first tile until the whole
//   team has read its halos (two barriers a pass).
//
// Both run the step kernels of chain_kernel.hpp on ranges of grains, so every
// grain gets exactly the arithmetic of a step-by-step run, in the same order:
// the results are the same bits (tests/stepper/test_chain_blocked.cpp).
#pragma once

#include <vector>

#include "model/force_law.hpp"
#include "stepper/chain_kernel.hpp"

namespace gp::kernel {

// Grains the one-thread sweep advances at a time (each of a pass's steps then covers them).
inline constexpr int kChainSweepBlock = 512;

// One thread's tile buffers: three tiles of (u, v, a) with their halos.
struct ChainTileScratch {
  std::vector<double> buf;
  long capacity = 0;  // grains per tile buffer
};

struct ChainPass {
  int lo = 1;              // first integrated grain (≥ 1; grain lo − 1 does not move during the pass)
  int steps = 1;           // Verlet steps in the pass
  int tile_grains = 1024;  // a part's tiles hold at least this many grains (all of it if fewer) and fewer than twice
};

// Sizes a thread's scratch for passes of up to max_steps steps over tiles of tile_grains.
void size_chain_scratch(ChainTileScratch& s, int tile_grains, int max_steps);

// The most steps (≤ steps) a pass over grains [lo, n) split into `parts` team parts can
// take: a halo of steps + 1 grains must lie within the next tile, so every tile must
// hold at least steps + 1 grains. Below 2, step one at a time.
int chain_pass_steps_fit(int lo, int n, int parts, int steps, int tile_grains);

// One thread alone, in place, without halos: grains [lo, n) advanced by `steps` steps in one
// sweep upwards, `block` grains at a time, in which step τ + 1 trails step τ by two grains.
// The kick of grain i in step τ reads u of i ± 1 after step τ's drift, so step τ's drift
// runs one grain ahead of its kick, and step τ + 1 may drift grain i only once step τ has
// kicked i + 1 (the last reader of u_i at step τ): two grains behind.
void chain_verlet_pass_sweep(const ChainView& c, const ContactLaw& law, double h, double dt, int lo, int steps,
                             int block);

// One thread's part [begin, end) of the grains [pass.lo, n) advanced by pass.steps Verlet
// steps. Called by every thread of a team (it waits at team barriers), or alone.
void chain_verlet_pass_part(const ChainView& c, const ContactLaw& law, double h, double dt, const ChainPass& pass,
                            long begin, long end, ChainTileScratch& scratch);

}  // namespace gp::kernel
