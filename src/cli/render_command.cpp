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
#include "scene/text.hpp"
#include "sinks/export_frame.hpp"
#include "sinks/h5md_reader.hpp"
#include "sinks/output_path.hpp"
#include "sinks/stored_run.hpp"

#ifdef GRAINPULSE_HAVE_RENDER
#include "frame_sinks.hpp"
#endif

namespace gp {


#ifdef GRAINPULSE_HAVE_RENDER
namespace {

// The stored snapshots a re-render draws: all of them, or render.frame_count evenly spaced among them.
std::vector<std::size_t> frames_to_draw(const Scene& scene, std::size_t stored, const std::string& file) {
  const std::size_t n = scene.render.frame_count > 0 ? std::size_t(scene.render.frame_count) : stored;
  if (n > stored)
    throw SceneError(fmt::format("render.frame_count: {} frames asked for, but {} stores {} snapshots (at most that many)", n,
                                 file, stored));
  std::vector<std::size_t> ks;
  for (std::size_t i = 0; i < n; ++i) ks.push_back(n > 1 ? (i * (stored - 1) + (n - 1) / 2) / (n - 1) : 0);
  return ks;
}

}  // namespace
#endif

int render_command(const RenderOptions& opt) {
#ifndef GRAINPULSE_HAVE_RENDER
  throw std::runtime_error("this build has no renderer");
#else
  for (const auto& o : opt.overrides)
    if (o.rfind("render.", 0) != 0)
      throw SceneError(fmt::format("--set {}: render re-draws stored snapshots; only render.* keys can change", o));
  if (opt.time.has_value() == opt.png.empty())
    throw std::runtime_error("render: --time T and --png FILE.png go together (one snapshot, one picture)");
  if (opt.time && (!opt.movie.empty() || !opt.frames.empty()))
    throw std::runtime_error("render --time draws one picture: give --png FILE.png, not --movie or --frames");
  // Every output path given relative is relative to the output folder (sinks/output_path.hpp).
  const std::filesystem::path out_dir =
      !opt.out.empty() ? std::filesystem::path(opt.out) : std::filesystem::path(opt.run_file).parent_path();
  std::vector<std::string> overrides = opt.overrides;
  // The stored scene names the original outputs; start from none and take what this command asks for.
  overrides.insert(overrides.begin(), {"render.movie=\"\"", "render.frames=\"\""});
  if (!opt.movie.empty()) overrides.push_back("render.movie=" + toml_string(opt.movie));
  if (!opt.frames.empty()) overrides.push_back("render.frames=" + toml_string(opt.frames));
  StoredRun run(opt.run_file, overrides);  // rebuilds the same column (the builder is deterministic)
  if (run.snapshot_count() == 0)
    throw RunFileError(fmt::format("{}: no snapshots stored; run the scene with --set store.snapshots=true",
                                   opt.run_file));
  const Scene& scene = run.scene();
  if (!opt.time && scene.render.movie.empty() && scene.render.frames.empty())
    throw SceneError("render: nothing to write; give --movie FILE.mp4 and/or --frames DIR (or --time T --png FILE.png)");
  if (!opt.quiet)
    for (const auto& w : scene.warnings) std::fprintf(stderr, "grainpulse: warning: %s\n", w.c_str());
  // --time T: the stored snapshot nearest T, refused outside the stored times.
  const std::size_t only =
      opt.time ? select_snapshots(run.file().read_doubles("/particles/column/position/time"), {*opt.time},
                                  "render --time")[0]
               : 0;

  const Simulation& sim = run.simulation();
  std::vector<double> ft, fd;
  run.file().read_front(ft, fd);
  std::vector<FrontSample> track;
  auto stored_snapshot = [&](std::size_t k) {
    ColumnSnapshot snap = run.read_snapshot(k, frames_need_forces(scene.render));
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
  if (opt.time) {  // one still: the camera on its own front (no smoothing), the run's scales
    const std::filesystem::path png = output_path(out_dir, opt.png);
    if (png.has_parent_path()) std::filesystem::create_directories(png.parent_path());
    const ColumnSnapshot snap = stored_snapshot(only);
    render::render_png(snap, render::view_options(scene.render, {}, run_max), png);
    if (!opt.quiet) std::printf("png: snapshot %zu (t = %g) → %s\n", only, snap.time, png.c_str());
    return 0;
  }
  auto sinks = render::make_frame_sinks(
      scene.render, {.base_dir = out_dir, .view = {}, .mp4 = {}, .png_threads = 0, .run = run_max});
  for (std::size_t k : frames_to_draw(scene, run.snapshot_count(), opt.run_file)) {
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
