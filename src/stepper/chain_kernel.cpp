#include "stepper/chain_kernel.hpp"

#include <algorithm>

#include "stepper/kernel_law.hpp"

namespace gp::kernel {

namespace {

GP_INLINE void drift(const ChainView& c, double h, double dt, int begin, int end) {
  double* __restrict u = c.u;
  double* __restrict v = c.v;
  const double* __restrict a = c.a;
  for (int i = begin; i < end; ++i) {
    v[i] += h * a[i];
    u[i] += dt * v[i];
  }
}

// Grains [b, e) of one block (e − b ≤ kChainBlock): contacts b−1 … min(e, n−1)−1.
// below / above, when given, stand for u[b−1] / u[e]: grains of another thread's
// part, which that thread is drifting meanwhile (their drifted values, computed
// before the team started with drift's arithmetic, so the same bits).
template <class Law>
GP_INLINE void block_accelerations(const ChainView& c, const Law& law, int b, int e, bool kick, double h,
                                   const double* below = nullptr, const double* above = nullptr) {
  const int n = c.n;
  const double* __restrict u = c.u;
  const double* __restrict d0 = c.delta0;
  const double* __restrict f0 = c.f0;
  const double* __restrict im = c.inv_mass;
  double* __restrict a = c.a;
  double df[kChainBlock + 1];
  const int ce = std::min(e, n - 1);  // contacts [b−1, ce)
  if (above && ce != e) above = nullptr;  // the surface grain has no contact above it
  const int c_lo = b - 1 + (below ? 1 : 0), c_hi = ce - (above ? 1 : 0);
  for (int cc = c_lo; cc < c_hi; ++cc) df[cc - (b - 1)] = force_of_overlap(law, d0[cc] - (u[cc + 1] - u[cc])) - f0[cc];
  if (below) df[0] = force_of_overlap(law, d0[b - 1] - (u[b] - *below)) - f0[b - 1];
  if (above) df[ce - b] = force_of_overlap(law, d0[ce - 1] - (*above - u[ce - 1])) - f0[ce - 1];
  const int inner_end = std::min(e, n - 1);
  for (int i = b; i < inner_end; ++i) a[i] = (df[i - b] - df[i - b + 1]) * im[i];
  if (e == n) a[n - 1] = df[n - 1 - b] * im[n - 1];  // the surface grain: nothing above it
  if (c.residual) {
    const double* __restrict res = c.residual;
    for (int i = b; i < e; ++i) a[i] += res[i] * im[i];
  }
  if (kick) {
    double* __restrict v = c.v;
    for (int i = b; i < e; ++i) v[i] += h * a[i];
  }
}

template <class Law>
GP_INLINE void accelerations(const ChainView& c, const Law& law, int begin, int end, bool kick, double h) {
  for (int b = begin; b < end; b += kChainBlock) block_accelerations(c, law, b, std::min(end, b + kChainBlock), kick, h);
}

}  // namespace

GP_SIMD_CLONES
void chain_drift(const ChainView& c, double h, double dt, int begin, int end) { drift(c, h, dt, begin, end); }

GP_SIMD_CLONES
void chain_accelerations(const ChainView& c, const ContactLaw& p, int begin, int end, bool kick, double h) {
  if (begin >= end) return;
  dispatch_kernel_law(p, [&](const auto& law) GP_INLINE_LAMBDA {
    accelerations(c, law, begin, end, kick, h);
  });
}

GP_SIMD_CLONES
void chain_verlet_fused(const ChainView& c, const ContactLaw& p, double h, double dt, int lo) {
  chain_verlet_fused_part(c, p, h, dt, lo, c.n, nullptr, nullptr);
}

GP_SIMD_CLONES
void chain_verlet_fused_part(const ChainView& c, const ContactLaw& p, double h, double dt, int begin, int end,
                             const double* below, const double* above) {
  if (begin >= end) return;
  dispatch_kernel_law(p, [&](const auto& law) GP_INLINE_LAMBDA {
    // Block k's forces need u up to its first grain above, so drift runs one block ahead.
    drift(c, h, dt, begin, std::min(end, begin + kChainBlock));
    for (int b = begin; b < end; b += kChainBlock) {
      const int e = std::min(end, b + kChainBlock);
      drift(c, h, dt, e, std::min(end, e + kChainBlock));
      block_accelerations(c, law, b, e, true, h, b == begin ? below : nullptr, e == end ? above : nullptr);
    }
  });
}

GP_SIMD_CLONES
void chain_kick_part(const ChainView& c, const ContactLaw& p, double h, int begin, int end, const double* below,
                     const double* above) {
  if (begin >= end) return;
  dispatch_kernel_law(p, [&](const auto& law) GP_INLINE_LAMBDA {
    for (int b = begin; b < end; b += kChainBlock) {
      const int e = std::min(end, b + kChainBlock);
      block_accelerations(c, law, b, e, true, h, b == begin ? below : nullptr, e == end ? above : nullptr);
    }
  });
}

double chain_drifted_u(const ChainView& c, double h, double dt, int i) {
  // drift()'s arithmetic for one grain, without storing it.
  const double v = c.v[i] + h * c.a[i];
  return c.u[i] + dt * v;
}

}  // namespace gp::kernel
