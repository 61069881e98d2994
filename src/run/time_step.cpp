#include "run/time_step.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "stepper/mode_analysis.hpp"
#include "stepper/stiffness_bound.hpp"

namespace gp {

TimeStepChoice choose_time_step(const ColumnModel& m, const Scene& s) {
  TimeStepChoice t;
  const ContactLaw& law = m.law;
  const double v = s.impulse.velocity;
  // Head-on impact of the top grain on the (free) grain below: the collision's relative kinetic energy
  // E = ½ μ v², μ = m/2, all stored in one contact pre-compressed to δ0, whose energy above the ground
  // state is V(δ) − V(δ0) − f(δ0)(δ − δ0) (the potential of the forces integrated). An upper bound on the
  // overlaps the pulse reaches (the grain below is pushed on, not held; tests/numerics/test_stability_matrix.cpp
  // compares it with the stiffness actually reached); the run-time check catches anything beyond.
  const double E = 0.5 * (0.5 * s.physics.mass) * v * v;
  const double d_imp = std::pow(E / m.law.a, 1.0 / m.law.n);  // from an uncompressed contact
  auto compressed = [&](double d0) {
    // V convex with V'' nondecreasing (n ≥ 2) ⇒ the excess energy grows at least like V(δ − δ0): δ ≤ δ0 + d_imp.
    auto excess = [&](double d) { return law.potential(d) - law.potential(d0) - law.force(d0) * (d - d0); };
    double lo = d0, hi = d0 + d_imp;
    for (int i = 0; i < 100; ++i) {
      const double mid = 0.5 * (lo + hi);
      (excess(mid) < E ? lo : hi) = mid;
    }
    return hi;
  };

  // The impact's compression matters at the surface, where it dominates the static overlap.
  const int surface_rows = 4;
  auto overlap = [&](std::size_t c) {
    const double d = std::max(m.delta0[c], 0.0);
    const int row = std::max(m.ca[c], m.cb[c]) / m.layer_size();
    if (row >= m.rows - surface_rows) {
      const double di = compressed(d);
      t.k_impulse_max = std::max(t.k_impulse_max, law.stiffness(di));
      return di;
    }
    return d;
  };
  for (std::size_t c = 0; c < m.contact_count(); ++c) t.k_static_max = std::max(t.k_static_max, law.stiffness(m.delta0[c]));
  t.omega_max = stiffness_bound(m, overlap).omega_max;

  const Method method = s.integrator.method;
  const double limit = stability_limit_omega_dt(method);  // +inf for dopri5
  t.stability_dt = limit / t.omega_max;
  const bool impulse_dominates = t.k_impulse_max > t.k_static_max;
  const char* source = impulse_dominates ? "impact-compressed surface" : "stiffest static";
  if (s.integrator.dt) {
    t.dt = *s.integrator.dt;
    t.automatic = false;
    if (method == Method::DormandPrince)
      t.reason = fmt::format("given sampling interval; dopri5 picks its own substeps (ω_max = {:.4g} from the {} contact)",
                             t.omega_max, source);
    else
      t.reason = fmt::format("given; {:.3g} of the {} stability limit {:.4g}/ω_max = {:.4g} (ω_max = {:.4g} from the {} contact)",
                             t.dt / t.stability_dt, method_name(method), limit, t.stability_dt, t.omega_max, source);
    return t;
  }
  t.automatic = true;
  const double tol = s.integrator.tolerance;
  double x = method == Method::DormandPrince ? kAdaptiveSamplingOmegaDt : omega_dt_for_tolerance(method, tol);
  // Gear's linear-mode error (a slight damping) understates what it does to a strong, non-smooth impact:
  // at its own x the energy error on 1d_hertz_strong was 10× tol (docs/numerics.md). Cap it at Verlet's.
  if (method == Method::Gear3) x = std::min(x, omega_dt_for_tolerance(Method::Verlet, tol));
  t.dt = x / t.omega_max;
  if (method == Method::DormandPrince)
    t.reason = fmt::format(
        "auto: sampling interval ω_max dt = {:.4g} (substeps never exceed it); dopri5's controller keeps each "
        "substep's local error below tol·v_impact with tol = {:g}; ω_max = {:.4g} from the {} contact (k_static_max = {:.4g}, "
        "k_impact = {:.4g}, δ_impact = {:.3g})",
        x, tol, t.omega_max, source, t.k_static_max, t.k_impulse_max, d_imp);
  else
    t.reason = fmt::format(
        "auto: ω_max dt = {:.4g}, where the fastest mode's {} error per radian |λ − e^(iωdt)|/(ωdt) equals tol = {:g}; "
        "ω_max = {:.4g} from the {} contact (k_static_max = {:.4g}, k_impact = {:.4g}, δ_impact = {:.3g}); "
        "dt = {:.3g} of the stability limit",
        x, method_name(method), tol, t.omega_max, source, t.k_static_max, t.k_impulse_max, d_imp, t.dt / t.stability_dt);
  return t;
}

}  // namespace gp
