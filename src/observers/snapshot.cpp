#include "observers/snapshot.hpp"

#include "model/column.hpp"

namespace gp {

ColumnSnapshot make_snapshot(const ColumnModel& m, const ColumnState& s, bool with_forces) {
  ColumnSnapshot out;
  out.dimension = m.dimension;
  out.width = m.width;
  out.breadth = m.breadth;
  out.box_breadth = m.box_breadth;
  out.rows = m.rows;
  out.r_c = m.r_c;
  out.box_width = m.box_width;
  out.time = s.time;
  const std::size_t N = m.grain_count();
  out.x.resize(N);
  out.z.resize(N);
  out.vx.assign(N, 0.0);
  out.vz.assign(s.vz.begin(), s.vz.end());
  out.mass = m.mass;
  out.present = m.present;
  for (std::size_t i = 0; i < N; ++i) {
    out.x[i] = grain_x(m, s, i);
    out.z[i] = grain_z(m, s, i);
    if (!s.vx.empty()) out.vx[i] = s.vx[i];
  }
  if (!s.uy.empty()) {
    out.y.resize(N);
    out.vy.assign(s.vy.begin(), s.vy.end());
    for (std::size_t i = 0; i < N; ++i) out.y[i] = grain_y(m, s, i);
    out.bond_dy = m.d0y;
  }
  out.ca = m.ca;
  out.cb = m.cb;
  out.bond_dx = m.d0x;
  out.bond_dz = m.d0z;
  if (!with_forces) return out;
  const std::size_t nc = m.contact_count();
  out.force_total.resize(nc);
  out.force_dynamic.resize(nc);
  dispatch_force_law(m.law, [&](const auto& law) {
    for (std::size_t c = 0; c < nc; ++c) {
      const double f = law.contact_force(contact_overlap(m, s, c));
      out.force_total[c] = f;
      out.force_dynamic[c] = f - m.f0[c];
    }
    return 0;
  });
  return out;
}

}  // namespace gp
