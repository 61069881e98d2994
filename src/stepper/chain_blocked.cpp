#include "stepper/chain_blocked.hpp"

#include <algorithm>
#include <cstring>
#include <type_traits>

#include "stepper/kernel_law.hpp"

namespace gp::kernel {

int chain_pass_steps_fit(int lo, int n, int parts, int steps) {
  if (parts <= 1) return steps;
  const int smallest_part = std::max(0, n - lo) / parts;
  return std::min(steps, smallest_part - 1);
}

void chain_border_ghosts(const ChainView& c, const ContactLaw& law, double h, double dt, int lo, int steps, int b,
                         double* ghosts, std::vector<double>& buf) {
  // The copy holds grains [base, end): K + 1 below the border and K + 1 from it up, or down to
  // grain lo − 1, which does not move during the pass (it is at rest, or the fixed grain 0).
  // That is just enough: after step τ + 1 the copy is exact from its (τ + 2)-th grain on (each
  // step's edge grains kick with a neighbour one step behind), but the ghost is u after the
  // drift, which needs only the previous step exact (tests: one grain fewer either side fails).
  const int K = steps;
  const int base = std::max(lo - 1, b - K - 1), end = b + K + 1;
  const int len = end - base;
  buf.resize(std::max<std::size_t>(buf.size(), 3 * std::size_t(len)));
  double* u = buf.data();
  std::memcpy(u, c.u + base, len * sizeof(double));
  std::memcpy(u + len, c.v + base, len * sizeof(double));
  std::memcpy(u + 2 * len, c.a + base, len * sizeof(double));
  ChainView L;
  L.n = len;  // the copy ends below the surface (the part above holds ≥ K + 1 grains): its top grain is only read
  L.delta0 = c.delta0 + base;
  L.f0 = c.f0 + base;
  L.inv_mass = c.inv_mass + base;
  L.residual = c.residual ? c.residual + base : nullptr;
  L.u = u;
  L.v = u + len;
  L.a = u + 2 * len;
  for (int tau = 0; tau < K; ++tau) {
    // Step τ + 1 integrates what step τ left exact: the grains that read an unmoved edge
    // grain fall out, one each side per step (none at lo, whose neighbour does not move).
    const int x = base == lo - 1 ? 1 : 1 + tau, y = len - 1 - tau;
    chain_verlet_fused_part(L, law, h, dt, x, y, nullptr, nullptr);
    ghosts[tau] = u[b - 1 - base];
    ghosts[K + tau] = u[b - base];
  }
}

namespace {

// Grains a kick takes at a time in the sweep, its contact forces in a stack buffer, so that
// the next block's loads overlap this one's square roots. 32 measured 25 % slower, 64 to 256
// the same (N = 1e6, 32 steps a pass, one thread, medians of 9 at load ≈ 7).
constexpr int kKickBlock = 64;

// Forces and kick of grains [b, e) (e − b ≤ kKickBlock) whose neighbours b − 1 and e are
// grains of this part below the surface, read from memory: chain_kick_part's arithmetic
// without its edge cases, with the acceleration, residual and kick in one loop.
template <class Law, bool Residual>
GP_INLINE void kick_inside(const ChainView& c, const Law& law, double h, int b, int e) {
  const double* __restrict u = c.u;
  const double* __restrict d0 = c.delta0;
  const double* __restrict f0 = c.f0;
  const double* __restrict im = c.inv_mass;
  const double* __restrict res = c.residual;
  double* __restrict a = c.a;
  double* __restrict v = c.v;
  double df[kKickBlock + 1];
  for (int k = b - 1; k < e; ++k) df[k - (b - 1)] = force_of_overlap(law, d0[k] - (u[k + 1] - u[k])) - f0[k];
  for (int i = b; i < e; ++i) {
    double ai = (df[i - b] - df[i - b + 1]) * im[i];
    if constexpr (Residual) ai += res[i] * im[i];
    a[i] = ai;
    v[i] += h * ai;
  }
}

// v of the grains [b, e) ∩ [r.lo, r.hi) just kicked at step τ, if that step is recorded.
GP_INLINE void record_kicked(const ChainView& c, const ChainPassRecord* r, int tau, int b, int e) {
  if (!r || !r->at[tau]) return;
  const int x = std::max(b, r->lo), y = std::min(e, r->hi);
  if (x < y) std::memcpy(r->at[tau] + (x - r->lo), c.v + x, std::size_t(y - x) * sizeof(double));
}

template <class Law, bool Residual>
GP_INLINE void sweep(const ChainView& c, const ContactLaw& p, const Law& law, double h, double dt, int begin, int end,
                     int steps, const double* below, const double* above, const ChainPassRecord* record) {
  // Grains below which step τ (0-based) has drifted and kicked when the sweep is at P.
  auto drifted = [&](long P, int tau) { return int(std::clamp<long>(P - 2L * tau, begin, end)); };
  auto kicked = [&](long P, int tau) { return int(std::clamp<long>(P - 2L * tau - 1, begin, end)); };
  for (long prev = begin, P = begin + kChainSweepBlock;; prev = P, P += kChainSweepBlock) {
    for (int tau = 0; tau < steps; ++tau) {
      // Drift, then the kicks of [k0, k1) in blocks (drifting block by block measured the same).
      chain_drift(c, h, dt, drifted(prev, tau), drifted(P, tau));
      const int k0 = kicked(prev, tau), k1 = kicked(P, tau);
      for (int kb = k0; kb < k1; kb += kKickBlock) {
        const int ke = std::min(k1, kb + kKickBlock);
        const bool below_ghost = below && kb == begin, above_ghost = ke == end;  // end: a ghost, or the surface
        if (below_ghost || above_ghost)
          chain_kick_part(c, p, h, kb, ke, below_ghost ? below + tau : nullptr, above && above_ghost ? above + tau : nullptr);
        else
          kick_inside<Law, Residual>(c, law, h, kb, ke);
        record_kicked(c, record, tau, kb, ke);
      }
    }
    if (kicked(P, steps - 1) == end) break;
  }
}

}  // namespace

GP_SIMD_CLONES
void chain_verlet_pass_sweep(const ChainView& c, const ContactLaw& p, double h, double dt, int begin, int end,
                             int steps, const double* below, const double* above, const ChainPassRecord* record) {
  dispatch_kernel_law(p, [&](const auto& law) GP_INLINE_LAMBDA {
    using Law = std::decay_t<decltype(law)>;
    if (c.residual)
      sweep<Law, true>(c, p, law, h, dt, begin, end, steps, below, above, record);
    else
      sweep<Law, false>(c, p, law, h, dt, begin, end, steps, below, above, record);
  });
}

}  // namespace gp::kernel
