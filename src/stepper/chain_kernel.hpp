// 1D chain kernels: grain i sits on grain i−1; contact c joins grains c and c+1.
//
// Contact forces relative to the ground state, Δf_c = f(δ0_c − (u_{c+1} − u_c)) − f0_c,
// give a_i = (Δf_{i−1} − Δf_i)/m_i (the top grain has no Δf above it). The
// kernels work block by block (kChainBlock grains) with the block's contact
// forces in a stack buffer, so every loop is a short vectorised pass over data
// in L1, and a block depends only on its own grains and the one below and above:
// the same grain gets the same arithmetic whatever the blocking or threads.
#pragma once

#include "model/force_law.hpp"

namespace gp::kernel {

inline constexpr int kChainBlock = 256;

struct ChainView {
  int n = 0;                          // grains (the fixed bottom grain 0 included)
  const double* delta0 = nullptr;     // ground-state overlap per contact
  const double* f0 = nullptr;         // f(δ0) per contact (same law as the kernel)
  const double* inv_mass = nullptr;   // per grain (0: fixed)
  const double* residual = nullptr;   // static net force per grain, nullptr for exact ground states
  double* u = nullptr;                // displacement from the ground state
  double* v = nullptr;
  double* a = nullptr;
};

// Verlet's first half: v += h·a, u += dt·v for grains [begin, end).
void chain_drift(const ChainView& c, double h, double dt, int begin, int end);

// Accelerations of grains [begin, end), begin ≥ 1 (needs u of grains begin−1 … end).
// With kick, also v += h·a (Verlet's second half) for those grains.
void chain_accelerations(const ChainView& c, const ContactLaw& law, int begin, int end, bool kick, double h);

// A whole Verlet step for grains [lo, n) in one pass: drift block k+1, then
// forces and kick for block k. Same result as drift + chain_accelerations(kick).
void chain_verlet_fused(const ChainView& c, const ContactLaw& law, double h, double dt, int lo);

// The same step for one thread's part [begin, end) of the grains [lo, n): below and
// above, when not null, hold the drifted u of grains begin−1 and end (which the
// parts next to it drift meanwhile; chain_drifted_u gives them), so the parts
// never wait for one another.
void chain_verlet_fused_part(const ChainView& c, const ContactLaw& law, double h, double dt, int begin, int end,
                             const double* below, const double* above);

// Accelerations and kick (v += h·a) of grains [begin, end), begin ≥ 1: chain_accelerations with
// kick, where below / above, when not null, stand for u of grains begin − 1 and end.
void chain_kick_part(const ChainView& c, const ContactLaw& law, double h, int begin, int end, const double* below,
                     const double* above);

// u of grain i after drift (v += h·a, u += dt·v), with drift's arithmetic, not stored.
double chain_drifted_u(const ChainView& c, double h, double dt, int i);

}  // namespace gp::kernel
