// FrameRenderer: snapshot → image, for a sequence of frames. Owns the
// off-screen context and rasteriser, the camera that follows the front and
// the colour-scale trackers (so a movie's colours don't flicker), and reuses
// its buffers from frame to frame.
//
// Sinks that share one renderer (PNG frames and a movie of the same run) get
// the image rendered once: a second render() of the same snapshot is a cache hit.
#pragma once

#include <filesystem>
#include <memory>
#include <string>

#include "camera.hpp"
#include "draw_list.hpp"
#include "gl_backend.hpp"
#include "gl_context.hpp"
#include "image.hpp"

namespace gp::render {

class FrameRenderer {
 public:
  // base: size, colouring, window and any fixed ranges. Automatic ranges and
  // camera are tracked across frames unless `track` is false.
  explicit FrameRenderer(const ViewOptions& base, bool track = true);

  // Renders `snap` (or returns the cached image if it is the snapshot rendered last).
  const RgbaImage& render(const ColumnSnapshot& snap);
  bool last_was_cached() const { return cached_; }
  double last_seconds() const { return last_s_; }  // build + rasterise + read back of the last real render

  const ViewOptions& view() const { return view_; }  // the options the last frame used
  const DrawList& draw_list() const { return list_; }
  std::string describe() const;  // GL context, for logs

 private:
  void update_view(const ColumnSnapshot& snap);

  ViewOptions base_, view_;
  bool track_;
  std::unique_ptr<OffscreenContext> ctx_;
  std::unique_ptr<GlRasteriser> raster_;
  Camera camera_;
  PeakTracker ke_, profile_, force_, dynamic_;
  DrawList list_;
  RgbaImage image_;
  bool have_frame_ = false, cached_ = false;
  double key_time_ = 0, key_front_ = 0;
  int key_rows_ = 0;
  double last_s_ = 0;
};

// One-off rendering (a new GL context per call; use FrameRenderer for sequences).
RgbaImage render_image(const ColumnSnapshot& snap, const ViewOptions& opt);
void render_png(const ColumnSnapshot& snap, const ViewOptions& opt, const std::filesystem::path& path);

}  // namespace gp::render
