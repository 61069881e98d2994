#include "run/time_step.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

namespace gp {

TimeStepChoice choose_time_step(const ColumnModel& m, const Scene& s) {
  TimeStepChoice t;
  const ContactLaw law{m.law.n, m.law.a};
  const double v = s.impulse.velocity;
  double m_min = 1e300;
  for (std::size_t i = 0; i < m.grain_count(); ++i)
    if (m.inv_mass[i] > 0) m_min = std::min(m_min, m.mass[i]);
  // Head-on impact of the top grain on the column: all its kinetic energy into one contact.
  const double d_imp = std::pow(s.physics.mass * v * v / (2.0 * m.law.a), 1.0 / m.law.n);

  std::vector<double> load(m.grain_count(), 0.0);
  const int surface_rows = 4;
  for (std::size_t c = 0; c < m.contact_count(); ++c) {
    const double d = m.delta0[c];
    const double r = m.r_c - d;
    double kn = std::max(law.stiffness(d), std::fabs(law.force(d)) / r);
    t.k_static_max = std::max(t.k_static_max, law.stiffness(d));
    // The impact's compression matters at the surface, where it dominates the static overlap.
    const int row = std::max(m.ca[c], m.cb[c]) / m.width;
    if (row >= m.rows - surface_rows) {
      double ki = law.stiffness(std::max(d, 0.0) + d_imp);
      t.k_impulse_max = std::max(t.k_impulse_max, ki);
      kn = std::max(kn, ki);
    }
    load[m.ca[c]] += kn;
    load[m.cb[c]] += kn;
  }
  double w2 = 0.0;
  for (std::size_t i = 0; i < m.grain_count(); ++i)
    if (m.inv_mass[i] > 0) w2 = std::max(w2, 2.0 * load[i] * m.inv_mass[i]);
  t.omega_max = std::sqrt(w2);
  t.stability_dt = 2.0 / t.omega_max;
  const bool impulse_dominates = t.k_impulse_max > t.k_static_max;
  if (s.integrator.dt) {
    t.dt = *s.integrator.dt;
    t.automatic = false;
    t.reason = fmt::format("given; {:.3g} of the Verlet stability limit 2/ω_max = {:.4g} (ω_max = {:.4g} from the {} contact)",
                           t.dt / t.stability_dt, t.stability_dt, t.omega_max,
                           impulse_dominates ? "impact-compressed surface" : "stiffest static");
  } else {
    t.automatic = true;
    t.dt = std::sqrt(24.0 * s.integrator.tolerance) / t.omega_max;
    t.reason = fmt::format(
        "auto: dt = sqrt(24·tol)/ω_max with tol = {:g} (phase error of the fastest mode per period); "
        "ω_max = {:.4g} from the {} contact (k_static_max = {:.4g}, k_impact = {:.4g}, δ_impact = {:.3g}); "
        "dt = {:.3g} of the stability limit",
        s.integrator.tolerance, t.omega_max, impulse_dominates ? "impact-compressed surface" : "stiffest static",
        t.k_static_max, t.k_impulse_max, d_imp, t.dt / t.stability_dt);
  }
  return t;
}

}  // namespace gp
