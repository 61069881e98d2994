#include "study/precision.hpp"

#include <algorithm>
#include <cmath>
#include <ctime>
#include <memory>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "run/wall_clock.hpp"
#include "run/simulation.hpp"
#include "run/time_step.hpp"
#include "sinks/atomic_file.hpp"
#include "stepper/mode_analysis.hpp"
#include "study/loglog_plot.hpp"
#include "study/peak_probe.hpp"

namespace gp {

namespace {

double thread_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}

// Least-squares slope of log y against log x over the points that pass keep().
double loglog_slope(const std::vector<double>& x, const std::vector<double>& y, const std::function<bool(double)>& keep,
                    int* used = nullptr) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  int n = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (!(x[i] > 0) || !std::isfinite(y[i]) || !(y[i] > 0) || !keep(y[i])) continue;
    const double lx = std::log(x[i]), ly = std::log(y[i]);
    sx += lx, sy += ly, sxx += lx * lx, sxy += lx * ly;
    ++n;
  }
  if (used) *used = n;
  if (n < 2) return NAN;
  const double d = n * sxx - sx * sx;
  return d > 0 ? (n * sxy - sx * sy) / d : NAN;
}

// y at x0 on the log–log polyline through (x, y) (x in any order); NaN outside the sampled range.
double loglog_interpolate(std::vector<std::pair<double, double>> xy, double x0) {
  xy.erase(std::remove_if(xy.begin(), xy.end(), [](auto& p) { return !(p.first > 0) || !(p.second > 0) || !std::isfinite(p.second); }),
           xy.end());
  std::sort(xy.begin(), xy.end());
  for (std::size_t i = 0; i + 1 < xy.size(); ++i) {
    const auto [xa, ya] = xy[i];
    const auto [xb, yb] = xy[i + 1];
    if (x0 >= xa && x0 <= xb) {
      const double f = (std::log(x0) - std::log(xa)) / (std::log(xb) - std::log(xa));
      return std::exp(std::log(ya) + f * (std::log(yb) - std::log(ya)));
    }
  }
  return NAN;
}

// Slope of (E(t) − E(0)) / E_inj against t: the secular drift (≈ 0 for symplectic methods).
double energy_drift_rate(const Simulation& sim) {
  const auto& E = sim.energies();
  if (E.size() < 3 || !(sim.injected_energy() > 0)) return NAN;
  const double e0 = E.front().total, inj = sim.injected_energy();
  double st = 0, se = 0, stt = 0, ste = 0;
  for (const auto& e : E) {
    const double d = (e.total - e0) / inj;
    st += e.time, se += d, stt += e.time * e.time, ste += e.time * d;
  }
  const double n = double(E.size()), den = n * stt - st * st;
  return den > 0 ? (n * ste - st * se) / den : NAN;
}

PrecisionPoint run_point(const Scene& base, Method method, double dt, double tol, double grid, const std::vector<double>& depths,
                         double omega_max) {
  PrecisionPoint p;
  p.method = method;
  Scene s = base;
  s.integrator.method = method;
  s.integrator.dt = dt;
  if (method == Method::DormandPrince) {
    s.integrator.tolerance = tol;
    p.tolerance = tol;
  }
  const std::int64_t every = method == Method::DormandPrince ? 1 : std::llround(grid / dt);
  p.dt = dt;
  p.omega_dt = omega_max * dt;
  std::unique_ptr<Simulation> sim;
  try {
    sim = std::make_unique<Simulation>(s);
  } catch (const NumericalFailure& e) {
    p.status = "refused";
    p.failure = e.what();
    return p;
  }
  std::vector<PeakProbe> probes;
  for (double z : depths) probes.emplace_back(sim->model(), z, every, grid);
  sim->set_step_observer([&](const ColumnState& st) {
    for (auto& pr : probes) pr.observe(st);
  });
  const auto w0 = WallClock::now();
  const double c0 = thread_cpu_seconds();
  try {
    while (!sim->finished()) sim->advance(1 << 20);
    p.status = "completed";
  } catch (const NumericalFailure& e) {
    p.status = "failed";
    p.failure = e.what();
  }
  p.cpu_s = thread_cpu_seconds() - c0;
  p.wall_s = seconds_since(w0);
  const SimulationStats st = sim->stats();
  p.force_evaluations = st.force_evaluations;
  p.steps = sim->state().step;
  p.substeps = st.substeps_accepted;
  if (method == Method::DormandPrince && st.substeps_accepted > 0) {
    p.dt = sim->state().time / double(st.substeps_accepted);  // mean accepted substep
    p.omega_dt = omega_max * p.dt;
  }
  for (const auto& pr : probes) p.peak_times.push_back(pr.peak_time());
  const auto T = sim->arrival_times();
  for (double z : depths) {
    const std::size_t zi = std::size_t(std::lround(z));
    p.tracker_arrivals.push_back(zi < T.size() ? T[zi] : NAN);
  }
  p.energy_err = st.energy_drift_max;
  p.energy_err_final = st.energy_drift_final;
  p.energy_drift_rate = energy_drift_rate(*sim);
  if (p.status != "completed") p.energy_err = p.energy_err_final = NAN;
  return p;
}

double max_rel_diff(const std::vector<double>& a, const std::vector<double>& ref, double* abs_out = nullptr) {
  double worst = 0, worst_abs = 0;
  for (std::size_t i = 0; i < a.size() && i < ref.size(); ++i) {
    if (!std::isfinite(a[i]) || !std::isfinite(ref[i])) return NAN;
    worst = std::max(worst, std::fabs(a[i] - ref[i]) / ref[i]);
    worst_abs = std::max(worst_abs, std::fabs(a[i] - ref[i]));
  }
  if (abs_out) *abs_out = worst_abs;
  return worst;
}

std::string describe(const PrecisionPoint& p) {
  if (p.method == Method::DormandPrince)
    return fmt::format("dopri5 tol {:.0e}: mean substep {:.3g}", p.tolerance, p.dt);
  return fmt::format("{} dt {:.4g} (ω dt = {:.4g})", method_name(p.method), p.dt, p.omega_dt);
}

}  // namespace

PrecisionResult run_precision_study(const PrecisionOptions& opt, const std::function<void(const std::string&)>& log) {
  auto say = [&](const std::string& m) {
    if (log) log(m);
  };
  PrecisionResult r;
  std::vector<std::string> overrides = opt.overrides;
  if (opt.until_depth > 0) overrides.push_back(fmt::format("run.until_depth={:.17g}", opt.until_depth));  // validated with the rest
  Scene scene = load_scene(opt.scene_path, overrides);
  // Probe depths and run length.
  std::vector<double> depths = opt.depths;
  const double deepest_allowed = std::min(scene.run.until_depth, double(scene.column.grains - 2));
  if (depths.empty()) {
    const double limit = opt.until_depth > 0 ? opt.until_depth / 1.2 : deepest_allowed / 1.2;
    for (double z : {100.0, 300.0, 1000.0, 3000.0})
      if (z <= limit) depths.push_back(z);
    if (depths.empty()) depths = {std::round(limit / 2.5), std::round(limit)};
  }
  std::sort(depths.begin(), depths.end());
  if (depths.front() < 2) throw std::invalid_argument("precision: probe depths must be ≥ 2");
  double until = opt.until_depth > 0 ? opt.until_depth : std::min(deepest_allowed, 1.25 * depths.back());
  if (until > scene.column.grains - 2)
    throw std::invalid_argument(fmt::format("precision: --until-depth {} is deeper than the column ({} grains)", until,
                                            scene.column.grains));
  if (depths.back() > until / 1.1)
    throw std::invalid_argument(fmt::format(
        "precision: probe depth {} needs the run to go ~10 % deeper (until depth {}); raise --until-depth", depths.back(), until));
  scene.run.until_depth = until;
  scene.run.until_depth_auto = false;
  scene.run.max_time = 1e9;
  scene.analysis.fit_to = std::max(scene.analysis.fit_from * 2, std::min(scene.analysis.fit_to, until / 1.2));
  r.scene = scene;
  r.depths = depths;
  r.arrival_measure =
      "arrival time at depth z = time of the first speed maximum (≥ half the largest) of the grain (2D: row-mean velocity) "
      "at z, located by the cubic root of its acceleration on the common sampling grid";

  // ω_max of the scene sets the sweep: ω_max dt = 2^-1 … 2^-levels. Asked of a Simulation (the single code
  // path), so the study sees whatever column the scene builds.
  auto auto_choice = [&](Method m) {
    Scene sa = scene;
    sa.integrator.method = m;
    sa.integrator.dt.reset();
    return Simulation(sa).time_step();
  };
  r.omega_max = auto_choice(Method::Verlet).omega_max;
  const int levels = std::max(2, opt.levels);
  r.grid = kAdaptiveSamplingOmegaDt / r.omega_max;  // = dopri5's auto sampling interval

  // Reference first: Yoshida4 at 4× below the sweep's smallest dt, and a check at 2× below.
  const double dt_min = r.grid * std::ldexp(1.0, -(levels - 1));
  say(fmt::format("reference: yoshida4 at dt = {:.4g} (ω dt = {:.4g}), check at {:.4g}", dt_min / 4, r.omega_max * dt_min / 4,
                  dt_min / 2));
  r.reference = run_point(scene, Method::Yoshida4, dt_min / 4, 0, r.grid, depths, r.omega_max);
  r.reference_check = run_point(scene, Method::Yoshida4, dt_min / 2, 0, r.grid, depths, r.omega_max);
  if (r.reference.status != "completed")
    throw NumericalFailure("precision: the reference run failed: " + r.reference.failure);
  r.reference_error = max_rel_diff(r.reference_check.peak_times, r.reference.peak_times) / 15.0;
  r.reference.arrival_err = r.reference_error;
  say(fmt::format("  reference arrival times estimated good to {:.2g} (relative); took {:.1f} s", r.reference_error,
                  r.reference.wall_s));

  std::vector<Method> methods = opt.methods;
  if (methods.empty()) methods = {Method::Verlet, Method::Gear3, Method::Yoshida4, Method::DormandPrince};
  std::vector<double> tols = opt.tolerances;
  if (tols.empty()) tols = {1e-6, 1e-7, 1e-8, 1e-9, 1e-10, 1e-11};

  for (Method m : methods) {
    MethodSweep sw;
    sw.method = m;
    if (m == Method::DormandPrince) {
      for (double tol : tols) sw.points.push_back(run_point(scene, m, r.grid, tol, r.grid, depths, r.omega_max)), say(describe(sw.points.back()));
    } else {
      for (int k = 0; k < levels; ++k) {
        sw.points.push_back(run_point(scene, m, r.grid * std::ldexp(1.0, -k), 0, r.grid, depths, r.omega_max));
        say(describe(sw.points.back()));
      }
    }
    std::vector<double> dts, ea, ee;
    for (auto& p : sw.points) {
      p.arrival_err = max_rel_diff(p.peak_times, r.reference.peak_times, &p.arrival_err_abs);
      p.tracker_arrival_err = max_rel_diff(p.tracker_arrivals, r.reference.tracker_arrivals);
      if (p.status != "completed") p.arrival_err = p.arrival_err_abs = NAN;
      dts.push_back(p.dt), ea.push_back(p.arrival_err), ee.push_back(p.energy_err);
      say(fmt::format("    {}: arrival error {:.3g}, energy error {:.3g}, {:.2f} s", p.status, p.arrival_err, p.energy_err,
                      p.wall_s));
    }
    // dopri5 points whose substeps all hit the sampling interval say nothing about the order: drop them.
    if (m == Method::DormandPrince)
      for (std::size_t i = 0; i < dts.size(); ++i)
        if (dts[i] > 0.98 * r.grid) ea[i] = ee[i] = NAN;
    const double floor = 30.0 * std::max(r.reference_error, 1e-15);
    sw.observed_order = loglog_slope(dts, ea, [&](double e) { return e > floor && e < 1e-2; }, &sw.order_levels);
    sw.observed_order_energy = loglog_slope(dts, ee, [&](double e) { return e > 1e-13 && e < 1e-1; }, &sw.order_levels_energy);
    sw.order_band_lo = floor;
    // The scene's own auto dt (or tolerance) for this method, and the errors there.
    std::vector<std::pair<double, double>> xa, xe;
    if (m == Method::DormandPrince) {
      sw.auto_dt = NAN;
      for (auto& p : sw.points) xa.push_back({p.tolerance, p.arrival_err}), xe.push_back({p.tolerance, p.energy_err});
      sw.auto_arrival_err = loglog_interpolate(xa, scene.integrator.tolerance);
      sw.auto_energy_err = loglog_interpolate(xe, scene.integrator.tolerance);
      // Looser than the sweep: if the loosest point was already capped by the sampling interval, so is the scene's.
      const auto loosest = std::max_element(sw.points.begin(), sw.points.end(),
                                            [](auto& a, auto& b) { return a.tolerance < b.tolerance; });
      if (!std::isfinite(sw.auto_arrival_err) && loosest != sw.points.end() && scene.integrator.tolerance >= loosest->tolerance &&
          loosest->dt > 0.98 * r.grid) {
        sw.auto_arrival_err = loosest->arrival_err;
        sw.auto_energy_err = loosest->energy_err;
      }
    } else {
      sw.auto_dt = auto_choice(m).dt;
      for (auto& p : sw.points) xa.push_back({p.dt, p.arrival_err}), xe.push_back({p.dt, p.energy_err});
      sw.auto_arrival_err = loglog_interpolate(xa, sw.auto_dt);
      sw.auto_energy_err = loglog_interpolate(xe, sw.auto_dt);
    }
    r.sweeps.push_back(std::move(sw));
  }
  return r;
}

namespace {

nlohmann::json num(double x) { return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr); }

nlohmann::json point_json(const PrecisionPoint& p) {
  nlohmann::json j;
  j["method"] = method_name(p.method);
  j["dt"] = num(p.dt);
  j["omega_dt"] = num(p.omega_dt);
  if (p.method == Method::DormandPrince) j["tolerance"] = p.tolerance;
  j["status"] = p.status;
  if (!p.failure.empty()) j["failure"] = p.failure;
  nlohmann::json t = nlohmann::json::array();
  for (double x : p.peak_times) t.push_back(num(x));
  j["peak_times"] = t;
  j["wall_s"] = p.wall_s;
  j["cpu_s"] = p.cpu_s;
  j["force_evaluations"] = p.force_evaluations;
  return j;
}

const std::array<int, 3> kColour[] = {{0, 90, 200}, {220, 50, 30}, {0, 150, 60}, {150, 60, 170}, {90, 90, 90}};

}  // namespace

void write_precision_outputs(const PrecisionResult& r, const std::filesystem::path& dir) {
  ensure_writable_dir(dir);
  // CSV: one row per run.
  std::string csv =
      "method,dt,omega_dt,tolerance,status,arrival_err_rel,arrival_err_abs,tracker_arrival_err_rel,energy_err_max,"
      "energy_err_final,energy_drift_rate,wall_s,cpu_s,force_evaluations,steps,substeps";
  for (double z : r.depths) csv += fmt::format(",t_peak_z{:g}", z);
  csv += "\n";
  auto row = [&](const PrecisionPoint& p, const char* label) {
    auto f = [](double x) { return std::isfinite(x) ? fmt::format("{:.10g}", x) : std::string(); };
    csv += fmt::format("{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}", label, f(p.dt), f(p.omega_dt),
                       p.method == Method::DormandPrince ? f(p.tolerance) : "", p.status, f(p.arrival_err),
                       f(p.arrival_err_abs), f(p.tracker_arrival_err), f(p.energy_err), f(p.energy_err_final),
                       f(p.energy_drift_rate), f(p.wall_s), f(p.cpu_s), p.force_evaluations, p.steps, p.substeps);
    for (double t : p.peak_times) csv += fmt::format(",{:.15g}", t);
    csv += "\n";
  };
  row(r.reference, "reference(yoshida4)");
  row(r.reference_check, "reference_check(yoshida4)");
  for (const auto& sw : r.sweeps)
    for (const auto& p : sw.points) row(p, method_name(sw.method));
  write_file_atomically(dir / "precision.csv", csv);

  nlohmann::json j;
  j["scene"] = r.scene.source_name;
  j["dimension"] = r.scene.column.dimension;
  j["grains"] = r.scene.column.grains;
  j["n"] = r.scene.physics.n;
  j["a"] = r.scene.physics.a;
  j["v_impact"] = r.scene.impulse.velocity;
  j["until_depth"] = r.scene.run.until_depth;
  j["probe_depths"] = r.depths;
  j["omega_max"] = r.omega_max;
  j["sampling_interval"] = r.grid;
  j["arrival_measure"] = r.arrival_measure;
  j["arrival_error"] = "max over probe depths of |t(z) - t_ref(z)| / t_ref(z)";
  j["energy_error"] = "max over the run of |E(t) - E(0)| / E_injected";
  j["reference"] = point_json(r.reference);
  j["reference"]["description"] = fmt::format(
      "yoshida4 at dt = {:.4g} (omega_max dt = {:.4g}), 4x below the sweep's smallest dt; its arrival-time error, "
      "estimated from a rerun at 2 dt as |difference|/15, is {:.2g}",
      r.reference.dt, r.reference.omega_dt, r.reference_error);
  j["reference"]["estimated_error"] = num(r.reference_error);
  j["reference"]["check"] = point_json(r.reference_check);
  nlohmann::json ms;
  for (const auto& sw : r.sweeps) {
    nlohmann::json m;
    auto col = [&](auto get) {
      nlohmann::json a = nlohmann::json::array();
      for (const auto& p : sw.points) a.push_back(get(p));
      return a;
    };
    m["dt"] = col([](const PrecisionPoint& p) { return num(p.dt); });
    m["omega_dt"] = col([](const PrecisionPoint& p) { return num(p.omega_dt); });
    if (sw.method == Method::DormandPrince) {
      m["tolerance"] = col([](const PrecisionPoint& p) { return nlohmann::json(p.tolerance); });
      m["dt_meaning"] = "mean accepted substep";
    }
    m["arrival_error"] = col([](const PrecisionPoint& p) { return num(p.arrival_err); });
    m["arrival_error_abs"] = col([](const PrecisionPoint& p) { return num(p.arrival_err_abs); });
    m["tracker_arrival_error"] = col([](const PrecisionPoint& p) { return num(p.tracker_arrival_err); });
    m["energy_error"] = col([](const PrecisionPoint& p) { return num(p.energy_err); });
    m["energy_error_final"] = col([](const PrecisionPoint& p) { return num(p.energy_err_final); });
    m["energy_drift_rate"] = col([](const PrecisionPoint& p) { return num(p.energy_drift_rate); });
    m["wall_s"] = col([](const PrecisionPoint& p) { return nlohmann::json(p.wall_s); });
    m["cpu_s"] = col([](const PrecisionPoint& p) { return nlohmann::json(p.cpu_s); });
    m["force_evaluations"] = col([](const PrecisionPoint& p) { return nlohmann::json(p.force_evaluations); });
    m["status"] = col([](const PrecisionPoint& p) { return nlohmann::json(p.status); });
    m["observed_order"] = num(sw.observed_order);
    m["observed_order_energy"] = num(sw.observed_order_energy);
    m["order_levels"] = {{"arrival", sw.order_levels}, {"energy", sw.order_levels_energy},
                         {"band_arrival", {num(sw.order_band_lo), 1e-2}}, {"band_energy", {sw.order_band_lo_energy, 1e-1}}};
    m["formal_order"] = formal_order(sw.method);
    m["auto"] = {{"dt", num(sw.auto_dt)},
                 {"tolerance", r.scene.integrator.tolerance},
                 {"arrival_error", num(sw.auto_arrival_err)},
                 {"energy_error", num(sw.auto_energy_err)}};
    ms[method_name(sw.method)] = m;
  }
  j["methods"] = ms;
  write_file_atomically(dir / "precision.json", j.dump(2) + "\n");

  // Work–precision diagram.
  PlotPanel arr{"arrival-time error vs cost", "CPU time of the run (s)", "relative arrival-time error", {},
                LegendCorner::LowerLeft};
  PlotPanel en{"energy error vs cost", "CPU time of the run (s)", "|E(t)-E(0)| / E#dinjected#u (max)", {},
               LegendCorner::LowerLeft};
  PlotPanel ord{"arrival error vs dt (label: order)", "dt (dopri5: mean substep)", "relative arrival-time error", {},
                LegendCorner::None};
  int c = 0;
  for (const auto& sw : r.sweeps) {
    PlotSeries a{method_name(sw.method), kColour[c % 5], {}, {}, ""}, e = a, o = a;
    o.end_label = fmt::format("{} {:.2f}", method_name(sw.method), sw.observed_order);
    for (const auto& p : sw.points) {
      a.x.push_back(p.cpu_s), a.y.push_back(p.arrival_err);
      e.x.push_back(p.cpu_s), e.y.push_back(p.energy_err);
      o.x.push_back(p.dt), o.y.push_back(p.arrival_err);
    }
    arr.series.push_back(a), en.series.push_back(e), ord.series.push_back(o);
    ++c;
  }
  write_loglog_png(dir / "work_precision.png", {arr, en, ord}, 1800, 620);
}

std::string precision_report(const PrecisionResult& r) {
  std::string s;
  s += fmt::format("work–precision study of {} ({}D, {} grains, n = {}, a = {:g}, v_impact = {:g}), to depth {:g}\n",
                   r.scene.source_name, r.scene.column.dimension, r.scene.column.grains, r.scene.physics.n, r.scene.physics.a,
                   r.scene.impulse.velocity, r.scene.run.until_depth);
  std::string zs;
  for (double z : r.depths) zs += fmt::format("{}{:g}", zs.empty() ? "" : ", ", z);
  s += fmt::format("  arrival error: max over depths {} of |t − t_ref|/t_ref, t = {}\n", zs, r.arrival_measure);
  s += fmt::format("  reference: yoshida4 at dt = {:.4g} (ω_max dt = {:.4g}); its own error ≈ {:.2g} (rerun at 2 dt, /15)\n",
                   r.reference.dt, r.reference.omega_dt, r.reference_error);
  for (const auto& sw : r.sweeps) {
    s += fmt::format("  {}:\n", method_name(sw.method));
    s += fmt::format("    {:>11} {:>9} {:>11} {:>11} {:>12} {:>9} {:>9}\n", sw.method == Method::DormandPrince ? "tolerance" : "dt",
                     "ω dt", "arrival", "energy", "drift/time", "cpu s", "wall s");
    for (const auto& p : sw.points)
      s += fmt::format("    {:>11.4g} {:>9.4g} {:>11.3e} {:>11.3e} {:>12.3e} {:>9.3f} {:>9.3f}{}\n",
                       sw.method == Method::DormandPrince ? p.tolerance : p.dt, p.omega_dt, p.arrival_err, p.energy_err,
                       p.energy_drift_rate, p.cpu_s, p.wall_s, p.status == "completed" ? "" : "  " + p.status);
    // An order needs two levels whose errors lie in the band where they follow dt (above the
    // reference's own error, below saturation): say so instead of printing a bare nan.
    auto order = [&](double o, int levels, double lo, double hi) {
      if (std::isfinite(o)) return fmt::format("{:.2f}", o);
      return fmt::format("n/a ({} of {} levels with errors in {:.1e}–{:.0e}; two are needed: add --levels or lower the dt)", levels,
                         sw.points.size(), lo, hi);
    };
    s += fmt::format("    observed order: {} (arrival times), {} (energy); formal {}\n",
                     order(sw.observed_order, sw.order_levels, sw.order_band_lo, 1e-2),
                     order(sw.observed_order_energy, sw.order_levels_energy, sw.order_band_lo_energy, 1e-1), formal_order(sw.method));
    if (sw.method == Method::DormandPrince)
      s += fmt::format("    at the scene's tolerance {:g}: arrival error {:.2e}, energy error {:.2e}\n", r.scene.integrator.tolerance,
                       sw.auto_arrival_err, sw.auto_energy_err);
    else
      s += fmt::format("    at auto dt = {:.4g} (tolerance {:g}): {}\n", sw.auto_dt, r.scene.integrator.tolerance,
                       std::isfinite(sw.auto_arrival_err) || std::isfinite(sw.auto_energy_err)
                           ? fmt::format("arrival error {:.2e}, energy error {:.2e}", sw.auto_arrival_err, sw.auto_energy_err)
                           : "errors n/a (auto dt lies outside the dt the sweep ran, which they are interpolated over: add --levels)");
  }
  return s;
}

}  // namespace gp
