// render_demo: writes example frames of synthetic columns (no simulation
// needed), to look at the renderer's output by eye.
//
//   render_demo OUT_DIR [WIDTH HEIGHT [MOVIE_ROWS]]
//
// Writes still frames of each colouring (2D and 1D) and, through the same
// FrameSinks the run driver uses, a 120-frame movie (movie.mp4 + movie_frames/)
// of a pulse running down a MOVIE_ROWS-row column (default 10 000), printing
// the sinks' reports (render and encode time per frame).
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "frame_renderer.hpp"
#include "frame_sinks.hpp"
#include "png_writer.hpp"
#include "synthetic_snapshot.hpp"

using namespace gp::render;

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s OUT_DIR [WIDTH HEIGHT]\n", argv[0]);
    return 2;
  }
  const std::filesystem::path out = argv[1];
  std::filesystem::create_directories(out);
  ViewOptions v;
  if (argc >= 4) {
    v.width = std::atoi(argv[2]);
    v.height = std::atoi(argv[3]);
  }
  SyntheticColumn spec;
  spec.rows = 2000;
  spec.pulse_depth = 640;
  spec.time = 512.25;
  for (int k = 0; k < 40; ++k) spec.voids.push_back((2000 - 1 - 600 - k * 3) * 8 + (k * 5) % 8);
  for (int k = 0; k < 40; ++k) spec.masses.push_back({(2000 - 1 - 610 - k * 2) * 8 + (k * 3) % 8, k % 2 ? 3.0 : 0.3});
  const gp::ColumnSnapshot s2 = synthetic_snapshot(spec);

  for (const auto& m : gp::kColourings) {
    ViewOptions o = v;
    o.colouring = m.mode;
    FrameRenderer r(o, false);
    write_png(out / ("2d_" + std::string(m.key) + ".png"), r.render(s2));
    std::printf("%s: %s, %.1f ms\n", m.key, r.describe().c_str(), 1e3 * r.last_seconds());
  }
  SyntheticColumn one = spec;
  one.dimension = 1;
  one.width = 1;
  one.voids.clear();
  one.masses = {{2000 - 1 - 630, 3.0}, {2000 - 1 - 620, 0.3}};
  one.pulse_width = 6;
  ViewOptions o = v;
  o.window_rows = 60;
  render_png(synthetic_snapshot(one), o, out / "1d_kinetic.png");
  o.colouring = gp::Colouring::ForceDynamic;
  render_png(synthetic_snapshot(one), o, out / "1d_force_dynamic.png");

  // A movie: the pulse accelerates down the column (c ∝ depth^(1/4)-ish).
  gp::RenderDef def;
  def.movie = "movie.mp4";
  def.frames = "movie_frames";
  def.width = v.width;
  def.height = v.height;
  def.colour = gp::Colouring::ForceDynamic;
  SinkOptions sink_opt;
  sink_opt.base_dir = out;
  auto sinks = make_frame_sinks(def, sink_opt);
  SyntheticColumn run;
  run.rows = argc >= 5 ? std::atoi(argv[4]) : 10000;
  const int frames = 120;
  for (int k = 0; k < frames; ++k) {
    const double f = (k + 1.0) / frames;
    run.pulse_depth = 0.9 * run.rows * std::pow(f, 0.8);
    run.pulse_width = 4 + 0.004 * run.pulse_depth;
    run.time = 100.0 * k;
    gp::ColumnSnapshot snap = synthetic_snapshot(run);
    for (auto& sink : sinks) sink->on_frame(snap);
  }
  for (auto& sink : sinks) {
    sink->finish();
    const gp::FrameSinkReport r = sink->report();
    std::printf("%s %s: %ld frames, render %.1f ms/frame, encode %.1f ms/frame\n", r.kind.c_str(), r.path.c_str(),
                r.frames, 1e3 * r.render_s / r.frames, 1e3 * r.encode_s / r.frames);
  }
  return 0;
}
