// The renderer's gp::FrameSink implementations, and the factory the run
// driver calls with the scene's [render] table.
//
//   auto sinks = gp::render::make_frame_sinks(scene.render, {.base_dir = out_dir});
//   for each frame:  for (auto& s : sinks) s->on_frame(snapshot);
//   at the end (normal or interrupted):  for (auto& s : sinks) { s->finish(); log(s->report()); }
#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "draw_list.hpp"
#include "frame_renderer.hpp"
#include "mp4_encoder.hpp"
#include "scene/scene.hpp"
#include "sinks/frame_sink.hpp"

namespace gp::render {

// Writes <folder>/frame_000000.png, frame_000001.png, … (each atomically).
class PngFrameSink final : public gp::FrameSink {
 public:
  PngFrameSink(std::filesystem::path folder, std::shared_ptr<FrameRenderer> renderer);
  void on_frame(const ColumnSnapshot& snap) override;
  void finish() override;
  FrameSinkReport report() const override;

 private:
  std::filesystem::path folder_;
  std::shared_ptr<FrameRenderer> renderer_;
  FrameSinkReport report_;
  bool finished_ = false;
};

// Encodes every frame into one H.264 MP4.
class Mp4FrameSink final : public gp::FrameSink {
 public:
  Mp4FrameSink(std::filesystem::path file, std::shared_ptr<FrameRenderer> renderer, const Mp4Options& opt);
  void on_frame(const ColumnSnapshot& snap) override;
  void finish() override;  // idempotent; safe on the interruption path
  FrameSinkReport report() const override;

 private:
  std::shared_ptr<FrameRenderer> renderer_;
  Mp4Encoder encoder_;
  FrameSinkReport report_;
};

struct SinkOptions {
  std::filesystem::path base_dir;  // relative render.movie / render.frames resolve against it
  ViewOptions view;                // starting view; size, colouring and window_rows come from RenderDef
  Mp4Options mp4;                  // encoder settings; fps comes from RenderDef
};

// The view a RenderDef asks for (size, colouring, window rows) on top of `base`.
ViewOptions view_options(const gp::RenderDef& def, ViewOptions base = {});

// One sink per requested output (none when render.movie and render.frames are
// both empty); they share one FrameRenderer, so each frame is drawn once.
// Creates the frames folder and the movie's folder; throws (Mp4Error, GlError, filesystem_error) on
// bad settings before any frame is simulated.
std::vector<std::unique_ptr<gp::FrameSink>> make_frame_sinks(const gp::RenderDef& def, const SinkOptions& opt = {});

}  // namespace gp::render
