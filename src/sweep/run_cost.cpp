#include "sweep/run_cost.hpp"
#include "kinds/column_kind.hpp"

#include <algorithm>
#include <cmath>

#include "builder/ground_state.hpp"
#include "model/force_law.hpp"
#include "stepper/mode_analysis.hpp"

namespace gp::sweep {

namespace {

double force_evaluations_per_step(Method m) {
  switch (m) {
    case Method::Verlet:
    case Method::Gear3: return 1;
    case Method::Yoshida4: return 3;
    case Method::DormandPrince: return 6;  // per accepted substep; the substeps per sample are unknown up front
  }
  return 1;
}

}  // namespace

double expected_grain_steps(const Scene& s) {
  const ContactLaw law = s.physics.law();
  const ColumnKind& kind = column_kind(s.column.dimension);
  const double width = kind.grains_per_layer(s.column);
  const double grains = s.column.grains;
  const double lightest = s.defects.mass_fraction > 0 ? s.physics.mass * std::min(1.0, s.defects.mass_ratio) : s.physics.mass;

  // dt as the auto rule would pick it: the stiffest contact is the bottom one (it carries the column)
  // or the surface one during the impact, whichever is stiffer; ω_max ≈ 2 sqrt(k/m) (chain), a bit
  // more in the lattice's denser stiffness matrix.
  double dt = 0;
  if (s.integrator.dt) {
    dt = *s.integrator.dt;
  } else {
    const double d_bottom = std::min(compaction_limit_overlap(s), 0.5);  // parsed scenes stay below 0.5
    const double d_impact = std::pow(s.physics.mass * s.impulse.velocity * s.impulse.velocity / (2 * s.physics.a), 1.0 / s.physics.n);
    const double k = std::max(law.stiffness(d_bottom), law.stiffness(d_impact));
    const double omega = kind.max_frequency_factor * std::sqrt(std::max(k, 1e-300) / lightest);
    double x = s.integrator.method == Method::DormandPrince ? 0.5 : omega_dt_for_tolerance(s.integrator.method, s.integrator.tolerance);
    if (s.integrator.method == Method::Gear3) x = std::min(x, omega_dt_for_tolerance(Method::Verlet, s.integrator.tolerance));
    dt = x / omega;
  }

  double cost = front_travel_cost(s, 0.0, s.run.until_depth) / std::max(dt, 1e-300) * force_evaluations_per_step(s.integrator.method);
  // Building: the ground state is O(N); voids and 2D mass defects are relaxed by damped dynamics first.
  const bool relaxed = s.defects.void_fraction > 0 || s.defects.void_every_rows > 0 ||
                       (!kind.exact_with_mass_defects && s.defects.mass_fraction > 0);
  cost += width * grains * (relaxed ? 2000.0 : 1.0);
  return cost;
}

double front_travel_cost(const Scene& s, double z_from, double z_to) {
  const ContactLaw law = s.physics.law();
  const double width = column_kind(s.column.dimension).grains_per_layer(s.column);
  const double grains = s.column.grains;
  const double mean_mass = s.physics.mass * (1.0 + s.defects.mass_fraction * (s.defects.mass_ratio - 1.0));
  // Front travel at c0(z), accumulating ∫ (active grains) dt over log-spaced depths (from depth 1: c0(0) = 0).
  const double depth = std::max(2.0, s.run.until_depth);
  z_from = std::clamp(z_from, 0.0, depth), z_to = std::clamp(z_to, z_from, depth);
  double t = 0, active_time = 0, z_prev = 0;
  const int points = 64;
  for (int i = 0; i <= points; ++i) {
    const double z = std::exp(std::log(depth) * double(i) / points);
    const double c = std::max(c0_pristine(s.column.dimension, law, s.physics.g, mean_mass, z), 1e-12);
    double dt_seg = (z - z_prev) / c;
    if (t + dt_seg > s.run.max_time) dt_seg = std::max(0.0, s.run.max_time - t);
    // The part of this segment inside [z_from, z_to].
    const double inside = z > z_prev ? std::max(0.0, std::min(z, z_to) - std::max(z_prev, z_from)) / (z - z_prev) : 0.0;
    // The active region reaches a few dozen rows past the front (stepper's margin).
    const double active = s.run.active_region ? std::min(grains, 0.5 * (z + z_prev) + 48.0) : grains;
    active_time += inside * active * dt_seg;
    t += dt_seg;
    z_prev = z;
  }
  return width * active_time;
}

}  // namespace gp::sweep
