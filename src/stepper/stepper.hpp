// The stepper: one clear step function advancing a ColumnState by dt.
//
// Forces are integrated *relative to the ground state*: a contact contributes
// F(δ) n̂ − f0 n̂0, and gravity is balanced by the f0 terms, so a grain whose
// neighbourhood is at rest feels exactly zero force. That keeps weak pulses at
// full precision and lets the active region skip the resting column with a
// bitwise-identical result (see grow_active_region()).
//
// The force kernels live beside this file: chain_kernel (1D), lattice_kernel
// (2D, using the lattice's rows and fixed neighbours) and contact_list_kernel
// (any topology; the reference the lattice and layer kernels are tested against),
// and layer_kernel (3D close-packed layers). With threads > 1 a step is split by
// rows (layers) over a team; every grain's force sum is
// formed in the same order either way, so results are bit-identical whatever
// the number of threads.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "model/column.hpp"
#include "scene/scene.hpp"
#include "stepper/chain_blocked.hpp"
#include "stepper/layer_bonds.hpp"
#include "stepper/layer_kernel.hpp"
#include "stepper/lattice_bonds.hpp"
#include "stepper/lattice_kernel.hpp"

namespace gp {

class Dopri5Integrator;  // stepper/dopri5.hpp

struct StepConfig {
  Method method = Method::Verlet;
  double dt = 1e-3;
  bool active_region = true;   // integrate only rows >= state.active_from
  int active_margin = 32;      // rows added each time the disturbance nears the edge
  int threads = 1;             // threads per step (results do not depend on it)
  // Grains per thread below which a step stays on one thread (start-up and join
  // cost more than they save). Tests set it to 1 to exercise threads on small columns.
  int min_grains_per_thread = 4096;
  // 2D, 3D: use the general contact-list kernel even where the lattice (layer) kernel applies.
  bool force_contact_list = false;
  // Adaptive methods (dopri5): local error target and its scales (see stepper/dopri5.hpp).
  double tolerance = 1e-3, velocity_scale = 1.0, omega_ref = 1.0;
  bool gear_zero_start = false;  // gear3: jerk b = 0 at the start instead of da/dt (stepper/gear_start.hpp)
  // 1D Verlet in step_many(): up to this many steps per pass over the chain
  // (stepper/chain_blocked.hpp); 1 steps one at a time. 32 was the fastest at N = 1e6
  // (bench/chain-blocking.sh, docs/performance.md).
  int chain_pass_steps = 32;
};

// What step_many hands to an observer that reads the steps inside its passes (the front
// tracker, run/simulation.cpp): after each step that is a multiple of `every`, vz of grains
// [lo, hi). 1D only (the chain is what step_many takes in passes).
struct StepRecording {
  std::int64_t every = 1;
  int lo = 0, hi = 0;
  std::vector<std::int64_t> steps;  // the steps recorded, in order
  std::vector<int> active_from;     // the state's active_from at each
  std::vector<double> vz;           // hi − lo values per recorded step, in the same order
  const double* at(std::size_t j) const { return vz.data() + j * std::size_t(hi - lo); }
};

class Stepper {
 public:
  Stepper(const ColumnModel& m, StepConfig cfg);
  ~Stepper();
  // Sizes integrator arrays and computes the accelerations of the current state.
  void prepare(ColumnState& s);
  // Advances one time step.
  void step(ColumnState& s);
  // Advances k steps, the same bits as k calls of step(). 1D Verlet takes them in passes
  // of several steps, one sweep up the chain each (stepper/chain_blocked.hpp); the active
  // region grows only between passes, as step() would grow it. Returns the grain-steps integrated.
  // With record, also records the velocities it asks for at the steps it asks for (1D).
  long long step_many(ColumnState& s, std::int64_t k, StepRecording* record = nullptr);
  // The counters below, for a caller that puts the state back to an earlier step and steps again.
  struct Counters {
    long long force_evals = 0;
    long integrated = 0;
    int team = 1, pass = 1;
  };
  Counters counters() const { return {force_evals_, last_integrated_, last_team_, last_pass_}; }
  void restore_counters(const Counters& c) {
    force_evals_ = c.force_evals, last_integrated_ = c.integrated, last_team_ = c.team, last_pass_ = c.pass;
  }
  // Accelerations of the current displacements (rows >= from_row; all when from_row <= 1).
  void compute_accelerations(ColumnState& s, int from_row);
  const StepConfig& config() const { return cfg_; }
  const ColumnModel& model() const { return m_; }
  // Force evaluations made by step() so far (Verlet, Gear 1 per step; Yoshida 3; dopri5 varies).
  long long force_evaluations() const { return force_evals_; }
  const Dopri5Integrator* adaptive() const { return dopri_.get(); }  // null unless dopri5
  // Free grains actually integrated in the last step.
  long integrated_grains() const { return last_integrated_; }
  // Threads the last step ran on (≤ config().threads).
  int last_team_size() const { return last_team_; }
  // Steps the last pass of step_many() took at once (1: a plain step()).
  int last_pass_steps() const { return last_pass_; }
  // Which kernel runs: "chain" in 1D; "lattice rows" or "contact list: <reason>" in 2D;
  // "close-packed layers" or "contact list (3D): <reason>" in 3D.
  std::string kernel_name() const;

 private:
  void grow_active_region(ColumnState& s);
  void verlet_step(ColumnState& s, int lo);
  int chain_pass_length(ColumnState& s, std::int64_t k);
  void chain_verlet_pass(ColumnState& s, int lo, int steps, const kernel::ChainPassRecord* record);
  void gear3_step(ColumnState& s, int lo);
  int team_size(int lo) const;
  bool use_lattice() const { return bonds_.usable && !cfg_.force_contact_list; }
  bool use_layers() const { return layer_bonds_.usable && !cfg_.force_contact_list; }
  // 2D and 3D columns off their kernel's pattern: the general serial kernel.
  bool uses_contact_list() const { return m_.dimension >= 2 && !use_lattice() && !use_layers(); }
  void layer_verlet_step(ColumnState& s, int lo, int T);
  // Accelerations of rows [max(lo−1, 1) …) on one thread of a team (t of T).
  void accelerations_part(ColumnState& s, int lo, int t, int T, bool kick);

  const ColumnModel& m_;
  StepConfig cfg_;
  kernel::LatticeBonds bonds_;                  // 2D: the contacts by lattice slot
  std::vector<kernel::LatticeScratch> scratch_;  // one per thread
  kernel::LayerBonds layer_bonds_;              // 3D: the contacts by layer slot
  std::vector<kernel::LayerScratch> layer_scratch_;  // one per thread
  std::vector<double> a_pred_z_, a_pred_x_, a_pred_y_;  // Gear: predicted accelerations
  std::vector<double> ghosts_;                  // team: per thread, the drifted grains (1D), rows (2D) or layers (3D) just below and above its part
  long last_integrated_ = 0;
  int last_team_ = 1;
  int last_pass_ = 1;
  // step_many, 1D team: ghosts_ holds each border's u per step of the pass, computed on this
  // copy of the grains around the border (chain_border_ghosts).
  std::vector<double> ghost_copy_;
  std::vector<double*> record_at_;  // step_many with a recording: where each step of a pass records (null: not)
  long long force_evals_ = 0;
  std::unique_ptr<Dopri5Integrator> dopri_;
};

// Lowest row >= from_row that is not exactly at rest (displacement, velocity,
// acceleration all zero); every row in [from_row, result) is. m.rows if none moves.
// Observers sum only from there: the rows below contribute exact zeros.
int first_row_in_motion(const ColumnModel& m, const ColumnState& s, int from_row);

// Steps from s until s.time first reaches t, as step() computes time (step · dt); at least 1.
std::int64_t steps_until_time(const ColumnState& s, double dt, double t);

// Grains in rows [lo, rows): the index range a step touches.
inline std::size_t first_grain_of_row(const ColumnModel& m, int row) { return std::size_t(row) * m.layer_size(); }

}  // namespace gp
