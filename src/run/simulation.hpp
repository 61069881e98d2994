// Simulation: one scene, built into a column and advanced on demand.
//
// This is the single code path behind `grainpulse run`, the UI's Run button
// and the figure generator: build (scene → ground state), then advance in
// chunks while the observers sample. Callers read results through the
// accessors; they never touch the stepper.
#pragma once

#include <chrono>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "model/column.hpp"
#include "observers/sensors.hpp"
#include "observers/snapshot.hpp"
#include "scene/scene.hpp"

namespace gp {

struct DefectReport;  // builder/defects.hpp
struct Checkpoint;

struct FrontSample {
  std::int64_t step;
  double time;
  double depth;     // front depth in rows below the surface (sub-row, parabolic refinement)
  int row;          // row index of the fastest grain/row
  double speed;     // speed of the fastest grain/row
  double edge;      // leading edge: deepest depth the pulse has reached (sub-row; observers/pulse_tracker.hpp)
};

struct SpeedPoint {
  double depth;   // rows below the surface
  double c;       // measured local speed (rows per unit time)
  double c0;      // analytic long-wave speed at that depth
  double arrival; // first time the front reached this depth
};

// The pulse at one moment as frames, the panel and `grainpulse render` show it
// (observers/speed_profile.hpp: front_reading).
struct FrontReading {
  double front_depth = 0.0;  // the latest sample's depth
  double speed_depth = 0.0;  // where c is measured (0: not yet)
  double c = 0.0;            // 0 while unknown
};

struct EnergySample {
  std::int64_t step;
  double time;
  double kinetic;        // Σ ½ m v²
  double contact;        // Σ [V(δ) − V(δ0)]
  double gravitational;  // Σ m g u_z (relative to the ground state)
  double total;          // kinetic + contact + gravitational, computed without cancellation
  double sideways_kinetic;  // 2D: Σ ½ m vx² (lattice symmetry watch); 0 in 1D
};

// Vertical velocity of one grain, sampled every `interval` from t = 0
// (recorded only when the scene sets analysis.spectra_depths).
struct VelocityTrace {
  double depth = 0;      // rows below the surface
  int grain = 0;         // grain index (2D: column 0 of the row)
  double interval = 0;   // time between samples
  std::vector<double> vz;
};

// Mean kinetic energy per grain of each row at one time (analysis.ke_profile_times).
struct KineticProfile {
  double requested_time = 0;
  double time = 0;                 // first step at or after the requested time
  std::vector<double> ke_by_depth; // index = depth (0 = surface)
};

struct PowerLawFit {
  double slope = 0, slope_err = 0, intercept = 0;  // log c = intercept + slope log z
  int points = 0;
  double from = 0, to = 0;
};

enum class RunStatus { Running, Completed, Interrupted, Failed };
const char* status_name(RunStatus s);

// Why dt is what it is: the summary reports this.
struct TimeStepChoice {
  double dt = 0;
  bool automatic = false;
  double k_static_max = 0;   // stiffest ground-state contact
  double k_impulse_max = 0;  // stiffest contact expected inside the impulse's compression
  double omega_max = 0;      // highest normal-mode frequency bound (Gershgorin)
  double stability_dt = 0;   // 2 / omega_max (Verlet limit)
  std::string reason;
};

struct SimulationStats {
  double wall_build_s = 0, wall_step_s = 0;
  std::int64_t grain_steps = 0;           // grains actually integrated × steps
  std::int64_t grain_steps_effective = 0; // free grains × steps (as if all were integrated)
  double energy_drift_max = 0;            // max |E(t) − E(0)| / E_injected
  double energy_drift_final = 0;
  double ground_state_residual = 0;       // max |net force| / max contact force on the prepared state
  double sideways_ke_max = 0;             // 2D symmetry watch
  double symmetry_broken_time = -1;       // first time sideways KE exceeded its threshold (−1: never)
  std::int64_t force_evaluations = 0;     // calls of the force kernel by the integrator (machine-independent cost)
  std::int64_t substeps_accepted = 0, substeps_rejected = 0;  // adaptive methods (dopri5)
  // 1D Verlet in passes (Stepper::step_many): front samples taken from what a pass recorded inside
  // it, and the most steps one pass took.
  std::int64_t recorded_samples = 0;
  int longest_pass = 1;
};

class Simulation {
 public:
  explicit Simulation(const Scene& scene);
  ~Simulation();
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  // Advances at most max_steps steps (stops early at the run's end condition).
  // Returns the number of steps taken. Throws NumericalFailure on NaN/overlap/energy blow-up.
  std::int64_t advance(std::int64_t max_steps);
  // Advances by simulation time dt_sim (rounded to whole steps).
  std::int64_t advance_time(double dt_sim);
  // Expected simulation time for the run (front at until_depth, from c0(z)); for progress and frame intervals.
  double expected_duration() const;
  bool finished() const;       // until_depth reached or max_time passed
  RunStatus status() const;
  void mark_interrupted();

  const Scene& scene() const;
  const ColumnModel& model() const;
  const ColumnState& state() const;
  ColumnSnapshot snapshot(bool with_forces = true) const;  // forces: see make_snapshot

  const TimeStepChoice& time_step() const;
  const std::vector<FrontSample>& front_track() const;
  const std::vector<EnergySample>& energies() const;
  double injected_energy() const;
  double front_depth() const;          // latest front depth (rows): the fastest row
  double leading_edge_depth() const;   // deepest the pulse's leading edge has reached (rows)
  FrontReading front_reading() const;  // latest local c and the depth it is read at (0 while unknown)
  // Analytic long-wave speed (rows/time) of the pristine column; with mass
  // defects, of a pristine column of grains of the mean mass m̄ (Eq. 18).
  double c0_at_depth(double depth) const;
  // Voids / mass defects: what was built and how it relaxed (report.any = false for pristine columns).
  const DefectReport& defects() const;
  // Local speed c(z) at log-spaced depths inside the travelled range (computed on demand).
  std::vector<SpeedPoint> speed_profile() const;
  // Local speed at one depth (c = NaN when the front has not covered its window).
  SpeedPoint speed_at(double depth) const;
  // Arrival time of the front at each integer depth 0..deepest (NaN = not reached).
  std::vector<double> arrival_times() const;
  PowerLawFit fit() const;             // log–log fit over [fit_from, fit_to] ∩ travelled range
  double predicted_slope() const;      // [1 − 1/(n−1)]/2
  SimulationStats stats() const;
  std::string failure_reason() const;
  // Recorders (empty unless the scene asks: analysis.spectra_depths, analysis.ke_profile_times).
  const std::vector<VelocityTrace>& velocity_traces() const;
  const std::vector<KineticProfile>& kinetic_profiles() const;
  // The scene's [[sensor]]s (observers/sensors.hpp), sampled at the front tracker's interval; empty without.
  const std::vector<SensorTrace>& sensor_traces() const;
  // Off: the guards that end a run whose pulse front is lost or stalled (the fastest row far behind the
  // pulse, or no deeper for long) stay quiet. For time-limited runs that listen rather than track
  // (`grainpulse sound`: a heavy inclusion's grains ring faster than the pulse behind it); on by default.
  void set_front_guards(bool on);
  // Called with the state after every step (precision probes, error estimates). Empty = none.
  void set_step_observer(std::function<void(const ColumnState&)> observer);

  // Checkpoint / resume (run/checkpoint.hpp): a copy of everything the run
  // needs to continue, and continuing from one. restore() throws
  // std::runtime_error if the checkpoint does not fit this scene's column.
  Checkpoint checkpoint() const;
  void restore(const Checkpoint& c);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

struct NumericalFailure : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace gp
