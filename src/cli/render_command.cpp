#include "cli/render_command.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include <fmt/format.h>

#include "cli/run_command.hpp"
#include "model/column.hpp"
#include "observers/snapshot.hpp"
#include "sinks/h5md_writer.hpp"
#include "run/simulation.hpp"
#include "scene/scene.hpp"
#include "sinks/h5md_reader.hpp"

#ifdef GRAINPULSE_HAVE_RENDER
#include "frame_sinks.hpp"
#endif

namespace gp {

namespace {
// Linear interpolation in a table sorted by x (clamped at the ends).
double interpolate(const std::vector<double>& x, const std::vector<double>& y, double at) {
  if (x.empty()) return 0.0;
  auto it = std::lower_bound(x.begin(), x.end(), at);
  if (it == x.begin()) return y.front();
  if (it == x.end()) return y.back();
  std::size_t i = std::size_t(it - x.begin());
  double f = (at - x[i - 1]) / (x[i] - x[i - 1]);
  return y[i - 1] + f * (y[i] - y[i - 1]);
}
}  // namespace

int render_command(const RenderOptions& opt) {
#ifndef GRAINPULSE_HAVE_RENDER
  throw std::runtime_error("this build has no renderer");
#else
  for (const auto& o : opt.overrides)
    if (o.rfind("render.", 0) != 0)
      throw SceneError(fmt::format("--set {}: render re-draws stored snapshots; only render.* keys can change", o));
  RunFile run(opt.run_file);
  if (run.snapshot_count() == 0)
    throw RunFileError(fmt::format("{}: no snapshots stored; run the scene with --set render.snapshots=true",
                                   opt.run_file));
  std::vector<std::string> overrides = opt.overrides;
  // The stored scene names the original outputs; start from none and take what this command asks for.
  overrides.insert(overrides.begin(), {"render.movie=\"\"", "render.frames=\"\""});
  if (!opt.movie.empty()) overrides.push_back("render.movie=\"" + std::filesystem::absolute(opt.movie).string() + "\"");
  if (!opt.frames.empty()) overrides.push_back("render.frames=\"" + std::filesystem::absolute(opt.frames).string() + "\"");
  Scene scene = parse_scene(run.scene_text(), opt.run_file + ":/parameters@scene", overrides);
  if (scene.render.movie.empty() && scene.render.frames.empty())
    throw SceneError("render: nothing to write; give --movie FILE.mp4 and/or --frames DIR");

  Simulation sim(scene);  // rebuilds the same column (the builder is deterministic)
  const ColumnModel& m = sim.model();
  if (m.grain_count() != run.grains() || m.dimension != run.dimension())
    throw RunFileError(fmt::format("{}: stored snapshots do not match the column its scene builds", opt.run_file));
  std::vector<double> ft, fd;
  run.read_front(ft, fd);
  ColumnState st = make_rest_state(m);
  std::vector<double> pos, vel;
  auto stored_snapshot = [&](std::size_t k) {
    run.read_snapshot(k, st.time, st.step, pos, vel);
    unpack_components(m, pos, vel, st);
    ColumnSnapshot snap = make_snapshot(m, st);
    snap.pristine_mass = scene.physics.mass;
    snap.front_depth = interpolate(ft, fd, st.time);
    snap.c0 = sim.c0_at_depth(snap.front_depth);
    // Local speed from the stored track over the last ~2 % of the run time.
    const double dt_win = std::max(0.02 * (ft.empty() ? 1.0 : ft.back()), 1e-9);
    if (st.time > dt_win) snap.c = (snap.front_depth - interpolate(ft, fd, st.time - dt_win)) / dt_win;
    return snap;
  };
  // render.colour_range = "run": a first pass over the stored snapshots finds the run's largest values.
  render::RunScales run_max;
  if (scene.render.colour_range.kind == ColourRangeKind::Run) {
    const render::ViewOptions view = render::view_options(scene.render);
    for (std::size_t k = 0; k < run.snapshot_count() && !stop_requested(); ++k)
      run_max.include(render::measure_scales(stored_snapshot(k), view));
  }
  auto sinks = render::make_frame_sinks(
      scene.render, {.base_dir = std::filesystem::current_path(), .view = {}, .mp4 = {}, .png_threads = 0, .run = run_max});
  for (std::size_t k = 0; k < run.snapshot_count(); ++k) {
    if (stop_requested()) break;
    const ColumnSnapshot snap = stored_snapshot(k);
    for (auto& s : sinks) s->on_frame(snap);
  }
  for (auto& s : sinks) {
    s->finish();
    auto r = s->report();
    if (!opt.quiet)
      std::printf("%s: %ld frames → %s (render %.1f ms/frame, encode %.1f ms/frame)\n", r.kind.c_str(), r.frames,
                  r.path.c_str(), r.frames ? 1e3 * r.render_s / r.frames : 0.0, r.frames ? 1e3 * r.encode_s / r.frames : 0.0);
  }
  return stop_requested() ? 130 : 0;
#endif
}

}  // namespace gp
