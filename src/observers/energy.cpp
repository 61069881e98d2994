#include "observers/energy.hpp"

#include <algorithm>
#include <cmath>

namespace gp {

std::size_t first_contact_from(const ColumnModel& m, int from_row) {
  return std::size_t(m.contact_row_begin[std::max(from_row - 1, 0)]);
}

void contact_overlaps(const ColumnModel& m, const ColumnState& s, int from_row, std::vector<double>& out) {
  out.resize(m.contact_count());
  for (std::size_t c = first_contact_from(m, from_row); c < m.contact_count(); ++c) out[c] = contact_overlap(m, s, c);
}

EnergySample measure_energy(const ColumnModel& m, const ColumnState& s) {
  std::vector<double> overlaps;
  contact_overlaps(m, s, s.active_from, overlaps);
  return measure_energy(m, s, s.active_from, overlaps);
}

EnergySample measure_energy(const ColumnModel& m, const ColumnState& s, int from_row, std::span<const double> overlaps) {
  EnergySample e{s.step, s.time, 0, 0, 0, 0, 0};
  const int row0 = std::max(from_row - 1, 0);
  const std::size_t g0 = std::size_t(row0) * m.layer_size(), N = m.grain_count();
  for (std::size_t i = g0; i < N; ++i) {
    if (!m.present[i]) continue;
    e.kinetic += 0.5 * m.mass[i] * s.vz[i] * s.vz[i];
    e.gravitational += m.mass[i] * m.g * s.uz[i];
    if (!s.vx.empty()) {
      double kx = 0.5 * m.mass[i] * s.vx[i] * s.vx[i];
      e.kinetic += kx;
      e.sideways_kinetic += kx;
    }
    if (!s.vy.empty()) {
      double ky = 0.5 * m.mass[i] * s.vy[i] * s.vy[i];
      e.kinetic += ky;
      e.sideways_kinetic += ky;
    }
  }
  double U = 0.0;
  dispatch_force_law(m.law, [&](const auto& law) {
    for (std::size_t c = m.contact_row_begin[row0]; c < m.contact_count(); ++c) {
      const double d = overlaps[c];
      const double dV = law.potential(d) - law.potential(m.delta0[c]);
      e.contact += dV;
      const int a = m.ca[c], b = m.cb[c];
      double work = m.f0z[c] * (s.uz[b] - s.uz[a]);
      if (!s.ux.empty()) work += m.f0x[c] * (s.ux[b] - s.ux[a]);
      if (!s.uy.empty()) work += m.f0y[c] * (s.uy[b] - s.uy[a]);
      U += dV + work;
    }
    return 0;
  });
  if (!m.residual_fz.empty())
    for (std::size_t i = g0; i < N; ++i) {
      U -= m.residual_fz[i] * s.uz[i];
      if (!s.ux.empty()) U -= m.residual_fx[i] * s.ux[i];
      if (!s.uy.empty()) U -= m.residual_fy[i] * s.uy[i];
    }
  e.total = e.kinetic + U;
  return e;
}

double max_overlap(const ColumnModel& m, int from_row, std::span<const double> overlaps) {
  double worst = 0.0;
  for (std::size_t c = first_contact_from(m, from_row); c < m.contact_count(); ++c) {
    const double d = overlaps[c];
    if (std::isnan(d)) return d;
    worst = std::max(worst, d);
  }
  return worst;
}

}  // namespace gp
