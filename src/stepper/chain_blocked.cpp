#include "stepper/chain_blocked.hpp"

#include <algorithm>
#include <cstring>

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

void chain_verlet_pass_sweep(const ChainView& c, const ContactLaw& law, double h, double dt, int begin, int end,
                             int steps, const double* below, const double* above) {
  // Grains below which step τ (0-based) has drifted and kicked when the sweep is at P.
  auto drifted = [&](long P, int tau) { return int(std::clamp<long>(P - 2L * tau, begin, end)); };
  auto kicked = [&](long P, int tau) { return int(std::clamp<long>(P - 2L * tau - 1, begin, end)); };
  for (long prev = begin, P = begin + kChainSweepBlock;; prev = P, P += kChainSweepBlock) {
    for (int tau = 0; tau < steps; ++tau) {
      chain_drift(c, h, dt, drifted(prev, tau), drifted(P, tau));
      const int k0 = kicked(prev, tau), k1 = kicked(P, tau);
      chain_kick_part(c, law, h, k0, k1, below && k0 == begin ? below + tau : nullptr,
                      above && k1 == end ? above + tau : nullptr);
    }
    if (kicked(P, steps - 1) == end) break;
  }
}

}  // namespace gp::kernel
