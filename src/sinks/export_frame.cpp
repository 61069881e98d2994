#include "sinks/export_frame.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

namespace gp {

ExportFrame make_export_frame(const ColumnModel& m, const ColumnState& s, const ColumnSnapshot& snap) {
  ExportFrame f;
  f.dimension = m.dimension;
  f.time = s.time;
  f.step = s.step;
  f.r_c = m.r_c;
  f.box_x = m.dimension >= 2 ? m.box_width : 0.0;
  f.box_y = m.dimension >= 3 ? m.box_breadth : 0.0;
  f.z_lo = m.z0.empty() ? 0.0 : m.z0[0] - 0.5 * m.r_c;
  f.z_hi = m.r_c * m.rows;
  const std::size_t N = m.grain_count();
  std::vector<std::int32_t> row_of(N, -1);
  for (std::size_t i = 0; i < N; ++i) {
    if (!m.present[i]) continue;
    row_of[i] = std::int32_t(f.id.size());
    f.id.push_back(std::int64_t(i) + 1);
    f.position.push_back({snap.x[i], snap.y.empty() ? 0.0 : snap.y[i], snap.z[i]});
    f.velocity.push_back({snap.vx[i], snap.vy.empty() ? 0.0 : snap.vy[i], snap.vz[i]});
    f.contact_force.push_back({0.0, 0.0, 0.0});
    f.mass.push_back(m.mass[i]);
    f.kinetic_energy.push_back(0.5 * m.mass[i] * speed2(s, i));
    f.fixed.push_back(m.inv_mass[i] == 0.0 ? 1 : 0);
  }
  auto part = [](const GrainArray& u, std::size_t i) { return u.empty() ? 0.0 : u[i]; };
  for (std::size_t c = 0; c < m.contact_count(); ++c) {
    const int ia = m.ca[c], ib = m.cb[c];
    if (row_of[ia] < 0 || row_of[ib] < 0) continue;
    // The current bond vector b − a: the ground-state one (its periodic image resolved) plus the
    // relative displacement.
    const std::array<double, 3> bond{snap.bond_dx[c] + part(s.ux, ib) - part(s.ux, ia),
                                     (snap.bond_dy.empty() ? 0.0 : snap.bond_dy[c]) + part(s.uy, ib) - part(s.uy, ia),
                                     snap.bond_dz[c] + s.uz[ib] - s.uz[ia]};
    const double r = std::sqrt(bond[0] * bond[0] + bond[1] * bond[1] + bond[2] * bond[2]);
    const double fc = snap.force_total[c];
    auto& fa = f.contact_force[row_of[ia]];
    auto& fb = f.contact_force[row_of[ib]];
    for (int k = 0; k < 3; ++k) {
      const double fk = r > 0 ? fc * bond[k] / r : 0.0;  // repulsive: pushes b away from a
      fb[k] += fk;
      fa[k] -= fk;
    }
    f.a.push_back(row_of[ia]);
    f.b.push_back(row_of[ib]);
    f.force.push_back(fc);
    f.force_dynamic.push_back(snap.force_dynamic[c]);
    const auto& pa = f.position[row_of[ia]];
    f.end_a.push_back(pa);
    f.end_b.push_back({pa[0] + bond[0], pa[1] + bond[1], pa[2] + bond[2]});
  }
  return f;
}

std::vector<std::size_t> select_snapshots(const std::vector<double>& stored_times, const std::vector<double>& times,
                                          const std::string& flag) {
  std::vector<std::size_t> out;
  if (times.empty()) {
    for (std::size_t k = 0; k < stored_times.size(); ++k) out.push_back(k);
    return out;
  }
  const double lo = stored_times.front(), hi = stored_times.back();
  for (double t : times) {
    if (!(t >= lo && t <= hi))
      throw std::invalid_argument(fmt::format("{} {}: outside the stored snapshots' times [{}, {}] ({} stored)", flag, t,
                                              lo, hi, stored_times.size()));
    const auto it = std::lower_bound(stored_times.begin(), stored_times.end(), t);
    std::size_t k = std::size_t(it - stored_times.begin());
    if (k > 0 && (k == stored_times.size() || t - stored_times[k - 1] <= stored_times[k] - t)) --k;
    if (std::find(out.begin(), out.end(), k) == out.end()) out.push_back(k);
  }
  return out;
}

}  // namespace gp
