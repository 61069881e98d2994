#include "synthetic_snapshot.hpp"

#include <algorithm>
#include <cmath>

namespace gp::render {

ColumnSnapshot synthetic_snapshot(const SyntheticColumn& p) {
  ColumnSnapshot s;
  s.dimension = p.dimension;
  s.width = p.dimension == 1 ? 1 : p.width;
  s.rows = p.rows;
  s.r_c = 1.0;
  s.box_width = s.width * s.r_c;
  s.pristine_mass = p.mass;
  s.time = p.time;
  const int W = s.width;
  const std::size_t n = static_cast<std::size_t>(W) * p.rows;
  s.x.resize(n);
  s.z.resize(n);
  s.vx.assign(n, 0.0);
  s.vz.assign(n, 0.0);
  s.mass.assign(n, p.mass);
  s.present.assign(n, 1);
  const bool pulse = p.pulse_depth >= 0;
  const double dz = W > 1 ? std::sqrt(3.0) / 2 : 1.0;

  // Downward speed profile: Gaussian front plus a decaying oscillating wake.
  auto speed = [&](double depth) {
    if (!pulse) return 0.0;
    const double u = (depth - p.pulse_depth) / p.pulse_width;
    double v = std::exp(-0.5 * u * u);
    if (depth < p.pulse_depth) {
      const double behind = p.pulse_depth - depth;
      v += 0.25 * std::sin(behind / 3.0) * std::exp(-behind / (4 * p.pulse_width));
    }
    return p.pulse_speed * v;
  };
  for (int r = 0; r < p.rows; ++r) {
    const double depth = p.rows - 1 - r;
    for (int c = 0; c < W; ++c) {
      const std::size_t i = static_cast<std::size_t>(r) * W + c;
      s.x[i] = W > 1 ? c + 0.5 * (r % 2) : 0.0;
      s.z[i] = 0.5 + r * dz;
      const double v = speed(depth);
      s.vz[i] = -v;
      if (W > 1) s.vx[i] = 0.15 * v * std::sin(1.7 * c + 0.3 * r);
    }
  }
  for (int i : p.voids) {
    s.present[i] = 0;
    s.vx[i] = s.vz[i] = 0;
  }
  for (auto [i, m] : p.masses) s.mass[i] = m;

  // Contacts, with static force from the weight above and a dynamic part.
  const double amp = pulse ? 0.6 * p.g * p.mass * std::max(1.0, p.pulse_depth) : 0.0;
  auto dynamic = [&](double depth) {
    if (!pulse) return 0.0;
    const double u = (depth - p.pulse_depth) / p.pulse_width;
    const double w = (depth - p.pulse_depth + 2.0 * p.pulse_width) / p.pulse_width;
    return amp * (std::exp(-0.5 * u * u) - 0.45 * std::exp(-0.5 * w * w));
  };
  auto add = [&](int a, int b, double bdx, double bdz, double f_static, double depth) {
    if (!s.present[a] || !s.present[b]) return;
    const double fd = dynamic(depth);
    const double total = std::max(0.0, f_static + fd);
    s.ca.push_back(a);
    s.cb.push_back(b);
    s.force_total.push_back(total);
    s.force_dynamic.push_back(total - f_static);
    s.bond_dx.push_back(bdx);
    s.bond_dz.push_back(bdz);
  };
  for (int r = 0; r < p.rows; ++r) {
    const double depth = p.rows - 1 - r;
    for (int c = 0; c < W; ++c) {
      const int a = r * W + c;
      if (W == 1) {
        if (r + 1 < p.rows) add(a, a + W, 0.0, 1.0, p.g * p.mass * depth, depth - 0.5);
        continue;
      }
      // In-row neighbour to the right (wraps at the periodic boundary).
      add(a, r * W + (c + 1) % W, 1.0, 0.0, 0.3 * p.g * p.mass * depth, depth);
      if (r + 1 >= p.rows) continue;
      // Upper-left and upper-right neighbours: odd rows sit half a grain right.
      const int up = (r + 1) * W;
      const int left = r % 2 == 0 ? (c - 1 + W) % W : c;
      const int right = r % 2 == 0 ? c : (c + 1) % W;
      const double f = p.g * p.mass * depth / std::sqrt(3.0);
      add(a, up + left, -0.5, dz, f, depth - 0.5);
      add(a, up + right, 0.5, dz, f, depth - 0.5);
    }
  }
  s.front_depth = pulse ? p.pulse_depth : 0.0;
  s.c = pulse ? 1.18 : NAN;
  s.c0 = pulse ? 1.25 : NAN;
  return s;
}

}  // namespace gp::render
