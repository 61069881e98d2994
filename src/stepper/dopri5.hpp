// Adaptive Dormand–Prince 5(4) (Boost.Odeint runge_kutta_dopri5 under its
// controlled stepper) on the column's state vector.
//
// Stepper::step() asks for one interval dt (the sampling interval of the
// run); inside it the controller picks its own substeps. The odeint state is
// y = [ω u, v] over the active rows (x parts too in 2D), ω = ω_ref rounded to a power of two: scaling the
// displacements by the fastest mode's frequency gives both halves velocity
// units, so one absolute tolerance serves both. The controller keeps every
// substep's local error estimate below
//     tolerance · v_impact   (in each velocity and each ω_ref·displacement),
// with no relative part, since the column at rest has no natural scale.
//
// Active region: the six stages of a substep spread a disturbance by at most
// seven rows, so before every substep eight rows at the lower edge must be at
// rest, else the region grows by `margin` rows and the controller restarts
// (FSAL derivative recomputed). Rows below the edge then stay exactly at
// rest, and the result is bitwise identical to integrating every grain.
#pragma once

#include <cstdint>
#include <memory>

#include "model/column.hpp"

namespace gp {

class Stepper;

struct AdaptiveCounters {
  std::int64_t accepted = 0, rejected = 0;  // substeps
  std::int64_t evaluations = 0;             // force evaluations
  double smallest = 0, largest = 0;         // accepted substep lengths
};

class Dopri5Integrator {
 public:
  // tolerance: see above; v_scale: the impact velocity; omega_ref: fastest-mode frequency (scales u).
  Dopri5Integrator(const ColumnModel& m, double tolerance, double v_scale, double omega_ref, bool active_region,
                   int margin = 32);
  ~Dopri5Integrator();
  // Advances s by dt on rows >= lo (lo may be lowered to grow the active region; s.active_from follows).
  // Returns the force evaluations used.
  std::int64_t advance(Stepper& st, ColumnState& s, int& lo, double dt);
  const AdaptiveCounters& counters() const { return counters_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  AdaptiveCounters counters_;
};

}  // namespace gp
