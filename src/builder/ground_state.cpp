#include "builder/ground_state.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "kinds/column_kind.hpp"
#include "stepper/bond_force.hpp"

namespace gp {

namespace {

void fill_row_index(ColumnModel& m) {
  m.contact_row_begin.assign(m.rows + 1, 0);
  std::vector<int> count(m.rows, 0);
  for (auto a : m.ca) count[a / m.layer_size()]++;
  for (int r = 0; r < m.rows; ++r) m.contact_row_begin[r + 1] = m.contact_row_begin[r] + count[r];
}

}  // namespace

// f0 from the stepper's own specialised law, and f0x, f0z from its own bond
// arithmetic (stepper/bond_force.hpp), so the kernels' F(δ) n̂ − f0 n̂0 is exactly zero at rest.
void fill_static_forces(ColumnModel& m) {
  const std::size_t nc = m.contact_count();
  m.f0.resize(nc);
  m.f0x.resize(nc);
  m.f0z.resize(nc);
  const bool three_d = !m.d0y.empty();
  if (three_d) m.f0y.resize(nc);
  dispatch_force_law(m.law, [&](const auto& law) {
    for (std::size_t c = 0; c < nc; ++c) {
      double f = law.contact_force(m.delta0[c]);
      m.f0[c] = f;
      if (three_d)
        kernel::static_bond_force_3d(law, m.d0x[c], m.d0y[c], m.d0z[c], m.r0[c], m.delta0[c], m.f0x[c], m.f0y[c], m.f0z[c]);
      else
        kernel::static_bond_force(law, m.d0x[c], m.d0z[c], m.r0[c], m.delta0[c], m.f0x[c], m.f0z[c]);
    }
    return 0;
  });
}

int ColumnModel::free_grain_count() const {
  int n = 0;
  for (double im : inv_mass) n += im > 0;
  return n;
}

ColumnModel build_chain_1d(const Scene& s, const std::vector<double>& masses) {
  ColumnModel m;
  m.dimension = 1;
  m.width = 1;
  m.rows = s.column.grains;
  m.g = s.physics.g;
  m.law = s.physics.law();
  const int N = m.rows;
  m.mass = masses.empty() ? std::vector<double>(N, s.physics.mass) : masses;
  if (int(m.mass.size()) != N) throw std::invalid_argument("build_chain_1d: mass list size != grains");
  m.inv_mass.resize(N);
  for (int i = 0; i < N; ++i) m.inv_mass[i] = i == 0 ? 0.0 : 1.0 / m.mass[i];
  m.present.assign(N, 1);
  m.x0.assign(N, 0.0);
  m.z0.assign(N, 0.0);

  const ContactLaw& law = m.law;
  // Weight above each contact, accumulated from the top so sums are exact for equal masses.
  std::vector<double> carried(N - 1);
  double above = 0.0;
  for (int c = N - 2; c >= 0; --c) {
    above += m.mass[c + 1];
    carried[c] = m.g * above;
  }
  const int nc = N - 1;
  m.ca.resize(nc);
  m.cb.resize(nc);
  m.d0x.assign(nc, 0.0);
  m.d0z.resize(nc);
  m.r0.resize(nc);
  m.delta0.resize(nc);
  for (int c = 0; c < nc; ++c) {
    double d = law.overlap_for_force(carried[c]);
    m.ca[c] = c;
    m.cb[c] = c + 1;
    m.delta0[c] = d;
    m.r0[c] = m.r_c - d;
    m.d0z[c] = m.r0[c];
    m.z0[c + 1] = m.z0[c] + m.r0[c];
  }
  fill_static_forces(m);
  fill_row_index(m);
  return m;
}

ColumnModel build_lattice_2d(const Scene& s) {
  ColumnModel m;
  m.dimension = 2;
  m.width = s.column.width;
  m.rows = s.column.grains;
  m.g = s.physics.g;
  m.law = s.physics.law();
  m.box_width = m.width * m.r_c;
  const int W = m.width, H = m.rows, N = W * H;
  m.mass.assign(N, s.physics.mass);
  m.inv_mass.resize(N);
  for (int i = 0; i < N; ++i) m.inv_mass[i] = i < W ? 0.0 : 1.0 / m.mass[i];
  m.present.assign(N, 1);
  m.x0.resize(N);
  m.z0.resize(N);

  const ContactLaw& law = m.law;
  // Per row pair (r, r+1): overlap δ_r, bond vertical extent h_r.
  std::vector<double> delta(H - 1), h(H - 1);
  double rows_above = 0.0;
  for (int r = H - 2; r >= 0; --r) {
    rows_above += 1.0;
    double load = m.g * s.physics.mass * rows_above / 2.0;  // per bond: g M_{>r} / (2W), M = W m per row
    delta[r] = lattice_overlap_for_load(law, load, m.r_c);
    double len = m.r_c - delta[r];
    h[r] = std::sqrt(len * len - 0.25 * m.r_c * m.r_c);
  }
  double z = 0.0;
  for (int r = 0; r < H; ++r) {
    for (int j = 0; j < W; ++j) {
      m.x0[r * W + j] = (j + 0.5 * (r % 2)) * m.r_c;
      m.z0[r * W + j] = z;
    }
    if (r < H - 1) z += h[r];
  }
  // Contacts ordered by the row of a: for row r, first the in-row bonds of row r
  // (r ≥ 1), then the 2W bonds from row r up to row r+1.
  auto add = [&](int a, int b, double dx, double dz, double d0) {
    m.ca.push_back(a);
    m.cb.push_back(b);
    m.d0x.push_back(dx);
    m.d0z.push_back(dz);
    // The solved overlap is the reference (not r_c − |d0|, which would lose
    // ~1e-12 relative precision near the surface where δ ~ 1e-4).
    m.r0.push_back(m.r_c - d0);
    m.delta0.push_back(d0);
  };
  for (int r = 0; r < H; ++r) {
    if (r >= 1)
      for (int j = 0; j < W; ++j) add(r * W + j, r * W + (j + 1) % W, m.r_c, 0.0, 0.0);
    if (r == H - 1) break;
    // Upper row r+1 grain k rests on two grains of row r: offsets ±r_c/2.
    for (int k = 0; k < W; ++k) {
      int up = (r + 1) * W + k;
      int left, right;  // lower grains to the left (dx = +1/2) and right (dx = −1/2)
      if ((r + 1) % 2 == 1) {
        left = r * W + k;
        right = r * W + (k + 1) % W;
      } else {
        left = r * W + (k - 1 + W) % W;
        right = r * W + k;
      }
      add(left, up, 0.5 * m.r_c, h[r], delta[r]);
      add(right, up, -0.5 * m.r_c, h[r], delta[r]);
    }
  }
  fill_static_forces(m);
  fill_row_index(m);
  return m;
}

double ground_state_residual(const ColumnModel& m) {
  const std::size_t N = m.grain_count();
  std::vector<double> fx(N, 0.0), fy(N, 0.0), fz(N, 0.0);
  double fmax = 0.0;
  for (std::size_t c = 0; c < m.contact_count(); ++c) {
    fmax = std::max(fmax, std::fabs(m.f0[c]));
    fx[m.cb[c]] += m.f0x[c];
    fz[m.cb[c]] += m.f0z[c];
    fx[m.ca[c]] -= m.f0x[c];
    fz[m.ca[c]] -= m.f0z[c];
    if (!m.f0y.empty()) fy[m.cb[c]] += m.f0y[c], fy[m.ca[c]] -= m.f0y[c];
  }
  double worst = 0.0;
  for (std::size_t i = 0; i < N; ++i) {
    if (m.inv_mass[i] == 0.0 || !m.present[i]) continue;
    double rx = fx[i], ry = fy[i];
    double rz = fz[i] - m.mass[i] * m.g;
    worst = std::max(worst, m.f0y.empty() ? std::hypot(rx, rz) : std::sqrt(rx * rx + ry * ry + rz * rz));
  }
  return fmax > 0 ? worst / fmax : worst;
}

double c0_pristine(int dimension, const ContactLaw& law, double g, double mass, double depth) {
  return c0_of_kind(column_kind(dimension), law, g, mass, depth);
}

}  // namespace gp
