#include "stepper/stiffness_bound.hpp"

#include <algorithm>
#include <cmath>

#include "model/force_law.hpp"

namespace gp {

// Runs at every energy sample (Simulation::check_stability_limit), so the force law is the
// specialised one (n = 5/2: one sqrt) rather than ContactLaw's two pow() calls per contact.
namespace {

template <class Overlap>
StiffnessBound bound(const ColumnModel& m, const Overlap& overlap, int from_row) {
  StiffnessBound b;
  std::vector<double> load(m.grain_count(), 0.0);
  const int row0 = std::max(from_row - 1, 0);
  dispatch_force_law(m.law, [&](const auto& law) {
    for (std::size_t c = m.contact_row_begin[row0]; c < m.contact_count(); ++c) {
      const double d = overlap(c);
      if (!(d > 0)) {
        if (std::isnan(d)) b.omega_max = NAN;
        continue;
      }
      const double k = law.stiffness(d);
      const double kn = std::max(k, law.contact_force(d) / (m.r_c - d));
      if (k > b.k_max) {
        b.k_max = k;
        b.overlap_at_k_max = d;
        b.row_at_k_max = m.cb[c] / m.layer_size();
      }
      load[m.ca[c]] += kn;
      load[m.cb[c]] += kn;
    }
    return 0;
  });
  if (std::isnan(b.omega_max)) return b;
  double w2 = 0.0;
  for (std::size_t i = 0; i < m.grain_count(); ++i)
    if (m.inv_mass[i] > 0) w2 = std::max(w2, 2.0 * load[i] * m.inv_mass[i]);
  b.omega_max = std::sqrt(w2);
  return b;
}

}  // namespace

StiffnessBound stiffness_bound(const ColumnModel& m, const std::function<double(std::size_t)>& overlap, int from_row) {
  return bound(m, overlap, from_row);
}

StiffnessBound stiffness_bound(const ColumnModel& m, std::span<const double> overlaps, int from_row) {
  return bound(m, [&](std::size_t c) { return overlaps[c]; }, from_row);
}

StiffnessBound stiffness_bound(const ColumnModel& m, const ColumnState& s) {
  return stiffness_bound(m, [&](std::size_t c) { return contact_overlap(m, s, c); }, s.active_from);
}

}  // namespace gp
