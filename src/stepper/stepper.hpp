// The stepper: one clear step function advancing a ColumnState by dt.
//
// Forces are integrated *relative to the ground state*: a contact contributes
// F(δ) n̂ − f0 n̂0, and gravity is balanced by the f0 terms, so a grain whose
// neighbourhood is at rest feels exactly zero force. That keeps weak pulses at
// full precision and lets the active region skip the resting column with a
// bitwise-identical result (see advance_active_region()).
#pragma once

#include <memory>
#include <vector>

#include "model/column.hpp"
#include "scene/scene.hpp"

namespace gp {

class Dopri5Integrator;  // stepper/dopri5.hpp

struct StepConfig {
  Method method = Method::Verlet;
  double dt = 1e-3;
  bool active_region = true;   // integrate only rows >= state.active_from
  int active_margin = 32;      // rows added each time the disturbance nears the edge
  // Adaptive methods (dopri5): local error target and its scales (see stepper/dopri5.hpp).
  double tolerance = 1e-3, velocity_scale = 1.0, omega_ref = 1.0;
  bool gear_zero_start = false;  // gear3: jerk b = 0 at the start instead of da/dt (stepper/gear_start.hpp)
};

class Stepper {
 public:
  Stepper(const ColumnModel& m, StepConfig cfg);
  ~Stepper();
  // Sizes integrator arrays and computes the accelerations of the current state.
  void prepare(ColumnState& s);
  // Advances one time step.
  void step(ColumnState& s);
  // Accelerations of the current displacements (rows >= from_row; all when from_row <= 1).
  void compute_accelerations(ColumnState& s, int from_row);
  const StepConfig& config() const { return cfg_; }
  const ColumnModel& model() const { return m_; }
  // Force evaluations made by step() so far (Verlet, Gear 1 per step; Yoshida 3; dopri5 varies).
  long long force_evaluations() const { return force_evals_; }
  const Dopri5Integrator* adaptive() const { return dopri_.get(); }  // null unless dopri5
  // Free grains actually integrated in the last step.
  long integrated_grains() const { return last_integrated_; }

 private:
  void grow_active_region(ColumnState& s);
  void verlet_step(ColumnState& s, int lo);
  void gear3_step(ColumnState& s, int lo);

  const ColumnModel& m_;
  StepConfig cfg_;
  std::vector<double> df_;  // per-contact scratch (1D dynamic force)
  std::vector<double> a_pred_z_, a_pred_x_;  // Gear: predicted accelerations
  long last_integrated_ = 0;
  long long force_evals_ = 0;
  std::unique_ptr<Dopri5Integrator> dopri_;
};

// Grains in rows [lo, rows): the index range a step touches.
inline std::size_t first_grain_of_row(const ColumnModel& m, int row) { return std::size_t(row) * m.width; }

}  // namespace gp
