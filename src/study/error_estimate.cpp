#include "study/error_estimate.hpp"

#include <cmath>

#include <fmt/format.h>

#include "run/wall_clock.hpp"
#include "run/simulation.hpp"
#include "stepper/mode_analysis.hpp"

namespace gp {

std::vector<double> error_estimate_depths(const Scene& scene) {
  std::vector<double> out;
  for (double z : {100.0, 300.0, 1000.0, 3000.0})
    if (z <= 0.95 * scene.run.until_depth && z < scene.column.grains - 2) out.push_back(z);
  return out;
}

ArrivalProbes::ArrivalProbes(const ColumnModel& m, const std::vector<double>& depths, std::int64_t every, double grid) {
  for (double z : depths) probes_.emplace_back(m, z, every, grid);
}
void ArrivalProbes::observe(const ColumnState& s) {
  for (auto& p : probes_) p.observe(s);
}
std::vector<double> ArrivalProbes::peak_times() const {
  std::vector<double> t;
  for (const auto& p : probes_) t.push_back(p.peak_time());
  return t;
}

namespace {
nlohmann::json num(double x) { return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr); }
}  // namespace

nlohmann::json step_doubling_estimate(const Simulation& main, const std::vector<double>& depths,
                                      const std::vector<double>& main_peaks, const std::function<bool()>& stop) {
  const auto t0 = WallClock::now();
  Scene s = main.scene();
  const double dt = main.time_step().dt;
  const Method method = s.integrator.method;
  const bool adaptive = method == Method::DormandPrince;
  s.integrator.dt = adaptive ? dt : dt / 2;
  if (adaptive) s.integrator.tolerance /= 32;
  Simulation half(s);
  ArrivalProbes probes(half.model(), depths, adaptive ? 1 : 2, dt);
  half.set_step_observer([&](const ColumnState& st) { probes.observe(st); });
  while (!half.finished()) {
    if (stop && stop()) return nullptr;
    half.advance(20000);
  }
  const auto peaks = probes.peak_times();
  const auto T_main = main.arrival_times(), T_half = half.arrival_times();
  // Error of the main run from the difference: order p, step ratio 2 (dopri5: error ∝ tolerance, ratio 32).
  const double ratio = adaptive ? 32.0 : std::ldexp(1.0, formal_order(method));
  nlohmann::json j;
  j["method"] = adaptive ? fmt::format("rerun at tolerance/32 = {:g} (same sampling interval)", s.integrator.tolerance)
                         : fmt::format("step doubling: rerun at dt/2 = {:g}", dt / 2);
  j["measure"] =
      "time of the first speed maximum (>= half the largest) of the grain/row at each depth, on the main run's step grid";
  j["richardson_factor"] = ratio / (ratio - 1);
  nlohmann::json rows = nlohmann::json::array();
  double worst = 0, worst_tracker = 0;
  bool all = true;
  for (std::size_t k = 0; k < depths.size(); ++k) {
    const double a = main_peaks[k], b = peaks[k], d = a - b;
    const std::size_t zi = std::size_t(std::lround(depths[k]));
    const double ta = zi < T_main.size() ? T_main[zi] : NAN, tb = zi < T_half.size() ? T_half[zi] : NAN;
    rows.push_back({{"depth", depths[k]},
                    {"t", num(a)},
                    {"t_half", num(b)},
                    {"difference", num(d)},
                    {"error", num(std::fabs(d) * ratio / (ratio - 1))},
                    {"relative", num(std::fabs(d) / b)},
                    {"tracker_t", num(ta)},
                    {"tracker_difference", num(ta - tb)}});
    if (std::isfinite(d)) worst = std::max(worst, std::fabs(d) / b);
    else all = false;
    if (std::isfinite(ta - tb)) worst_tracker = std::max(worst_tracker, std::fabs(ta - tb) / tb);
  }
  j["depths"] = rows;
  j["max_relative_error"] = all && !depths.empty() ? num(worst * ratio / (ratio - 1)) : nlohmann::json(nullptr);
  j["tracker_max_relative_difference"] = worst_tracker;
  j["rerun_status"] = status_name(half.status());
  j["rerun_wall_s"] = seconds_since(t0);
  return j;
}

}  // namespace gp
