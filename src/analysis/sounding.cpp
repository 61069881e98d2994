#include "analysis/sounding.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "builder/defects.hpp"
#include "kinds/column_kind.hpp"
#include "run/simulation.hpp"
#include "run/wall_clock.hpp"

namespace gp {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The front must stay this many layers clear of the fixed bottom while the runs listen.
constexpr int kBottomMargin = 50;

RunCost run_to_end(Simulation& sim) {
  const auto t0 = WallClock::now();
  while (!sim.finished()) sim.advance(1 << 22);
  return {seconds_since(t0), sim.stats().grain_steps};
}

SoundingMethod invert(const echo::Pick& p, const Sounding& s) {
  SoundingMethod m;
  m.pick = p;
  m.depth_estimate = p.detected ? echo::depth_for_round_trip(s.one_way_measured, p.time) : kNaN;
  m.depth_estimate_c0 = p.detected ? echo::depth_for_round_trip(s.one_way_c0, p.time) : kNaN;
  return m;
}

// The pick restricted to [from, to): samples outside are not listened to.
echo::Pick pick_in(const std::vector<double>& t, const std::vector<double>& r, double from, double to, double floor_abs) {
  std::vector<double> tt, rr;
  for (std::size_t i = 0; i < t.size(); ++i)
    if (t[i] < to) tt.push_back(t[i]), rr.push_back(r[i]);
  return echo::first_lobe(tt, rr, from, floor_abs);
}

nlohmann::json num_or_null(double x) { return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr); }

nlohmann::json method_json(const SoundingMethod& m, double depth_true, double incident) {
  const auto& p = m.pick;
  nlohmann::json j;
  j["detected"] = p.detected;
  j["time"] = p.detected ? nlohmann::json(p.time) : nlohmann::json(nullptr);
  j["depth_estimate"] = num_or_null(m.depth_estimate);
  j["depth_estimate_c0"] = num_or_null(m.depth_estimate_c0);
  if (depth_true > 0) {
    j["depth_true"] = depth_true;
    j["depth_error_rel"] = num_or_null((m.depth_estimate - depth_true) / depth_true);
    j["depth_error_rel_c0"] = num_or_null((m.depth_estimate_c0 - depth_true) / depth_true);
  }
  j["amplitude_ratio"] = p.detected ? nlohmann::json(std::fabs(p.amplitude) / incident) : nlohmann::json(nullptr);
  j["sign"] = !p.detected ? nlohmann::json(nullptr) : nlohmann::json(p.polarity > 0 ? "heavier" : "lighter");
  j["noise"] = p.noise;
  j["threshold"] = p.threshold;
  j["peak_residual"] = p.peak_residual;
  j["listen_from"] = p.listen_from;
  return j;
}

}  // namespace

Sounding run_sounding(const Scene& scene, double max_time,
                      const std::function<void(const Simulation&, bool reference)>& finished) {
  Sounding out;
  const ColumnKind& kind = column_kind(scene.column.dimension);
  const ContactLaw law = scene.physics.law();
  const int H = scene.column.grains;
  const double p = (1.0 - 1.0 / (law.n - 1.0)) / 2.0;  // c0 ∝ z^p
  out.one_way_c0 = echo::travel_times(
      [&](double z) { return c0_of_kind(kind, law, scene.physics.g, scene.physics.mass, z); }, H - 1, p);

  // The listening time, and the column it needs.
  int deepest_top = 0;
  for (const auto& e : scene.inclusions) deepest_top = std::max(deepest_top, int(e.depth - e.radius));
  const double front_limit = out.one_way_c0[std::max(1, H - 1 - kBottomMargin)];
  if (scene.inclusions.empty()) {
    out.listen_until = kListenRoundTrips * 2.0 * out.one_way_c0[std::max(1, (H - 1) / 3)];
    out.listen_reason = fmt::format("{} round trips at c0 to a third of the column (depth {}): no inclusion to wait for",
                                    kListenRoundTrips, (H - 1) / 3);
  } else {
    out.listen_until = kListenRoundTrips * 2.0 * out.one_way_c0[deepest_top];
    out.listen_reason = fmt::format("{} round trips at c0 to the top of the deepest inclusion (depth {})", kListenRoundTrips,
                                    deepest_top);
    if (out.listen_until >= front_limit)
      throw SceneError(fmt::format(
          "{}: key 'column.grains': {} {}s is too short to hear the echo from depth {}: the pulse would reach the "
          "bottom (its reflection coming back) before t = {:.4g}; use column.grains ≥ {}",
          scene.source_name, H, kind.layer, deepest_top, out.listen_until,
          int(std::ceil(std::pow(kListenRoundTrips * 2.0, 1.0 / (1.0 - p)) * deepest_top)) + kBottomMargin + 2));
  }
  if (max_time > 0 && max_time < out.listen_until)
    out.listen_until = max_time, out.listen_reason = fmt::format("the stated limit --max-time {}", max_time);
  out.listen_until = std::min(out.listen_until, front_limit);

  // The runs: time-limited, the front never at the bottom; one sensor at the surface first, the scene's after.
  Scene with = scene;
  with.sensors.insert(with.sensors.begin(), SensorDef{});
  with.run.until_depth_auto = false;
  with.run.until_depth = H - 1;
  with.run.max_time = out.listen_until;
  {
    Simulation sim(with);
    sim.set_front_guards(false);  // it listens at the surface; the reference run's front is the one measured
    out.dt = sim.time_step().dt;
    out.with = run_to_end(sim);
    out.surface = sim.sensor_traces().front();
    if (sim.defects().relaxed) out.relaxation = sim.defects().relaxation.summary();
    for (std::size_t k = 0; k < scene.inclusions.size(); ++k) {
      const auto& site = sim.defects().inclusions[k];
      SoundedInclusion si;
      si.def = scene.inclusions[k];
      si.depth_top = site.depth_top, si.depth_bottom = site.depth_bottom, si.grains = int(site.grains.size());
      si.expected_time = 2.0 * out.one_way_c0[si.depth_top];
      out.inclusions.push_back(si);
    }
    if (finished) finished(sim, false);
  }
  Scene without = with;
  without.inclusions.clear();
  without.integrator.dt = out.dt;
  {
    Simulation sim(without);
    out.without = run_to_end(sim);
    out.surface_reference = sim.sensor_traces().front();
    out.one_way_measured = sim.arrival_times();
    if (finished) finished(sim, true);
  }
  out.scene = with, out.reference = without;
  const auto& t = out.surface.time;
  if (t != out.surface_reference.time)
    throw std::logic_error("sound: the reference's samples are not at the inclusion run's times");

  // The echoes.
  const auto& v = out.surface.velocity;
  const auto& v_ref = out.surface_reference.velocity;
  std::vector<double> diff(v.size()), resid(v.size());
  for (std::size_t i = 0; i < v.size(); ++i) diff[i] = v[i] - v_ref[i];
  const echo::Pick whole_raw = echo::in_raw(t, v, &out.trend);
  for (std::size_t i = 0; i < v.size(); ++i) resid[i] = v[i] - out.trend[i];
  const echo::Pick whole_diff = echo::in_difference(t, v, v_ref, 0.0);
  out.column_difference = invert(whole_diff, out);
  out.column_raw = invert(whole_raw, out);
  // Several inclusions: each listens between the midpoints of its predicted echo time and its neighbours'.
  std::vector<std::size_t> order(out.inclusions.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
  std::sort(order.begin(), order.end(), [&](auto a, auto b) { return out.inclusions[a].expected_time < out.inclusions[b].expected_time; });
  for (std::size_t j = 0; j < order.size(); ++j) {
    SoundedInclusion& si = out.inclusions[order[j]];
    const double from = j == 0 ? 0.0 : 0.5 * (out.inclusions[order[j - 1]].expected_time + si.expected_time);
    const double to = j + 1 == order.size() ? std::numeric_limits<double>::infinity()
                                            : 0.5 * (si.expected_time + out.inclusions[order[j + 1]].expected_time);
    si.difference = invert(j == 0 && order.size() == 1 ? whole_diff : pick_in(t, diff, from, to, whole_diff.threshold), out);
    si.raw = invert(order.size() == 1 ? whole_raw
                                      : pick_in(t, resid, std::max(from, whole_raw.listen_from), to, whole_raw.threshold),
                    out);
  }
  return out;
}

nlohmann::json sounding_json(const Sounding& s) {
  const double incident = s.scene.impulse.velocity;
  nlohmann::json j;
  j["listen_until"] = s.listen_until;
  j["listen_reason"] = s.listen_reason;
  j["dt"] = s.dt;
  j["samples"] = s.surface.time.size();
  j["sample_interval"] = s.surface.time.size() > 1 ? s.surface.time[1] - s.surface.time[0] : 0.0;
  j["incident_amplitude"] = incident;
  j["depth_convention"] =
      "depth_true is the depth of the inclusion's top grain/row (the face that echoes first); depth_centre its centre";
  j["threshold_basis"] = fmt::format(
      "σ = 1.4826 × median absolute deviation of the residual over the listening window; threshold = k σ with k the "
      "Gaussian level crossed with probability {} in the window's samples (floor: {} ε max|v|); the echo is the first "
      "lobe above it reaching {} of the largest |residual|; raw: residual = v − running median over t(1 ± {}), σ over "
      "the trailing window [{} t, {} t], listening from twice the shot's last ringing extremum (the first followed by {}× its time of monotone tail)",
      echo::kFalseAlarm, echo::kRoundOff, echo::kLobeFraction, echo::kTrendSpan, echo::kTrailFrom, echo::kTrailTo, echo::kRingingGap);
  j["column"] = {{"difference", method_json(s.column_difference, 0, incident)}, {"raw", method_json(s.column_raw, 0, incident)}};
  j["inclusions"] = nlohmann::json::array();
  for (const auto& si : s.inclusions) {
    nlohmann::json e;
    e["depth_centre"] = si.def.depth;
    e["depth_true"] = si.depth_top;
    e["depth_bottom"] = si.depth_bottom;
    e["radius"] = si.def.radius;
    e["grains"] = si.grains;
    e["mass_ratio"] = si.def.mass_ratio;
    e["void"] = si.def.is_void;
    e["expected_time_c0"] = si.expected_time;
    e["expected_sign"] = si.def.is_void || si.def.mass_ratio < 1 ? "lighter" : si.def.mass_ratio > 1 ? "heavier" : "same";
    e["difference"] = method_json(si.difference, si.depth_top, incident);
    e["raw"] = method_json(si.raw, si.depth_top, incident);
    j["inclusions"].push_back(e);
  }
  j["relaxation"] = s.relaxation;
  j["cost"] = {{"wall_s", s.with.wall_s + s.without.wall_s},
               {"grain_steps", s.with.grain_steps + s.without.grain_steps},
               {"with_inclusions", {{"wall_s", s.with.wall_s}, {"grain_steps", s.with.grain_steps}}},
               {"reference", {{"wall_s", s.without.wall_s}, {"grain_steps", s.without.grain_steps}}}};
  return j;
}

}  // namespace gp
