#include "model/column.hpp"

#include <cmath>
#include <cstring>

namespace gp {

ColumnState make_rest_state(const ColumnModel& m) {
  ColumnState s;
  const std::size_t N = m.grain_count();
  s.uz.assign(N, 0.0);
  s.vz.assign(N, 0.0);
  s.az.assign(N, 0.0);
  // A column moves along as many axes as it has dimensions: z, then x, then y.
  if (m.dimension >= 2) {
    s.ux.assign(N, 0.0);
    s.vx.assign(N, 0.0);
    s.ax.assign(N, 0.0);
  }
  if (m.dimension >= 3) {
    s.uy.assign(N, 0.0);
    s.vy.assign(N, 0.0);
    s.ay.assign(N, 0.0);
  }
  s.active_from = 1;
  return s;
}

double contact_overlap(const ColumnModel& m, const ColumnState& s, std::size_t c) {
  const int a = m.ca[c], b = m.cb[c];
  if (s.ux.empty()) return m.delta0[c] - (s.uz[b] - s.uz[a]);
  const double dx = s.ux[b] - s.ux[a], dz = s.uz[b] - s.uz[a];
  double sq = 2.0 * (m.d0x[c] * dx + m.d0z[c] * dz) + dx * dx + dz * dz;
  if (!s.uy.empty()) {
    const double dy = s.uy[b] - s.uy[a];
    sq = 2.0 * (m.d0x[c] * dx + m.d0y[c] * dy + m.d0z[c] * dz) + dx * dx + dy * dy + dz * dz;
  }
  const double r0 = m.r0[c];
  const double r = std::sqrt(r0 * r0 + sq);
  return m.delta0[c] - sq / (r + r0);
}

namespace {
void fnv(std::uint64_t& h, const void* p, std::size_t n) {
  const auto* b = static_cast<const unsigned char*>(p);
  for (std::size_t i = 0; i < n; ++i) {
    h ^= b[i];
    h *= 1099511628211ull;
  }
}
void fnv_vec(std::uint64_t& h, std::span<const double> v) {
  std::uint64_t n = v.size();
  fnv(h, &n, sizeof n);
  if (!v.empty()) fnv(h, v.data(), v.size() * sizeof(double));
}
}  // namespace

std::uint64_t state_hash(const ColumnState& s) {
  // Not FNV-1a's offset basis (14695981039346656037, one digit longer): a typo of the first version,
  // kept because every pinned state hash and stored checkpoint depends on it. Any fixed start works.
  std::uint64_t h = 1469598103934665603ull;
  fnv(h, &s.time, sizeof s.time);
  fnv(h, &s.step, sizeof s.step);
  std::size_t k = 0;
  for (const StateArray& a : kStateArrays)
    if (k++ < kStateArraysBefore3D || !(s.*a.member).empty()) fnv_vec(h, s.*a.member);
  return h;
}

}  // namespace gp
