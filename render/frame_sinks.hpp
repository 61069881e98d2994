// The renderer's gp::FrameSink implementations, and the factory the run
// driver calls with the scene's [render] table.
//
//   auto sinks = gp::render::make_frame_sinks(scene.render, {.base_dir = out_dir});
//   for each frame:  for (auto& s : sinks) s->on_frame(snapshot);
//   at the end (normal or interrupted):  for (auto& s : sinks) { s->finish(); log(s->report()); }
#pragma once

#include <filesystem>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "bounded_worker.hpp"
#include "draw_list.hpp"
#include "frame_renderer.hpp"
#include "mp4_encoder.hpp"
#include "scene/scene.hpp"
#include "sinks/frame_sink.hpp"

namespace gp::render {

// Images handed from the drawing thread to an encoding thread and back, so a
// run allocates a few buffers, not one per frame. Thread-safe.
class SpareImages {
 public:
  // A buffer holding a copy of `pixels` (a recycled one when there is one).
  std::vector<std::uint8_t> copy_of(const std::vector<std::uint8_t>& pixels);
  void give_back(std::vector<std::uint8_t> buffer);

 private:
  std::mutex mu_;
  std::vector<std::vector<std::uint8_t>> spare_;
};

// Writes <folder>/frame_000000.png, frame_000001.png, … (each atomically) on a
// pool of encoding threads: on_frame draws the frame, copies the image into a
// recycled buffer and queues it under its number, so drawing and deflating
// (≈3× the drawing's cost) overlap and several frames deflate at once.
// finish() waits for every queued frame; an encoding error (disk full, …)
// surfaces from the next on_frame() or from finish().
class PngFrameSink final : public gp::FrameSink {
 public:
  PngFrameSink(std::filesystem::path folder, std::shared_ptr<FrameRenderer> renderer, int threads);
  ~PngFrameSink() override;
  void on_frame(const ColumnSnapshot& snap) override;
  void finish() override;  // idempotent
  FrameSinkReport report() const override;

 private:
  struct Job {
    long number = 0;
    RgbaImage image;
  };
  std::filesystem::path folder_;
  std::shared_ptr<FrameRenderer> renderer_;
  long submitted_ = 0;        // drawing thread only
  bool finished_ = false;
  mutable std::mutex mu_;     // guards the encoding threads' share of report_
  FrameSinkReport report_;
  SpareImages spare_;
  std::unique_ptr<BoundedWorker<Job>> encoding_;  // last: stopped before the rest goes
};

// Encodes every frame into one H.264 MP4, on its own thread: on_frame draws
// the frame, copies the image into a recycled buffer and queues it, so the
// next frame is drawn while this one is encoded.
class Mp4FrameSink final : public gp::FrameSink {
 public:
  Mp4FrameSink(std::filesystem::path file, std::shared_ptr<FrameRenderer> renderer, const Mp4Options& opt);
  ~Mp4FrameSink() override;
  void on_frame(const ColumnSnapshot& snap) override;
  void finish() override;  // idempotent; safe on the interruption path
  FrameSinkReport report() const override;

 private:
  using Image = std::vector<std::uint8_t>;
  std::shared_ptr<FrameRenderer> renderer_;
  Mp4Encoder encoder_;
  mutable std::mutex mu_;     // guards the encoding thread's share of report_
  FrameSinkReport report_;
  SpareImages spare_;
  std::unique_ptr<BoundedWorker<Image>> encoding_;  // last: stopped before the encoder goes
};

// render.colour_range = "run": the largest values of the run, known before its
// first frame. A value ≤ 0 is not known; its scale then follows each frame (and
// the colour bar says so).
struct RunScales {
  SceneScales max;
  // Log scales reach this many decades below the usual span: a bound known in
  // advance sits above what any grain reaches (see run_scales_from_impact).
  double extra_decades = 0;
  void include(const SceneScales& frame);  // a first pass over stored snapshots: the largest of each
};

// The bound a run knows from its scene: no grain, and no row, can ever hold
// more kinetic energy than the impact injected (Σ ½ m v² over the top row),
// since the ground state is the minimum of the potential and the motion
// conserves energy. Once the pulse has spread over a row's W grains and its
// few rows of width, the brightest grain sits about two decades below that,
// so the scale reaches 2 decades further down than a frame's (8 in all by
// default) and the pulse keeps the map's detail. Forces have no such bound:
// under "run" they follow each frame. (impulse.sideways_noise adds energy the
// bound leaves out; colours above it clamp to the top.)
// top_row: the grains the kick moves (the column kind's grains per layer: 1, W, or W × B in 3D).
RunScales run_scales_from_impact(const gp::Scene& scene, double top_row);

struct SinkOptions {
  std::filesystem::path base_dir;  // the output folder: relative render.movie / render.frames resolve against it (sinks/output_path.hpp)
  ViewOptions view;                // starting view; size, colouring and window_rows come from RenderDef
  Mp4Options mp4;                  // encoder settings; fps comes from RenderDef
  int png_threads = 0;             // PNG encoding threads; 0 = one per core, at most 4
  RunScales run;                   // render.colour_range = "run": the run's known maxima
};

// The view a RenderDef asks for (size, colouring, window rows, colour range) on
// top of `base`; "run" takes its ranges from `run`.
ViewOptions view_options(const gp::RenderDef& def, ViewOptions base = {}, const RunScales& run = {});

// One sink per requested output (none when render.movie and render.frames are
// both empty); they share one FrameRenderer, so each frame is drawn once.
// Creates the frames folder and the movie's folder; throws (Mp4Error, GlError, filesystem_error) on
// bad settings before any frame is simulated.
std::vector<std::unique_ptr<gp::FrameSink>> make_frame_sinks(const gp::RenderDef& def, const SinkOptions& opt = {});

}  // namespace gp::render
