#include "cli/render_command.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include <fmt/format.h>

#include "cli/run_command.hpp"
#include "kinds/column_kind.hpp"
#include "observers/speed_profile.hpp"
#include "run/simulation.hpp"
#include "scene/scene.hpp"
#include "sinks/h5md_reader.hpp"
#include "sinks/stored_run.hpp"

#ifdef GRAINPULSE_HAVE_RENDER
#include "frame_sinks.hpp"
#endif

namespace gp {


int render_command(const RenderOptions& opt) {
#ifndef GRAINPULSE_HAVE_RENDER
  throw std::runtime_error("this build has no renderer");
#else
  for (const auto& o : opt.overrides)
    if (o.rfind("render.", 0) != 0)
      throw SceneError(fmt::format("--set {}: render re-draws stored snapshots; only render.* keys can change", o));
  std::vector<std::string> overrides = opt.overrides;
  // The stored scene names the original outputs; start from none and take what this command asks for.
  overrides.insert(overrides.begin(), {"render.movie=\"\"", "render.frames=\"\""});
  if (!opt.movie.empty()) overrides.push_back("render.movie=\"" + std::filesystem::absolute(opt.movie).string() + "\"");
  if (!opt.frames.empty()) overrides.push_back("render.frames=\"" + std::filesystem::absolute(opt.frames).string() + "\"");
  StoredRun run(opt.run_file, overrides);  // rebuilds the same column (the builder is deterministic)
  if (run.snapshot_count() == 0)
    throw RunFileError(fmt::format("{}: no snapshots stored; run the scene with --set store.snapshots=true",
                                   opt.run_file));
  const Scene& scene = run.scene();
  if (scene.render.movie.empty() && scene.render.frames.empty())
    throw SceneError("render: nothing to write; give --movie FILE.mp4 and/or --frames DIR");

  const Simulation& sim = run.simulation();
  std::vector<double> ft, fd;
  run.file().read_front(ft, fd);
  std::vector<FrontSample> track;
  auto stored_snapshot = [&](std::size_t k) {
    ColumnSnapshot snap = run.read_snapshot(k, true);
    // The front and c as the run's own frame had them: the same reading of the track up to this time.
    track.clear();
    for (std::size_t i = 0; i < ft.size() && ft[i] <= snap.time; ++i) track.push_back({.time = ft[i], .depth = fd[i]});
    const FrontReading r = front_reading(track, scene.analysis.window);
    snap.front_depth = r.front_depth;
    snap.speed_depth = r.speed_depth;
    snap.c = r.c;
    snap.c0 = r.speed_depth > 0 ? sim.c0_at_depth(r.speed_depth) : 0.0;
    return snap;
  };
  // The scales the run itself drew with (the kinetic-energy bound its impact sets), so a re-drawn
  // frame is the run's own; under render.colour_range = "run" a first pass over the stored
  // snapshots adds what no bound gives in advance (the forces' largest values).
  render::RunScales run_max = render::run_scales_from_impact(scene, column_kind(scene.column.dimension).grains_per_layer(scene.column));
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
