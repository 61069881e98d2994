#include "stepper/chain_blocked.hpp"

#include <algorithm>
#include <cstring>

#include "stepper/thread_team.hpp"

namespace gp::kernel {

namespace {

// A tile: the grains [p, q) it owns and the grains [base, end) its buffer holds.
struct Tile {
  long p, q, base, end;
  bool bottom, top;  // p is the pass's lo (grain p − 1 does not move) / q is the surface
};

Tile tile_of(long p, long q, const ChainPass& pass, int n) {
  Tile t{p, q, 0, 0, p == pass.lo, q == n};
  t.base = t.bottom ? p - 1 : p - pass.steps - 1;
  t.end = t.top ? n : q + pass.steps + 1;
  return t;
}

// Slot k of a thread's scratch: u, v, a of `capacity` grains each.
double* slot(ChainTileScratch& s, int k) { return s.buf.data() + std::size_t(k) * 3 * s.capacity; }

void load(const ChainView& c, const Tile& t, double* b, long cap) {
  const std::size_t bytes = std::size_t(t.end - t.base) * sizeof(double);
  std::memcpy(b, c.u + t.base, bytes);
  std::memcpy(b + cap, c.v + t.base, bytes);
  std::memcpy(b + 2 * cap, c.a + t.base, bytes);
}

void store(const ChainView& c, const Tile& t, const double* b, long cap) {
  const long off = t.p - t.base;
  const std::size_t bytes = std::size_t(t.q - t.p) * sizeof(double);
  std::memcpy(c.u + t.p, b + off, bytes);
  std::memcpy(c.v + t.p, b + cap + off, bytes);
  std::memcpy(c.a + t.p, b + 2 * cap + off, bytes);
}

// The pass's steps on one tile inside its buffer: a view whose grain 0 is grain `base`.
void advance(const ChainView& c, const ContactLaw& law, double h, double dt, const ChainPass& pass, const Tile& t,
             double* b, long cap) {
  ChainView L;
  L.n = int(t.end - t.base);  // for an inner tile the last grain only stands above the trapezoid, never integrated
  L.delta0 = c.delta0 + t.base;
  L.f0 = c.f0 + t.base;
  L.inv_mass = c.inv_mass + t.base;
  L.residual = c.residual ? c.residual + t.base : nullptr;
  L.u = b;
  L.v = b + cap;
  L.a = b + 2 * cap;
  const int K = pass.steps;
  for (int tau = 1; tau <= K; ++tau) {
    const long x = t.bottom ? t.p : t.p - K + tau - 1;
    const long y = t.top ? t.end : t.q + K - tau + 1;
    chain_verlet_fused_part(L, law, h, dt, int(x - t.base), int(y - t.base), nullptr, nullptr);
  }
}

}  // namespace

void size_chain_scratch(ChainTileScratch& s, int tile_grains, int max_steps) {
  // team_part splits a part into tiles of at least tile_grains and fewer than 2·tile_grains grains.
  s.capacity = 2L * tile_grains + 2L * max_steps + 2;
  s.buf.assign(std::size_t(3) * 3 * s.capacity, 0.0);
}

int chain_pass_steps_fit(int lo, int n, int parts, int steps, int tile_grains) {
  const long smallest_part = std::max(0, n - lo) / std::max(1, parts);
  return int(std::min<long>(steps, std::min<long>(smallest_part, tile_grains) - 1));
}

void chain_verlet_pass_sweep(const ChainView& c, const ContactLaw& law, double h, double dt, int lo, int steps,
                             int block) {
  // Grains below which step τ (0-based) has drifted and kicked when the sweep is at P.
  const long n = c.n;
  auto drifted = [&](long P, int tau) { return std::clamp<long>(P - 2L * tau, lo, n); };
  auto kicked = [&](long P, int tau) { return std::clamp<long>(P - 2L * tau - 1, lo, n); };
  for (long prev = lo, P = lo + block;; prev = P, P += block) {
    for (int tau = 0; tau < steps; ++tau) {
      chain_drift(c, h, dt, int(drifted(prev, tau)), int(drifted(P, tau)));
      chain_accelerations(c, law, int(kicked(prev, tau)), int(kicked(P, tau)), true, h);
    }
    if (kicked(P, steps - 1) == n) break;
  }
}

void chain_verlet_pass_part(const ChainView& c, const ContactLaw& law, double h, double dt, const ChainPass& pass,
                            long begin, long end, ChainTileScratch& scratch) {
  const long cap = scratch.capacity;
  const int m = end > begin ? int(std::max(1L, (end - begin) / pass.tile_grains)) : 0;
  auto tile = [&](int j) {
    auto [p, q] = team_part(begin, end, j, m);
    return tile_of(p, q, pass, c.n);
  };
  // Slot 0 keeps the first tile until every thread has read its halos; slots 1 and 2
  // alternate, so tile j − 1 goes back only after tile j has read its halo from it.
  double* first = slot(scratch, 0);
  if (m > 0) load(c, tile(0), first, cap);
  team_barrier();
  if (m > 0) {
    advance(c, law, h, dt, pass, tile(0), first, cap);
    for (int j = 1; j < m; ++j) {
      double* cur = slot(scratch, 1 + (j & 1));
      load(c, tile(j), cur, cap);
      if (j > 1) store(c, tile(j - 1), slot(scratch, 1 + ((j - 1) & 1)), cap);
      advance(c, law, h, dt, pass, tile(j), cur, cap);
    }
    if (m > 1) store(c, tile(m - 1), slot(scratch, 1 + ((m - 1) & 1)), cap);
  }
  team_barrier();
  if (m > 0) store(c, tile(0), first, cap);
}

}  // namespace gp::kernel
