#include "frame_renderer.hpp"

#include <cmath>

#include "png_writer.hpp"
#include "run/wall_clock.hpp"

namespace gp::render {

FrameRenderer::FrameRenderer(const ViewOptions& base, bool track)
    : base_(base), view_(base), track_(track) {
  ctx_ = make_offscreen_context(base.width, base.height);
  raster_ = std::make_unique<GlRasteriser>(*ctx_);
  image_.width = base.width;
  image_.height = base.height;
}

std::string FrameRenderer::describe() const {
  return ctx_->describe() + (raster_->samples() ? ", " + std::to_string(raster_->samples()) + "x MSAA" : ", shader AA");
}

void FrameRenderer::update_view(const ColumnSnapshot& snap) {
  view_ = base_;
  if (!track_) return;
  if (std::isnan(base_.camera_depth))
    view_.camera_depth = camera_.follow(snap.front_depth, view_.window_rows, snap.rows);
  // Measure with the camera just chosen, then smooth the automatic maxima.
  const SceneScales m = measure_scales(snap, view_);
  auto log_peak = [](PeakTracker& t, double v) { return v > 0 ? t.update(std::log10(v)) : t.value; };
  if (base_.ke_log10.automatic()) {
    const double hi = log_peak(ke_, m.ke_max);
    if (std::isfinite(hi)) view_.ke_log10 = {hi - base_.ke_decades, hi};
  }
  if (base_.profile_log10.automatic()) {
    const double hi = log_peak(profile_, m.row_ke_max);
    if (std::isfinite(hi)) view_.profile_log10 = {hi - base_.profile_decades, hi};
  }
  if (std::isnan(base_.force_max) && m.force_max > 0) view_.force_max = force_.update(m.force_max);
  if (std::isnan(base_.dynamic_max) && m.dynamic_max > 0) view_.dynamic_max = dynamic_.update(m.dynamic_max);
}

const RgbaImage& FrameRenderer::render(const ColumnSnapshot& snap) {
  cached_ = have_frame_ && snap.time == key_time_ && snap.rows == key_rows_ &&
            (snap.front_depth == key_front_ || (std::isnan(snap.front_depth) && std::isnan(key_front_)));
  if (cached_) return image_;
  const auto t0 = WallClock::now();
  update_view(snap);
  build_draw_list(snap, view_, list_);
  raster_->render(list_, image_.pixels);
  last_s_ = seconds_since(t0);
  have_frame_ = true;
  key_time_ = snap.time;
  key_rows_ = snap.rows;
  key_front_ = snap.front_depth;
  return image_;
}

RgbaImage render_image(const ColumnSnapshot& snap, const ViewOptions& opt) {
  FrameRenderer r(opt, /*track=*/false);
  return r.render(snap);
}

void render_png(const ColumnSnapshot& snap, const ViewOptions& opt, const std::filesystem::path& path) {
  write_png(path, render_image(snap, opt));
}

}  // namespace gp::render
