// The stepper: one clear step function advancing a ColumnState by dt.
//
// Forces are integrated *relative to the ground state*: a contact contributes
// F(δ) n̂ − f0 n̂0, and gravity is balanced by the f0 terms, so a grain whose
// neighbourhood is at rest feels exactly zero force. That keeps weak pulses at
// full precision and lets the active region skip the resting column with a
// bitwise-identical result (see advance_active_region()).
#pragma once

#include <vector>

#include "model/column.hpp"
#include "scene/scene.hpp"

namespace gp {

struct StepConfig {
  Method method = Method::Verlet;
  double dt = 1e-3;
  bool active_region = true;   // integrate only rows >= state.active_from
  int active_margin = 32;      // rows added each time the disturbance nears the edge
};

class Stepper {
 public:
  Stepper(const ColumnModel& m, StepConfig cfg);
  // Sizes integrator arrays and computes the accelerations of the current state.
  void prepare(ColumnState& s);
  // Advances one time step.
  void step(ColumnState& s);
  // Accelerations of the current displacements (rows >= from_row; all when from_row <= 1).
  void compute_accelerations(ColumnState& s, int from_row);
  const StepConfig& config() const { return cfg_; }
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
};

// Grains in rows [lo, rows): the index range a step touches.
inline std::size_t first_grain_of_row(const ColumnModel& m, int row) { return std::size_t(row) * m.width; }

}  // namespace gp
