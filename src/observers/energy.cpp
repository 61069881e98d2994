#include "observers/energy.hpp"

#include <algorithm>
#include <cmath>

namespace gp {

EnergySample measure_energy(const ColumnModel& m, const ColumnState& s) {
  EnergySample e{s.step, s.time, 0, 0, 0, 0, 0};
  const int row0 = std::max(s.active_from - 1, 0);
  const std::size_t g0 = std::size_t(row0) * m.width, N = m.grain_count();
  for (std::size_t i = g0; i < N; ++i) {
    if (!m.present[i]) continue;
    e.kinetic += 0.5 * m.mass[i] * s.vz[i] * s.vz[i];
    e.gravitational += m.mass[i] * m.g * s.uz[i];
    if (m.dimension == 2) {
      double kx = 0.5 * m.mass[i] * s.vx[i] * s.vx[i];
      e.kinetic += kx;
      e.sideways_kinetic += kx;
    }
  }
  double U = 0.0;
  dispatch_force_law(m.law, [&](const auto& law) {
    for (std::size_t c = m.contact_row_begin[row0]; c < m.contact_count(); ++c) {
      const double d = contact_overlap(m, s, c);
      const double dV = law.potential(d) - law.potential(m.delta0[c]);
      e.contact += dV;
      const int a = m.ca[c], b = m.cb[c];
      double work = m.f0z[c] * (s.uz[b] - s.uz[a]);
      if (m.dimension == 2) work += m.f0x[c] * (s.ux[b] - s.ux[a]);
      U += dV + work;
    }
    return 0;
  });
  if (!m.residual_fz.empty())
    for (std::size_t i = g0; i < N; ++i) {
      U -= m.residual_fz[i] * s.uz[i];
      if (m.dimension == 2) U -= m.residual_fx[i] * s.ux[i];
    }
  e.total = e.kinetic + U;
  return e;
}

double max_overlap(const ColumnModel& m, const ColumnState& s, int from_row) {
  double worst = 0.0;
  const int row0 = std::max(from_row - 1, 0);
  for (std::size_t c = m.contact_row_begin[row0]; c < m.contact_count(); ++c) {
    double d = contact_overlap(m, s, c);
    if (std::isnan(d)) return d;
    worst = std::max(worst, d);
  }
  return worst;
}

}  // namespace gp
