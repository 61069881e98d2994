#include "run/simulation.hpp"
#include "kinds/column_kind.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include <fmt/format.h>

#if defined(__SSE__)
#include <pmmintrin.h>
#include <xmmintrin.h>
#endif

#include "builder/defects.hpp"
#include "builder/ground_state.hpp"
#include "observers/energy.hpp"
#include "observers/grain_recorders.hpp"
#include "observers/pulse_tracker.hpp"
#include "observers/speed_profile.hpp"
#include "run/checkpoint.hpp"
#include "run/time_step.hpp"
#include "run/wall_clock.hpp"
#include "stepper/dopri5.hpp"
#include "stepper/mode_analysis.hpp"
#include "stepper/stepper.hpp"
#include "stepper/stiffness_bound.hpp"

namespace gp {

const char* status_name(RunStatus s) {
  switch (s) {
    case RunStatus::Running: return "running";
    case RunStatus::Completed: return "completed";
    case RunStatus::Interrupted: return "interrupted";
    case RunStatus::Failed: return "failed";
  }
  return "?";
}

namespace {

// Flush denormals to zero while stepping: the numerical precursor ahead of the
// pulse decays super-exponentially through the denormal range, where x86
// arithmetic is ~100× slower; flushing also makes "exactly at rest" reachable.
struct FlushDenormals {
#if defined(__SSE__)
  unsigned saved = _mm_getcsr();
  FlushDenormals() { _mm_setcsr(saved | 0x8040); }  // FTZ | DAZ
  ~FlushDenormals() { _mm_setcsr(saved); }
#endif
};

// Pristine columns come straight from the ground-state builder; voids and
// mass defects go through builder/defects.hpp (exact in 1D, relaxed in 2D).
DefectiveColumn build_model(const Scene& s) { return build_defective_column(s); }

}  // namespace

struct Simulation::Impl {
  Scene scene;
  ColumnModel model;
  ColumnState state;
  TimeStepChoice dt_choice;
  std::unique_ptr<Stepper> stepper;
  std::unique_ptr<PulseTracker> tracker;
  std::vector<EnergySample> energies;
  double injected = 0.0;
  double e0 = 0.0;
  int sample_every = 1;
  std::int64_t energy_every = 1;
  RunStatus status = RunStatus::Running;
  std::string failure;
  SimulationStats stats;
  double t_expected = 0.0;
  DefectReport defects;
  std::unique_ptr<VelocityRecorder> velocities;       // only if analysis.spectra_depths is set
  std::unique_ptr<KineticProfileRecorder> ke_profiles;  // only if analysis.ke_profile_times is set
  std::unique_ptr<SensorRecorder> sensors;             // only if the scene lists [[sensor]]s
  std::int64_t free_grains = 0;  // model.free_grain_count(), which counts them
  double c0_mass = 1.0;  // mass in c0(z): the pristine m, or m̄ with mass defects (Eq. 18)
  std::function<void(const ColumnState&)> step_observer;
  bool front_guards = true;

  void check_sample(const FrontSample& f) {
    if (!std::isfinite(f.speed))
      fail(fmt::format("non-finite grain speed at t = {:.6g} (row {}): the integration blew up; lower integrator.dt", f.time,
                       f.row));
    if (!front_guards) return;
    check_lost_front(f);
    check_progress(f.time);  // the sample's own time: a sample replayed after a pass (advance_recorded) is behind the state
  }

  // The paper's front (the fastest row) is lost when it lags the leading edge by more than a pulse's
  // width: something behind the pulse stays faster (heavy kicked grains, energy scattered at voids).
  // Reading c(z) on from it would report that something's motion as the pulse's.
  void check_lost_front(const FrontSample& f) {
    if (scene.analysis.track_window == 0 || edge_at_bottom(f.edge)) return;  // whole-column search; bottom
    const int lag_max = PulseTracker::max_lag(int(f.edge));
    if (f.edge - f.depth > lag_max)
      fail(fmt::format("the fastest row (the paper's pulse front) is at depth {:.1f}, {:.0f} rows behind the pulse's leading "
                       "edge at {:.1f} (more than a pulse's width, {} rows) at t = {:.4g}: grains behind the pulse stay "
                       "faster than it{}, so c(z) by the fastest row is lost from there on; {}",
                       f.depth, f.edge - f.depth, f.edge, lag_max, f.time,
                       defects.mass_defects > 0 && scene.defects.mass_ratio > 1 ? " (heavy grains near the surface: each a striker behind the pulse)"
                       : defects.mass_defects > 0                             ? " (light grains near the surface, rattling)"
                       : defects.voids > 0                                    ? " (energy scattered at the voids)"
                                                                              : "",
                       f.depth >= 10 ? fmt::format("lower run.until_depth below {:.0f}{}", f.depth,
                                                   scene.analysis.track_window > 16 ? ", or narrow analysis.track_window" : "")
                                     : std::string("the pulse itself goes on: run.h5 holds its leading edge "
                                                   "(/observables/pulse_front/leading_edge)")));
  }

  // Never a hang: a front that stops advancing would otherwise run to run.max_time. Two guards.
  //
  // The leading edge (observers/pulse_tracker.hpp) stalls when the pulse itself is stopped or scattered
  // (heavy defects that trap the kick near the surface, say). Patience: the time sound at c0(z) needs to
  // cross kStallRows rows at the edge's depth (c0 with the mean mass m̄ in a defective column), plus a
  // tenth of the time the edge took to get there (a disordered column slows the pulse locally).
  static constexpr double kStallRows = 50.0;
  double edge_seen = 0.0, edge_time = 0.0, edge_patience = 0.0;
  // Within two rows of the deepest free row (rows − 2): there the guards below name a reflection.
  bool edge_at_bottom(double edge) const { return edge >= model.rows - 4; }
  // c0(z) in rows per unit time (m̄ with mass defects), kept off zero for the patience divisions.
  double c0(double z) const { return std::max(c0_pristine(model.dimension, model.law, model.g, c0_mass, z), 1e-12); }
  void check_edge_progress(double t) {
    const double e = std::floor(tracker->deepest_edge());
    if (e > edge_seen || edge_patience == 0.0) {
      edge_seen = std::max(edge_seen, e);
      edge_time = t;
      edge_patience = kStallRows / c0(std::max(1.0, edge_seen)) + 0.1 * edge_time;
      return;
    }
    if (edge_at_bottom(edge_seen)) return;
    const double patience = edge_patience, c0_edge = c0(std::max(1.0, edge_seen));
    if (t - edge_time > patience)
      fail(fmt::format("the pulse front stalled at depth {:.0f}: its leading edge has not gone deeper since t = {:.4g} "
                       "(now t = {:.4g}; waited {:.3g}, the time sound at c0 = {:.3g} rows/time needs to cross {:g} rows, "
                       "plus a tenth of the run so far), so it cannot reach run.until_depth = {:g}: the kick's energy is "
                       "trapped or scattered near the surface{}. Lower run.until_depth (c(z) covers the depths reached){}",
                       edge_seen, edge_time, t, patience, c0_edge, kStallRows, scene.run.until_depth,
                       defects.any ? " by the column's defects" : "",
                       defects.mass_defects > 0 ? ", or lower defects.mass_ratio or defects.mass_fraction" : ""));
  }

  // The fastest row stops going deeper when the pulse reflected from the bottom before run.until_depth,
  // or when the tracker lost it. Patience: half the time taken so far plus the time to cross 50 rows at
  // the mean speed so far (the fastest grain hops back by ~30 rows between lobes at depth).
  // Progress is a whole row: the sub-row refinement lets a fastest row that wanders behind the edge
  // creep deeper by fractions of a row for ever.
  double deepest_seen = 0.0, progress_time = 0.0;
  void check_progress(double t) {
    check_edge_progress(t);
    check_time_budget(t);
    const double d = std::floor(tracker->deepest());
    if (d > deepest_seen) {
      deepest_seen = d;
      progress_time = t;
      return;
    }
    if (edge_at_bottom(edge_seen) && deepest_seen < 50.0) {
      // Something behind the pulse (heavy or rattling grains near the surface) stays faster than the pulse,
      // which has already reached the bottom, in a column too short for the lost-front check (its bound
      // exceeds the column): the fastest row will not get to run.until_depth.
      if (t - std::max(progress_time, edge_time) > 0.5 * edge_time + 50.0 / c0(std::max(1.0, deepest_seen)))
        fail(fmt::format("the fastest row (the paper's pulse front) has stayed at depth {:.0f} since t = {:.4g} while the "
                         "pulse's leading edge reached the bottom (depth {:.0f}) at t = {:.4g}: grains behind the pulse "
                         "stay faster than it{}, so c(z) cannot be measured to run.until_depth = {:g}; lower "
                         "run.until_depth, or read the pulse itself from its leading edge in run.h5 "
                         "(/observables/pulse_front/leading_edge)",
                         deepest_seen, progress_time, edge_seen, edge_time,
                         defects.mass_defects > 0 ? " (the column's heavy grains rattle near the surface)" : "",
                         scene.run.until_depth));
      return;
    }
    if (deepest_seen < 50.0 || progress_time <= 0.0) return;
    const double patience = 0.5 * progress_time + 50.0 * progress_time / deepest_seen;
    if (t - progress_time > patience)
      fail(fmt::format("the pulse front has not gone deeper than {:.1f} since t = {:.4g} (now t = {:.4g}), so it cannot "
                       "reach run.until_depth = {:g}: it reflected from the bottom (the deepest free grain is at depth {}) or "
                       "the tracker lost it; lower run.until_depth or set analysis.track_window = 0 (whole column)",
                       deepest_seen, progress_time, t, scene.run.until_depth, model.rows - 2));
  }

  // The backstop: however the front moves, a run that has taken kTimeBudget times the time sound at
  // c0(z) needs to reach run.until_depth (t_expected; with m̄ in a defective column) is stopped. Shocks
  // are faster than c0 and disordered columns slower by a few times; none comes near this.
  static constexpr double kTimeBudget = 20.0;
  void check_time_budget(double t) {
    if (t_expected > 0 && t > kTimeBudget * t_expected && scene.run.max_time > kTimeBudget * t_expected)
      fail(fmt::format("the pulse front is at depth {:.1f} (leading edge {:.1f}) after t = {:.4g}, {:g} times the time "
                       "sound at c0(z) needs to reach run.until_depth = {:g} (t = {:.4g}): the pulse is trapped or lost; "
                       "lower run.until_depth (c(z) covers the depths reached)",
                       tracker->deepest(), tracker->deepest_edge(), t, kTimeBudget, scene.run.until_depth,
                       t_expected));
  }

  void fail(const std::string& why) {
    status = RunStatus::Failed;
    failure = why;
    throw NumericalFailure(why);
  }

  // Per energy sample: the contacts' overlaps once, for the energy, the overlap check and the
  // stability bound, and only above the rows still exactly at rest (with the active region
  // off too: the column ahead of the pulse is at rest to the last bit), which add exact zeros.
  std::vector<double> overlaps;
  void sample_energy() {
    const int from = first_row_in_motion(model, state, std::max(state.active_from, 1));
    contact_overlaps(model, state, from, overlaps);
    EnergySample e = measure_energy(model, state, from, overlaps);
    energies.push_back(e);
    if (!std::isfinite(e.total))
      fail(fmt::format("non-finite energy at t = {:.6g}: the integration blew up; lower integrator.dt", e.time));
    const double drift = std::fabs(e.total - e0) / injected;
    stats.energy_drift_max = std::max(stats.energy_drift_max, drift);
    stats.energy_drift_final = drift;
    if (drift > 0.5)
      fail(fmt::format("energy error {:.3g} of the injected energy at t = {:.6g} exceeds 0.5; lower integrator.dt "
                       "(or use integrator.method = \"verlet\")",
                       drift, e.time));
    const double dmax = max_overlap(model, from, overlaps);
    if (!(dmax < 0.5 * model.r_c))
      fail(fmt::format("overlap {:.3g} reached r_c/2 at t = {:.6g}: the impact is too strong for physics.a "
                       "(lower impulse.velocity or raise physics.a)",
                       dmax, e.time));
    check_stability_limit(e.time, from);
    if (column_kind(model.dimension).moves_sideways) {
      stats.sideways_ke_max = std::max(stats.sideways_ke_max, e.sideways_kinetic);
      if (stats.symmetry_broken_time < 0 && e.sideways_kinetic > 1e-3 * injected) stats.symmetry_broken_time = e.time;
    }
  }

  // The stiffest contact of the *current* state (the pulse compresses contacts beyond the estimate
  // choose_time_step() made at the start) must keep dt inside the method's stability limit.
  void check_stability_limit(double t, int from) {
    const double L = stability_limit_omega_dt(scene.integrator.method);
    if (!std::isfinite(L)) return;  // adaptive
    const StiffnessBound b = stiffness_bound(model, overlaps, from);
    const double limit = L / b.omega_max;
    if (dt_choice.dt >= limit)
      fail(fmt::format("integrator.dt = {:g} is beyond the stability limit {:.4g}/ω_max = {:.4g} of the stiffest contact "
                       "at t = {:.6g} (row {} from the bottom, overlap {:.3g}, stiffness {:.4g}): the pulse compressed it "
                       "beyond the start-up estimate; lower integrator.dt (or use \"auto\")",
                       dt_choice.dt, L, limit, t, b.row_at_k_max, b.overlap_at_k_max, b.k_max));
  }

  // Rough time for the front to reach a depth, from the analytic c0(z).
  double travel_time_estimate(double depth) const {
    double t = 0.0, z_prev = 0.0;
    for (double z : log_spaced_depths(1.0, std::max(2.0, depth), 32)) {
      t += (z - z_prev) / c0(z);
      z_prev = z;
    }
    return t;
  }

  bool done() const {
    return tracker->deepest() >= scene.run.until_depth || state.time >= scene.run.max_time;
  }

  // Passes longer than the tracker's interval (2 steps at the auto dt): Stepper::step_many records
  // the velocities of the grains near the front at each sample step of a chunk of up to kRecordedSteps
  // steps, and the tracker samples those afterwards, in order. A sample that ends the run (the front at
  // run.until_depth, or a failure) rewinds the state to a rewind point and steps from there to that
  // sample, so the run ends at the same step, in the same state, as one sampled between passes.
  static constexpr std::int64_t kRecordedSteps = 128;
  StepRecording recording;
  // Rows below rest_below are exactly at rest at step rest_below_step (−1: not known yet): a scan for
  // the first row in motion starts from it less the steps since, as motion spreads a row a step.
  int rest_below = -1;
  std::int64_t rest_below_step = 0;
  // The last rewind point: a copy of the chain's state, taken when the grain-steps since the last one
  // pass both 64 per grain (the copy then costs ~2 % of the stepping) and 1/32 of the run so far up to
  // 1e9 (a rewind, once per run, re-steps at most that: a few seconds).
  struct RewindPoint {
    bool valid = false;
    std::int64_t step = 0;
    double time = 0.0;
    int active_from = 1;
    Stepper::Counters counters;
    std::int64_t grain_steps = 0;
    GrainArray u, v, a;
  } rewind;
  bool samples_recorded() const {
    return !sensors && model.dimension == 1 && scene.integrator.method == Method::Verlet &&
           sample_every < stepper->config().chain_pass_steps && tracker->grains_read_by_next(1, 0).has_value();
  }
  // Steps to the last sample step within kRecordedSteps (at least the next sample step).
  std::int64_t steps_to_recorded_end() const {
    const std::int64_t next = sample_every - state.step % sample_every;
    return next + sample_every * std::max<std::int64_t>(0, (kRecordedSteps - next) / sample_every);
  }
  void take_rewind_point_if_due() {
    const std::int64_t since = stats.grain_steps - rewind.grain_steps;
    const std::int64_t due = std::max<std::int64_t>(64LL * model.rows, std::min<std::int64_t>(1000000000LL, stats.grain_steps / 32));
    if (rewind.valid && since < due) return;
    rewind.valid = true;
    rewind.step = state.step, rewind.time = state.time, rewind.active_from = state.active_from;
    rewind.counters = stepper->counters();
    rewind.grain_steps = stats.grain_steps;
    rewind.u = state.uz, rewind.v = state.vz, rewind.a = state.az;  // same sizes: copies into place
  }
  // Back to the rewind point, then forward to step `to` without a recording.
  void rewind_to(std::int64_t to) {
    if (to == state.step) return;
    state.uz = rewind.u, state.vz = rewind.v, state.az = rewind.a;
    state.step = rewind.step, state.time = rewind.time, state.active_from = rewind.active_from;
    stepper->restore_counters(rewind.counters);
    stats.grain_steps = rewind.grain_steps + stepper->step_many(state, to - rewind.step);
  }

  // k steps with the tracker's samples recorded inside; returns the steps taken (fewer when a sample
  // ended the run). effective: free grains (for stats.grain_steps_effective).
  std::int64_t advance_recorded(std::int64_t k, std::int64_t effective) {
    // Grains the samples may read: no grain deeper than the first in motion now, plus k, moves by then.
    const int scan_from = rest_below < 0 ? 1 : rest_below - int(std::min<std::int64_t>(state.step - rest_below_step, model.rows));
    rest_below = first_row_in_motion(model, state, std::max({1, state.active_from, scan_from}));
    rest_below_step = state.step;
    const int samples = int((state.step + k) / sample_every - state.step / sample_every);
    const auto window = tracker->grains_read_by_next(samples, model.depth_of_row(rest_below) + int(k));
    recording.every = sample_every;
    recording.lo = window->first, recording.hi = window->second;
    take_rewind_point_if_due();
    const std::int64_t step0 = state.step;
    stats.grain_steps += stepper->step_many(state, k, &recording);
    stats.longest_pass = std::max(stats.longest_pass, stepper->last_pass_steps());
    for (std::size_t j = 0; j < recording.steps.size(); ++j) {
      const std::int64_t at = recording.steps[j];
      try {
        check_sample(tracker->sample_recorded(at, double(at) * dt_choice.dt, recording.active_from[j], recording.at(j),
                                              recording.lo, recording.hi));
      } catch (const NumericalFailure&) {
        rewind_to(at);
        stats.grain_steps_effective += effective * (at - step0);
        throw;
      }
      ++stats.recorded_samples;
      if (tracker->deepest() >= scene.run.until_depth) {
        rewind_to(at);
        return at - step0;
      }
    }
    return k;
  }
};

Simulation::Simulation(const Scene& scene) : impl_(std::make_unique<Impl>()) {
  auto t0 = WallClock::now();
  Impl& I = *impl_;
  I.scene = scene;
  {
    DefectiveColumn built = build_model(scene);
    I.model = std::move(built.model);
    I.defects = std::move(built.report);
  }
  // The scene's compaction check assumes pristine masses; heavy defects (or the extra load voids put on
  // their neighbours) can push the ground state itself past r_c/2, where the run-time overlap check —
  // which only looks at the active rows near the front — never sees it. Check the built column exactly.
  {
    const ColumnModel& m = I.model;
    std::size_t worst = 0;
    for (std::size_t c = 1; c < m.contact_count(); ++c)
      if (m.delta0[c] > m.delta0[worst]) worst = c;
    if (m.contact_count() > 0 && !(m.delta0[worst] < 0.5 * m.r_c))
      throw NumericalFailure(fmt::format(
          "the ground state's overlap {:.3g} at row {} from the bottom reaches r_c/2 (the column's own weight{} "
          "compresses it beyond the power law's range); raise physics.a or lower column.grains{}",
          m.delta0[worst], std::min(m.ca[worst], m.cb[worst]) / m.layer_size(),
          I.defects.mass_defects > 0 ? fmt::format(", with {} grains of mass {:g} m", I.defects.mass_defects, scene.defects.mass_ratio)
                                     : std::string(),
          I.defects.mass_defects > 0 ? ", defects.mass_ratio or defects.mass_fraction" : ""));
  }
  I.c0_mass = I.defects.mass_defects > 0 ? I.defects.mean_mass : scene.physics.mass;
  I.free_grains = I.model.free_grain_count();
  I.stats.ground_state_residual = ground_state_residual(I.model);
  I.dt_choice = choose_time_step(I.model, scene);
  if (I.dt_choice.dt >= I.dt_choice.stability_dt)
    throw NumericalFailure(fmt::format(
        "integrator.dt = {:g} is beyond the {} stability limit {:.4g}/ω_max = {:.4g} of the stiffest contact "
        "(ω_max = {:.4g}, from the {}); use a smaller dt or \"auto\"",
        I.dt_choice.dt, method_name(scene.integrator.method), stability_limit_omega_dt(scene.integrator.method),
        I.dt_choice.stability_dt, I.dt_choice.omega_max,
        I.dt_choice.k_impulse_max > I.dt_choice.k_static_max ? "impact-compressed surface contact (½ μ v² = a δ^n)"
                                                              : "stiffest static contact"));

  I.state = make_rest_state(I.model);
  // The impulse: the top grain (1D) or top row (2D) moves down at v_impact.
  const int W = I.model.layer_size(), top = I.model.rows - 1;
  int kicked = 0;
  for (int j = 0; j < W; ++j) {
    const std::size_t i = std::size_t(top) * W + j;
    if (!I.model.present[i]) continue;
    I.state.vz[i] = -scene.impulse.velocity;
    I.injected += 0.5 * I.model.mass[i] * scene.impulse.velocity * scene.impulse.velocity;
    ++kicked;
  }
  // Symmetry probe: tiny random sideways displacements (physics.md: the 2D lattice is marginally stable).
  if (scene.impulse.sideways_noise > 0 && column_kind(I.model.dimension).moves_sideways) {
    std::mt19937_64 rng(scene.defects.seed);
    std::uniform_real_distribution<double> u(-scene.impulse.sideways_noise, scene.impulse.sideways_noise);
    for (std::size_t i = 0; i < I.model.grain_count(); ++i)
      if (I.model.inv_mass[i] > 0) I.state.ux[i] = u(rng);
    if (!I.state.uy.empty())  // 3D: y after x, so a 2D column draws the same numbers as before
      for (std::size_t i = 0; i < I.model.grain_count(); ++i)
        if (I.model.inv_mass[i] > 0) I.state.uy[i] = u(rng);
  }
  StepConfig cfg{scene.integrator.method, I.dt_choice.dt, scene.run.active_region, 32};
  cfg.tolerance = scene.integrator.tolerance;
  cfg.velocity_scale = scene.impulse.velocity;
  cfg.omega_ref = I.dt_choice.omega_max;
  cfg.gear_zero_start = scene.integrator.gear_zero_start;
  cfg.threads = scene.run.threads;
  I.stepper = std::make_unique<Stepper>(I.model, cfg);
  I.stepper->prepare(I.state);
  I.tracker = std::make_unique<PulseTracker>(I.model, scene.analysis.track_window);

  const double c_max = c0_pristine(I.model.dimension, I.model.law, I.model.g, I.c0_mass, I.model.rows - 1);
  I.sample_every = scene.run.sample_every > 0 ? scene.run.sample_every
                                              : std::max(1, int(std::floor(0.2 / (c_max * I.dt_choice.dt))));
  const double t_est = std::min(scene.run.max_time, I.travel_time_estimate(scene.run.until_depth));
  I.t_expected = t_est;
  const double e_every = scene.run.energy_every > 0 ? scene.run.energy_every : t_est / 400.0;
  I.energy_every = std::max<std::int64_t>(1, std::llround(e_every / I.dt_choice.dt));

  if (!scene.analysis.spectra_depths.empty()) {
    // Sample often enough that the Nyquist frequency is ≥ 4 × 2ω0 of the deepest recorded grain
    // (in 1D ω0 = sqrt(k/m) equals c0 in grains per unit time).
    double zmax = *std::max_element(scene.analysis.spectra_depths.begin(), scene.analysis.spectra_depths.end());
    const double w0 = std::max(1e-12, c0_pristine(1, I.model.law, I.model.g, I.c0_mass, std::max(1.0, zmax)));
    const int every = std::max(1, int(std::floor(M_PI / (8.0 * w0 * I.dt_choice.dt))));
    I.velocities = std::make_unique<VelocityRecorder>(I.model, scene.analysis.spectra_depths, I.dt_choice.dt, every);
    I.velocities->sample(I.state);
  }
  if (!scene.analysis.ke_profile_times.empty()) {
    I.ke_profiles = std::make_unique<KineticProfileRecorder>(I.model, scene.analysis.ke_profile_times);
    I.ke_profiles->sample(I.state);
  }
  if (!scene.sensors.empty()) {
    I.sensors = std::make_unique<SensorRecorder>(I.model, scene.sensors, I.sample_every);
    I.sensors->sample(I.state);
  }
  I.e0 = measure_energy(I.model, I.state).total;
  I.sample_energy();
  I.check_sample(I.tracker->sample(I.state));
  I.stats.wall_build_s = seconds_since(t0);
}

Simulation::~Simulation() = default;

std::int64_t Simulation::advance(std::int64_t max_steps) {
  Impl& I = *impl_;
  if (I.status != RunStatus::Running) return 0;
  FlushDenormals ftz;
  AddElapsed timed(I.stats.wall_step_s);  // also when a numerical failure ends the run
  std::int64_t taken = 0;
  const std::int64_t effective = I.free_grains;
  while (taken < max_steps && !I.done()) {
    // The steps no observer looks at go in one multi-step pass (Stepper::step_many); the tracker's
    // samples are taken inside passes from what they record, where it can (advance_recorded).
    const bool each_step = I.step_observer || I.velocities || I.ke_profiles;
    const bool recorded = !each_step && I.samples_recorded();
    std::int64_t k = each_step ? 1 : std::min({max_steps - taken, I.energy_every - I.state.step % I.energy_every,
                                               steps_until_time(I.state, I.dt_choice.dt, I.scene.run.max_time),
                                               recorded ? I.steps_to_recorded_end()
                                                        : I.sample_every - I.state.step % I.sample_every});
    if (I.sensors) k = std::min(k, I.sensors->every() - I.state.step % I.sensors->every());
    if (recorded) {
      k = I.advance_recorded(k, effective);
    } else {
      I.stats.grain_steps += I.stepper->step_many(I.state, k);
      I.stats.longest_pass = std::max(I.stats.longest_pass, I.stepper->last_pass_steps());
    }
    taken += k;
    I.stats.grain_steps_effective += effective * k;
    if (I.step_observer) I.step_observer(I.state);
    if (!recorded && I.state.step % I.sample_every == 0) I.check_sample(I.tracker->sample(I.state));
    if (I.velocities) I.velocities->sample(I.state);
    if (I.ke_profiles) I.ke_profiles->sample(I.state);
    if (I.sensors) I.sensors->sample(I.state);
    if (I.state.step % I.energy_every == 0) I.sample_energy();
  }
  if (I.done()) {
    if (I.energies.empty() || I.energies.back().step != I.state.step) I.sample_energy();
    I.status = RunStatus::Completed;
  }
  return taken;
}

std::int64_t Simulation::advance_time(double dt_sim) {
  return advance(std::max<std::int64_t>(1, std::llround(dt_sim / impl_->dt_choice.dt)));
}

double Simulation::expected_duration() const { return impl_->t_expected; }
bool Simulation::finished() const { return impl_->status != RunStatus::Running; }
RunStatus Simulation::status() const { return impl_->status; }
void Simulation::mark_interrupted() {
  if (impl_->status == RunStatus::Running) impl_->status = RunStatus::Interrupted;
}
const Scene& Simulation::scene() const { return impl_->scene; }
const ColumnModel& Simulation::model() const { return impl_->model; }
const ColumnState& Simulation::state() const { return impl_->state; }
const TimeStepChoice& Simulation::time_step() const { return impl_->dt_choice; }
const std::vector<FrontSample>& Simulation::front_track() const { return impl_->tracker->track(); }
const std::vector<EnergySample>& Simulation::energies() const { return impl_->energies; }
double Simulation::injected_energy() const { return impl_->injected; }
double Simulation::front_depth() const {
  const auto& t = impl_->tracker->track();
  return t.empty() ? 0.0 : t.back().depth;
}
double Simulation::leading_edge_depth() const { return impl_->tracker->deepest_edge(); }
double Simulation::predicted_slope() const { return (1.0 - 1.0 / (impl_->scene.physics.n - 1.0)) / 2.0; }
double Simulation::c0_at_depth(double depth) const {
  return c0_pristine(impl_->model.dimension, impl_->model.law, impl_->model.g, impl_->c0_mass, depth);
}
const DefectReport& Simulation::defects() const { return impl_->defects; }
const std::vector<VelocityTrace>& Simulation::velocity_traces() const {
  static const std::vector<VelocityTrace> none;
  return impl_->velocities ? impl_->velocities->traces() : none;
}
const std::vector<KineticProfile>& Simulation::kinetic_profiles() const {
  static const std::vector<KineticProfile> none;
  return impl_->ke_profiles ? impl_->ke_profiles->profiles() : none;
}
const std::vector<SensorTrace>& Simulation::sensor_traces() const {
  static const std::vector<SensorTrace> none;
  return impl_->sensors ? impl_->sensors->traces() : none;
}
std::string Simulation::failure_reason() const { return impl_->failure; }
SimulationStats Simulation::stats() const {
  SimulationStats st = impl_->stats;
  st.force_evaluations = impl_->stepper->force_evaluations();
  if (const Dopri5Integrator* a = impl_->stepper->adaptive()) {
    st.substeps_accepted = a->counters().accepted;
    st.substeps_rejected = a->counters().rejected;
  }
  return st;
}
void Simulation::set_front_guards(bool on) { impl_->front_guards = on; }
void Simulation::set_step_observer(std::function<void(const ColumnState&)> observer) {
  impl_->step_observer = std::move(observer);
}

FrontReading Simulation::front_reading() const { return gp::front_reading(impl_->tracker->track(), impl_->scene.analysis.window); }

std::vector<SpeedPoint> Simulation::speed_profile() const {
  const double deepest = impl_->tracker->deepest();
  const double w = impl_->scene.analysis.window;
  std::vector<SpeedPoint> out;
  auto T = gp::arrival_times(impl_->tracker->track(), int(deepest));
  const double z_hi = deepest / (1.0 + w) - 4.0;
  for (double z : log_spaced_depths(10.0, z_hi, 16)) {
    double c = local_speed(impl_->tracker->track(), z, w);
    if (!std::isfinite(c)) continue;
    int zi = int(std::lround(z));
    out.push_back({z, c, c0_at_depth(z), zi < int(T.size()) ? T[zi] : std::numeric_limits<double>::quiet_NaN()});
  }
  return out;
}

SpeedPoint Simulation::speed_at(double depth) const {
  auto T = arrival_times();
  const double c = local_speed(impl_->tracker->track(), depth, impl_->scene.analysis.window);
  const int zi = int(std::lround(depth));
  return {depth, c, c0_at_depth(depth), zi < int(T.size()) ? T[zi] : std::numeric_limits<double>::quiet_NaN()};
}

std::vector<double> Simulation::arrival_times() const {
  return gp::arrival_times(impl_->tracker->track(), int(impl_->tracker->deepest()));
}

PowerLawFit Simulation::fit() const {
  const auto& a = impl_->scene.analysis;
  const double deepest = impl_->tracker->deepest();
  const double hi = std::min(a.fit_to, deepest / (1.0 + a.window) - 4.0);
  std::vector<double> z = log_spaced_depths(a.fit_from, hi, 16), c;
  for (double zz : z) c.push_back(local_speed(impl_->tracker->track(), zz, a.window));
  return fit_power_law(z, c);
}

Checkpoint Simulation::checkpoint() const {
  const Impl& I = *impl_;
  Checkpoint c;
  c.state = I.state;
  c.front_track = I.tracker->track();
  c.front_row = I.tracker->front_row();
  c.deepest = I.tracker->deepest();
  c.edge_noise = I.tracker->noise_floor();
  c.energies = I.energies;
  c.stats = I.stats;
  if (I.velocities) c.velocity_traces = I.velocities->traces();
  if (I.ke_profiles) c.kinetic_profiles = I.ke_profiles->profiles();
  c.model_hash = model_hash(I.model, I.dt_choice.dt);
  c.state_hash = state_hash(c.state);
  c.observer_hash = observer_hash(c);
  return c;
}

void Simulation::restore(const Checkpoint& c) {
  Impl& I = *impl_;
  check_checkpoint_fits(c, I.model, I.dt_choice.dt, I.scene.integrator.method);
  // A checkpoint holds no sensor samples yet: resuming would drop the traces' start without a word.
  if (I.sensors)
    throw std::runtime_error("this scene's [[sensor]]s are not stored in checkpoints yet: run it again from the start");
  // The recorders check that the checkpoint holds their samples so far: a checkpoint without them
  // (an older grainpulse) would silently lose the spectra's or profiles' start.
  if (I.velocities) I.velocities->restore(c.velocity_traces);
  if (I.ke_profiles) I.ke_profiles->restore(c.kinetic_profiles, c.state);
  I.state = c.state;
  I.rest_below = -1;
  I.rewind.valid = false;
  I.tracker->restore(c.front_track, c.front_row, c.deepest, c.edge_noise);
  I.energies = c.energies;
  // Costs keep accumulating across the interruption; the build cost is this process's.
  const double build = I.stats.wall_build_s;
  I.stats = c.stats;
  I.stats.wall_build_s = build;
  I.status = RunStatus::Running;  // advance() completes it, exactly as an uninterrupted run would
}

ColumnSnapshot Simulation::snapshot(bool with_forces) const {
  ColumnSnapshot s = make_snapshot(impl_->model, impl_->state, with_forces);
  const FrontReading r = front_reading();
  s.front_depth = front_depth();
  s.speed_depth = r.speed_depth;
  s.c = r.c;
  s.c0 = r.speed_depth > 0 ? c0_at_depth(r.speed_depth) : 0.0;
  s.pristine_mass = impl_->scene.physics.mass;
  return s;
}

}  // namespace gp
