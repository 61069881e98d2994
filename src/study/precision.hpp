// Work–precision study: error against cost for every integrator.
//
// For each fixed-step method (Verlet, Gear3, Yoshida4) a sweep of dt,
// ω_max dt = 2^-1 … 2^-levels, and for dopri5 a sweep of tolerances; each run
// records
//   - arrival-time error: at fixed probe depths, the time of the first large
//     speed maximum of the grain (row) there (study/peak_probe.hpp), against
//     the reference run, max over depths of |Δt| / t;
//   - energy error: max over the run of |E(t) − E(0)| / E_injected (no
//     reference needed), and its drift rate (least-squares slope in time);
//   - cost: wall time and CPU time of the stepping loop, force evaluations.
// All runs are sampled on the grid of the coarsest dt so that the probe's
// interpolation error cancels in the differences. The reference is Yoshida4
// (the highest-order symplectic method) at dt 4× below the sweep's smallest;
// its own error is estimated by a second run at twice its dt, divided by 15
// (fourth order: error(2h) − error(h) = 15 error(h)). observed_order is the
// least-squares slope of log(error) against log(dt) over the points between
// 30× the reference's error and 1e-2 (for dopri5 against the mean accepted
// substep, leaving out runs whose substeps were all capped by the sampling
// interval Δ, which is also dopri5's sampling interval in auto mode). The error at each method's auto dt (integrator.tolerance of the
// scene) is interpolated on the sweep's log–log line.
#pragma once

#include <cmath>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "scene/scene.hpp"

namespace gp {

struct PrecisionOptions {
  std::string scene_path;              // empty = embedded default
  std::vector<std::string> overrides;  // --set key=value
  std::vector<double> depths;          // probe depths; empty = {100, 300, 1000, 3000} below until_depth/1.2
  double until_depth = 0;              // 0 = 1.25 × deepest probe (and ≤ the scene's)
  int levels = 5;                      // fixed-step sweep: ω_max dt = 2^-1 … 2^-levels
  std::vector<double> tolerances;      // dopri5 sweep; empty = 1e-6 … 1e-11
  std::vector<Method> methods;         // empty = all four
};

struct PrecisionPoint {
  Method method = Method::Verlet;
  double dt = 0;           // fixed-step dt, or dopri5's mean accepted substep
  double omega_dt = 0;     // ω_max dt
  double tolerance = 0;    // dopri5 only
  std::string status;      // completed | failed | refused
  std::string failure;
  std::vector<double> peak_times;        // per probe depth
  std::vector<double> tracker_arrivals;  // Simulation::arrival_times() at the probe depths (for comparison)
  double arrival_err = NAN;          // max_z |Δt(z)| / t(z) against the reference
  double arrival_err_abs = NAN;      // max_z |Δt(z)|
  double tracker_arrival_err = NAN;  // same for the tracker's arrival times
  double energy_err = NAN, energy_err_final = NAN, energy_drift_rate = NAN;  // relative to E_injected; rate per unit time
  double wall_s = 0, cpu_s = 0;
  long long force_evaluations = 0, steps = 0, substeps = 0;
};

struct MethodSweep {
  Method method = Method::Verlet;
  std::vector<PrecisionPoint> points;
  double observed_order = NAN;         // arrival-time error vs dt
  double observed_order_energy = NAN;  // energy error vs dt
  // Why an order is NaN: the levels it could use (errors inside the band) and the band itself.
  int order_levels = 0, order_levels_energy = 0;
  double order_band_lo = NAN, order_band_lo_energy = 1e-13;
  double auto_dt = NAN;                // the scene's auto dt for this method
  double auto_arrival_err = NAN, auto_energy_err = NAN;  // interpolated at auto_dt
};

struct PrecisionResult {
  Scene scene;
  std::vector<double> depths;
  double omega_max = 0, grid = 0;  // probe sampling interval Δ (= the coarsest dt)
  PrecisionPoint reference, reference_check;
  double reference_error = NAN;    // estimated relative arrival-time error of the reference
  std::vector<MethodSweep> sweeps;
  std::string arrival_measure;     // one-sentence definition, for the outputs
};

PrecisionResult run_precision_study(const PrecisionOptions& opt, const std::function<void(const std::string&)>& log = {});

// DIR/precision.csv, DIR/precision.json, DIR/work_precision.png (all written atomically).
void write_precision_outputs(const PrecisionResult& r, const std::filesystem::path& dir);

// The human-readable table and observed orders.
std::string precision_report(const PrecisionResult& r);

}  // namespace gp
