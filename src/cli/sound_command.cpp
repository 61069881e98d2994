#include "cli/sound_command.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include <fmt/format.h>

#include "analysis/sounding.hpp"
#include "figures/plot.hpp"
#include "run/simulation.hpp"
#include "sinks/atomic_file.hpp"
#include "sinks/h5md_writer.hpp"
#include "sinks/summary.hpp"

namespace gp {

namespace fs = std::filesystem;

namespace {

// At most ~2 points per pixel column: each bin keeps its smallest and largest value, in time order, so an
// echo a few samples wide stays in the picture.
void min_max_decimate(const std::vector<double>& t, const std::vector<double>& y, double from, double to,
                      std::vector<double>& xo, std::vector<double>& yo, int bins = 1500) {
  const double w = (to - from) / bins;
  for (std::size_t i = 0; i < t.size();) {
    if (t[i] < from || t[i] > to) {
      ++i;
      continue;
    }
    const int bin = int((t[i] - from) / w);
    std::size_t lo = i, hi = i;
    for (; i < t.size() && t[i] <= to && int((t[i] - from) / w) == bin; ++i) {
      if (y[i] < y[lo]) lo = i;
      if (y[i] > y[hi]) hi = i;
    }
    for (std::size_t k : {std::min(lo, hi), std::max(lo, hi)}) xo.push_back(t[k]), yo.push_back(y[k]);
  }
}

plot::Series vertical(double x, double y0, double y1, plot::Colour c, int style, std::string label = "") {
  plot::Series s;
  s.label = std::move(label);
  s.x = {x, x}, s.y = {y0, y1};
  s.colour = c, s.line_style = style, s.line_width = 1.5;
  return s;
}

void draw_sounding(const Sounding& s, const fs::path& png) {
  const auto& t = s.surface.time;
  const double t1 = s.listen_until;
  const double t0 = std::min(t1, std::max(s.column_raw.pick.listen_from, 0.02 * t1));
  plot::Figure fig;
  fig.width = 1200, fig.height = 1200;
  // (a) the surface signals.
  plot::Panel a;
  a.vy0 = 0.73, a.vy1 = 0.94, a.vx0 = 0.11, a.vx1 = 0.96, a.text_scale = 0.7;
  a.title = "surface velocity (mean v_z of the top " + std::string(s.scene.column.dimension == 1 ? "grain" : "row") + ")";
  a.ylabel = "v_z";
  plot::Series raw, ref;
  min_max_decimate(t, s.surface.velocity, t0, t1, raw.x, raw.y);
  min_max_decimate(t, s.surface_reference.velocity, t0, t1, ref.x, ref.y);
  raw.label = "with inclusions (raw)", raw.colour = plot::Black;
  ref.label = "reference (none)", ref.colour = plot::Grey, ref.line_style = 2;
  a.series = {ref, raw};
  a.room_top = 0.3;
  // (b) the residuals each method searched, with the thresholds and the echoes found.
  plot::Panel b;
  b.vy0 = 0.43, b.vy1 = 0.64, b.vx0 = 0.11, b.vx1 = 0.96, b.text_scale = 0.7;
  b.title = "residuals: difference v − v_ref (exact) and raw v − trend (no reference)";
  b.xlabel = "time", b.ylabel = "residual";
  plot::Series d, r;
  std::vector<double> diff(t.size()), resid(t.size());
  for (std::size_t i = 0; i < t.size(); ++i)
    diff[i] = s.surface.velocity[i] - s.surface_reference.velocity[i], resid[i] = s.surface.velocity[i] - s.trend[i];
  min_max_decimate(t, diff, t0, t1, d.x, d.y);
  min_max_decimate(t, resid, t0, t1, r.x, r.y);
  d.label = "difference", d.colour = plot::Orange;
  r.label = "raw − trend", r.colour = plot::SkyBlue, r.line_style = 1;
  b.series = {r, d};
  b.room_top = 0.3;
  double ymax = 0;
  for (double y : d.y) ymax = std::max(ymax, std::fabs(y));
  for (double y : r.y) ymax = std::max(ymax, std::fabs(y));
  ymax = std::max(ymax, 1e-300);
  std::vector<const SoundingMethod*> diffs, raws;
  for (const auto& si : s.inclusions) diffs.push_back(&si.difference), raws.push_back(&si.raw);
  if (s.inclusions.empty()) diffs.push_back(&s.column_difference), raws.push_back(&s.column_raw);
  for (const auto* m : diffs)
    if (m->pick.detected)
      a.series.push_back(vertical(m->pick.time, -1, 1, plot::Orange, 2)),
          b.series.push_back(vertical(m->pick.time, -ymax, ymax, plot::Orange, 2, "echo (difference)"));
  for (const auto* m : raws)
    if (m->pick.detected)
      a.series.push_back(vertical(m->pick.time, -1, 1, plot::Blue, 3)),
          b.series.push_back(vertical(m->pick.time, -ymax, ymax, plot::Blue, 3, "echo (raw)"));
  // The picture's y range is the signals', not the marks' (which span ±1).
  double amin = 1e300, amax = -1e300;
  for (double y : raw.y) amin = std::min(amin, y), amax = std::max(amax, y);
  for (double y : ref.y) amin = std::min(amin, y), amax = std::max(amax, y);
  const double pad = 0.1 * std::max(amax - amin, 1e-300);
  a.ymin = amin - pad, a.ymax = amax + pad + 0.3 * (amax - amin);
  b.ymin = -1.1 * ymax, b.ymax = 1.5 * ymax;
  a.xmin = b.xmin = t0, a.xmax = b.xmax = t1;
  // (c) the inversion: depth against round-trip time, with the measured c(z) and with c0(z).
  plot::Panel c;
  c.vy0 = 0.11, c.vy1 = 0.34, c.vx0 = 0.11, c.vx1 = 0.96, c.text_scale = 0.7;
  c.title = "depth from the round-trip time: 2 ∫ dz/c(z)";
  c.xlabel = "round-trip time", c.ylabel = std::string("depth (") + (s.scene.column.dimension == 1 ? "grains" : "rows") + ")";
  plot::Series meas, zero;
  for (std::size_t z = 1; z < s.one_way_measured.size(); ++z)
    if (std::isfinite(s.one_way_measured[z]) && 2 * s.one_way_measured[z] <= t1)
      meas.x.push_back(2 * s.one_way_measured[z]), meas.y.push_back(double(z));
  for (std::size_t z = 1; z < s.one_way_c0.size() && 2 * s.one_way_c0[z] <= t1; ++z)
    zero.x.push_back(2 * s.one_way_c0[z]), zero.y.push_back(double(z));
  meas.label = "c(z) measured on the reference", meas.colour = plot::Black;
  zero.label = "c0(z), closed form", zero.colour = plot::Purple, zero.line_style = 2;
  c.series = {meas, zero};
  for (const auto& si : s.inclusions) {
    plot::Series truth;
    truth.x = {0, t1}, truth.y = {double(si.depth_top), double(si.depth_top)};
    truth.colour = plot::Green, truth.line_style = 3, truth.line_width = 1.5;
    truth.label = si.def.mass_ratio > 1 && !si.def.is_void ? "true depth (top), heavy" : "true depth (top), light";
    c.series.push_back(truth);
    for (const auto& [m, col, name] : {std::tuple{&si.difference, plot::Orange, "difference"}, std::tuple{&si.raw, plot::Blue, "raw"}})
      if (m->pick.detected && std::isfinite(m->depth_estimate)) {
        plot::Series p;
        p.x = {m->pick.time}, p.y = {m->depth_estimate};
        p.style = plot::Style::Markers, p.colour = col, p.marker_scale = 1.2;
        p.label = fmt::format("{}: {:.1f} ({:+.2f} %, {})", name, m->depth_estimate,
                              100 * (m->depth_estimate - si.depth_top) / si.depth_top, m->pick.polarity > 0 ? "heavier" : "lighter");
        c.series.push_back(p);
      }
  }
  c.xmin = 0, c.xmax = t1, c.ymin = 0;
  c.room_top = 0.6;
  fig.panels = {a, b, c};
  fig.caption = fmt::format("grainpulse sound: {}D, {} {}s, kick {}\nlistening to t = {:.4g} ({})", s.scene.column.dimension,
                            s.scene.column.grains, s.scene.column.dimension == 1 ? "grain" : "row", s.scene.impulse.velocity,
                            s.listen_until, s.listen_reason);
  plot::save_png(fig, png);
}

std::string report(const Sounding& s) {
  std::string out;
  auto line = [&](const std::string& what, const SoundingMethod& m, double truth) {
    if (!m.pick.detected) {
      out += fmt::format("  {:<11} no echo (largest residual {:.3g} ≤ threshold {:.3g})\n", what, m.pick.peak_residual,
                         m.pick.threshold);
      return;
    }
    out += fmt::format("  {:<11} echo at t = {:.5g}: depth {:.1f} with c(z) measured, {:.1f} with c0(z){}; {}, amplitude "
                       "{:.3g} of the kick\n",
                       what, m.pick.time, m.depth_estimate, m.depth_estimate_c0,
                       truth > 0 ? fmt::format(" (true {:.0f}: {:+.2f} %)", truth, 100 * (m.depth_estimate - truth) / truth) : "",
                       m.pick.polarity > 0 ? "heavier" : "lighter", std::fabs(m.pick.amplitude) / s.scene.impulse.velocity);
  };
  if (s.inclusions.empty()) {
    out += "column without inclusions:\n";
    line("difference", s.column_difference, 0);
    line("raw", s.column_raw, 0);
  }
  for (std::size_t k = 0; k < s.inclusions.size(); ++k) {
    const auto& si = s.inclusions[k];
    out += fmt::format("inclusion[{}]: depth {:g} (top {}), radius {}, {}:\n", k + 1, si.def.depth, si.depth_top, si.def.radius,
                       si.def.is_void ? std::string("cavity") : fmt::format("mass ratio {:g}", si.def.mass_ratio));
    line("difference", si.difference, si.depth_top);
    line("raw", si.raw, si.depth_top);
  }
  out += fmt::format("cost: {:.3g} s wall, {:.4g} grain-steps (two runs to t = {:.4g}, dt = {:.4g})\n",
                     s.with.wall_s + s.without.wall_s, double(s.with.grain_steps + s.without.grain_steps), s.listen_until, s.dt);
  return out;
}

}  // namespace

CLI::App* add_sound_command(CLI::App& app, SoundOptions& o) {
  auto* c = app.add_subcommand("sound",
                               "sound a column for its [[inclusion]]s: kick the surface, listen for the echoes (with and "
                               "without a reference run), invert their times for depth; writes DIR/sounding.json, "
                               "DIR/sounding.png, DIR/run.h5, DIR/reference.h5");
  c->add_option("scene", o.scene_path, "scene TOML file (omit for the embedded default)");
  c->add_option("--set", o.overrides, "override a scene key, e.g. --set inclusion[1].depth=300 (repeatable)")->take_all();
  c->add_option("--out", o.out_dir, "output folder")->capture_default_str();
  c->add_option("--max-time", o.max_time, "stop listening at this simulation time (default: the deepest echo's return)");
  c->add_flag("--quiet", o.quiet, "print nothing on success");
  return c;
}

int sound_command(const SoundOptions& o) {
  const Scene scene = load_scene(o.scene_path, o.overrides);
  for (const auto& w : scene.warnings) std::fprintf(stderr, "grainpulse: warning: %s\n", w.c_str());
  const fs::path out(o.out_dir);
  fs::create_directories(out);
  const Sounding s = run_sounding(scene, o.max_time, [&](const Simulation& sim, bool reference) {
    H5mdWriter w(out / (reference ? "reference.h5" : "run.h5"));
    w.write_static(sim);
    w.close(sim, "completed", make_summary(sim, "completed", sim.stats().wall_build_s + sim.stats().wall_step_s).dump());
  });
  nlohmann::json j = sounding_json(s);
  j["scene"] = o.scene_path.empty() ? "<default scene>" : o.scene_path;
  write_file_atomically(out / "sounding.json", j.dump(2) + "\n");
  draw_sounding(s, out / "sounding.png");
  if (!o.quiet) {
    std::fputs(report(s).c_str(), stdout);
    std::printf("  wrote %s/sounding.json, sounding.png, run.h5, reference.h5\n", o.out_dir.c_str());
  }
  return 0;
}

}  // namespace gp
