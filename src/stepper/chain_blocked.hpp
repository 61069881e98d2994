// Temporal blocking for the 1D chain's Verlet step: several steps per pass, so a
// chain too large for the cache streams through memory once per pass instead of
// once per step.
//
// A grain's step needs only its own state and its two neighbours' displacements
// after this step's drift. A pass sweeps the chain upwards once, in place,
// `block` grains at a time, with step τ + 1 trailing step τ by two grains: step
// τ's drift runs one grain ahead of its kick (the kick of grain i reads u of i ± 1),
// and step τ + 1 may drift grain i only once step τ has kicked i + 1, the last
// reader of u_i at step τ. The few hundred grains between the pass's first and
// last step stay in L1.
//
// A team sweeps its parts side by side. The grain just outside a part belongs to
// the next part, which that thread is sweeping meanwhile, so the kicks at a
// part's edges read ghosts instead: u of the two grains at each border after each
// step's drift, computed before the team starts on a copy of the 2K + 2 grains
// around the border (a trapezoid: each step integrates the part of the copy whose
// previous step is exact, one grain fewer at each side every step).
//
// Everything runs the step kernels of chain_kernel.hpp on ranges of grains, so
// every grain gets exactly the arithmetic of a step-by-step run, in the same
// order: the results are the same bits (tests/stepper/test_chain_blocked.cpp).
#pragma once

#include <vector>

#include "model/force_law.hpp"
#include "stepper/chain_kernel.hpp"

namespace gp::kernel {

// Grains a sweep advances at a time (each of the pass's steps then covers them).
inline constexpr int kChainSweepBlock = 512;

// The most steps (≤ steps) a pass over grains [lo, n) split into `parts` team parts can
// take: a border's ghosts are computed from the K + 1 grains either side of it, which
// must lie in the two parts beside it. Below 2, step one at a time.
int chain_pass_steps_fit(int lo, int n, int parts, int steps);

// The ghosts of the border at grain b (parts [.., b) and [b, ..)) for a pass of `steps`
// steps over grains [lo, n): ghosts[τ] = u of grain b − 1 and ghosts[steps + τ] = u of grain
// b after step τ + 1's drift. buf is scratch (resized once to its largest size).
void chain_border_ghosts(const ChainView& c, const ContactLaw& law, double h, double dt, int lo, int steps, int b,
                         double* ghosts, std::vector<double>& buf);

// Velocities a pass hands to observers that read steps inside it (Stepper::step_many's
// StepRecording): after step τ's kick, v of grains [lo, hi) to at[τ][0 … hi − lo), unless at[τ]
// is null. A part records only its own grains.
struct ChainPassRecord {
  int lo = 0, hi = 0;
  double* const* at = nullptr;  // one per step of the pass
};

// One pass of `steps` Verlet steps over the part [begin, end) of grains [lo, n), in place.
// below (begin > lo) and above (end < n): the ghosts of the part's lower and upper border
// (chain_border_ghosts' u of grain begin − 1, and u of grain end); null at the chain's edges.
void chain_verlet_pass_sweep(const ChainView& c, const ContactLaw& law, double h, double dt, int begin, int end,
                             int steps, const double* below, const double* above,
                             const ChainPassRecord* record = nullptr);

}  // namespace gp::kernel
