#include "synthetic_snapshot.hpp"

#include <algorithm>
#include <cmath>

namespace gp::render {
namespace {

// Downward speed profile: Gaussian front plus a decaying oscillating wake; and
// the contacts' dynamic force: compression at the front, unloading behind it.
struct Pulse {
  const SyntheticColumn& p;
  bool on() const { return p.pulse_depth >= 0; }
  double operator()(double depth) const {
    if (!on()) return 0.0;
    const double u = (depth - p.pulse_depth) / p.pulse_width;
    double v = std::exp(-0.5 * u * u);
    if (depth < p.pulse_depth) {
      const double behind = p.pulse_depth - depth;
      v += 0.25 * std::sin(behind / 3.0) * std::exp(-behind / (4 * p.pulse_width));
    }
    return p.pulse_speed * v;
  }
  double dynamic(double depth) const {
    if (!on()) return 0.0;
    const double amp = 0.6 * p.g * p.mass * std::max(1.0, p.pulse_depth);
    const double u = (depth - p.pulse_depth) / p.pulse_width;
    const double w = (depth - p.pulse_depth + 2.0 * p.pulse_width) / p.pulse_width;
    return amp * (std::exp(-0.5 * u * u) - 0.45 * std::exp(-0.5 * w * w));
  }
};

// A contact a–b with its static force from the weight above and the pulse's dynamic part;
// false (nothing added) when either grain is a void.
bool add_contact(ColumnSnapshot& s, const Pulse& pulse, int a, int b, double bdx, double bdz, double f_static,
                 double depth) {
  if (!s.present[a] || !s.present[b]) return false;
  const double fd = pulse.dynamic(depth);
  const double total = std::max(0.0, f_static + fd);
  s.ca.push_back(a);
  s.cb.push_back(b);
  s.force_total.push_back(total);
  s.force_dynamic.push_back(total - f_static);
  s.bond_dx.push_back(bdx);
  s.bond_dz.push_back(bdz);
  return true;
}

void set_observables(ColumnSnapshot& s, const SyntheticColumn& p) {
  const bool pulse = p.pulse_depth >= 0;
  s.front_depth = pulse ? p.pulse_depth : 0.0;
  s.c = pulse ? 1.18 : NAN;
  s.c0 = pulse ? 1.25 : NAN;
}

}  // namespace

ColumnSnapshot synthetic_snapshot(const SyntheticColumn& p) {
  if (p.dimension == 3) return synthetic_snapshot_3d(p);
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
  const double dz = W > 1 ? std::sqrt(3.0) / 2 : 1.0;

  const Pulse speed{p};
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
  auto add = [&](int a, int b, double bdx, double bdz, double f_static, double depth) {
    add_contact(s, speed, a, b, bdx, bdz, f_static, depth);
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
  set_observables(s, p);
  return s;
}

ColumnSnapshot synthetic_snapshot_3d(const SyntheticColumn& p) {
  ColumnSnapshot s;
  s.dimension = 3;
  s.width = p.width;
  s.breadth = p.breadth;
  s.rows = p.rows;
  s.r_c = 1.0;
  const double q = std::sqrt(3.0) / 2, t = 1.0 / (2 * std::sqrt(3.0)), h = std::sqrt(2.0 / 3.0);
  s.box_width = p.width;
  s.box_breadth = p.breadth * q;
  s.pristine_mass = p.mass;
  s.time = p.time;
  const int W = p.width, B = p.breadth, per = W * B;
  const std::size_t n = static_cast<std::size_t>(per) * p.rows;
  s.x.resize(n);
  s.y.resize(n);
  s.z.resize(n);
  s.vx.assign(n, 0.0);
  s.vy.assign(n, 0.0);
  s.vz.assign(n, 0.0);
  s.mass.assign(n, p.mass);
  s.present.assign(n, 1);
  const Pulse speed{p};
  for (int layer = 0; layer < p.rows; ++layer) {
    const double depth = p.rows - 1 - layer;
    const int k = layer % 3;
    for (int row = 0; row < B; ++row)
      for (int c = 0; c < W; ++c) {
        const std::size_t i = static_cast<std::size_t>(layer) * per + row * W + c;
        s.x[i] = std::fmod(c + 0.5 * (row % 2) + 0.5 * k, W);
        s.y[i] = row * q + k * t;
        s.z[i] = 0.5 + layer * h;
        const double v = speed(depth);
        s.vz[i] = -v;
        s.vx[i] = 0.15 * v * std::sin(1.7 * c + 0.3 * layer + 0.9 * row);
        s.vy[i] = 0.15 * v * std::cos(1.1 * c + 0.4 * layer + 1.3 * row);
      }
  }
  for (int i : p.voids) {
    s.present[i] = 0;
    s.vx[i] = s.vy[i] = s.vz[i] = 0;
  }
  for (auto [i, m] : p.masses) s.mass[i] = m;

  // Contacts: pairs in the same layer or the layer above at distance r_c (nearest periodic image).
  auto wrap = [](double d, double box) { return d - box * std::round(d / box); };
  for (int layer = 0; layer < p.rows; ++layer) {
    const double depth = p.rows - 1 - layer;
    for (int ia = 0; ia < per; ++ia) {
      const int a = layer * per + ia;
      for (int up = 0; up <= 1 && layer + up < p.rows; ++up)
        for (int ib = up ? 0 : ia + 1; ib < per; ++ib) {
          const int b = (layer + up) * per + ib;
          const double dx = wrap(s.x[b] - s.x[a], s.box_width), dy = wrap(s.y[b] - s.y[a], s.box_breadth);
          const double dz = s.z[b] - s.z[a];
          if (std::fabs(dx * dx + dy * dy + dz * dz - 1.0) > 1e-9) continue;
          // In a layer 0.3 of the vertical load, as in 2D; a bond to the layer above carries a third of it.
          const double f_static = p.g * p.mass * depth * (up ? 1.0 / 3.0 : 0.3);
          if (add_contact(s, speed, a, b, dx, dz, f_static, up ? depth - 0.5 : depth)) s.bond_dy.push_back(dy);
        }
    }
  }
  set_observables(s, p);
  return s;
}

}  // namespace gp::render
