#include "frame_sinks.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <thread>

#include "png_writer.hpp"
#include "sinks/output_path.hpp"
#include "run/wall_clock.hpp"

namespace gp::render {
namespace {

// Render through the shared renderer; only the sink that triggered the real
// render is charged for it.
const RgbaImage& render_timed(FrameRenderer& r, const ColumnSnapshot& snap, FrameSinkReport& rep) {
  const RgbaImage& img = r.render(snap);
  if (!r.last_was_cached()) rep.render_s += r.last_seconds();
  return img;
}

// One encoding thread per core, at most 4 (measured: bench/movie-overhead.sh).
int png_threads(int asked) {
  if (asked > 0) return asked;
  return static_cast<int>(std::clamp(std::thread::hardware_concurrency(), 1u, 4u));
}

}  // namespace

std::vector<std::uint8_t> SpareImages::copy_of(const std::vector<std::uint8_t>& pixels) {
  std::vector<std::uint8_t> copy;
  {
    std::lock_guard lock(mu_);
    if (!spare_.empty()) {
      copy = std::move(spare_.back());
      spare_.pop_back();
    }
  }
  copy.assign(pixels.begin(), pixels.end());
  return copy;
}

void SpareImages::give_back(std::vector<std::uint8_t> buffer) {
  std::lock_guard lock(mu_);
  spare_.push_back(std::move(buffer));
}

PngFrameSink::PngFrameSink(std::filesystem::path folder, std::shared_ptr<FrameRenderer> renderer, int threads)
    : folder_(std::move(folder)), renderer_(std::move(renderer)) {
  std::filesystem::create_directories(folder_);
  report_.kind = "png";
  report_.path = folder_.string();
  BoundedWorker<Job>::Stage stage;
  stage.handle = [this](Job& job) {
    const auto t0 = WallClock::now();
    char name[32];
    std::snprintf(name, sizeof name, "frame_%06ld.png", job.number);
    write_png(folder_ / name, job.image);
    spare_.give_back(std::move(job.image.pixels));
    std::lock_guard lock(mu_);
    report_.encode_s += seconds_since(t0);  // summed over the threads
    ++report_.frames;
  };
  // Two frames waiting per thread keep the pool busy; more only costs memory (3.7 MB a 720p frame).
  encoding_ = std::make_unique<BoundedWorker<Job>>(std::move(stage), 2 * static_cast<std::size_t>(threads), threads);
}

PngFrameSink::~PngFrameSink() {
  try {
    finish();
  } catch (...) {
    // Destructors must not throw; the run driver calls finish() and reports errors.
  }
}

void PngFrameSink::on_frame(const ColumnSnapshot& snap) {
  if (finished_) throw std::logic_error("PngFrameSink::on_frame after finish");
  const RgbaImage& img = render_timed(*renderer_, snap, report_);  // render_s: this thread's alone
  encoding_->submit({submitted_++, {img.width, img.height, spare_.copy_of(img.pixels)}});
}

void PngFrameSink::finish() {
  finished_ = true;
  encoding_->finish();  // every queued frame written (or the first error), threads joined
}

FrameSinkReport PngFrameSink::report() const {
  std::lock_guard lock(mu_);
  return report_;
}

Mp4FrameSink::Mp4FrameSink(std::filesystem::path file, std::shared_ptr<FrameRenderer> renderer, const Mp4Options& opt)
    : renderer_(std::move(renderer)), encoder_(file, renderer_->view().width, renderer_->view().height, opt) {
  report_.kind = "mp4";
  report_.path = file.string();
  BoundedWorker<Image>::Stage stage;
  stage.handle = [this](Image& img) {
    const auto t0 = WallClock::now();
    encoder_.add_frame(img.data());
    spare_.give_back(std::move(img));
    std::lock_guard lock(mu_);
    report_.encode_s += seconds_since(t0);
    report_.frames = encoder_.frames();
  };
  // Two frames waiting is enough to keep the encoder busy; more only costs memory.
  encoding_ = std::make_unique<BoundedWorker<Image>>(std::move(stage), 2);
}

Mp4FrameSink::~Mp4FrameSink() {
  try {
    finish();
  } catch (...) {
    // Destructors must not throw; the run driver calls finish() and reports errors.
  }
}

void Mp4FrameSink::on_frame(const ColumnSnapshot& snap) {
  const RgbaImage& img = render_timed(*renderer_, snap, report_);
  encoding_->submit(spare_.copy_of(img.pixels));
}

void Mp4FrameSink::finish() {
  if (encoder_.finished()) return;
  std::exception_ptr error;
  try {
    encoding_->finish();  // every queued frame encoded (or the encoder's error)
  } catch (...) {
    error = std::current_exception();
  }
  const auto t0 = WallClock::now();
  encoder_.finish();  // flush + trailer + rename, after an error too: the frames so far stay playable
  {
    std::lock_guard lock(mu_);
    report_.encode_s += seconds_since(t0);
  }
  if (error) std::rethrow_exception(error);
}

FrameSinkReport Mp4FrameSink::report() const {
  std::lock_guard lock(mu_);
  return report_;
}

void RunScales::include(const SceneScales& frame) {
  max.ke_max = std::max(max.ke_max, frame.ke_max);
  max.row_ke_max = std::max(max.row_ke_max, frame.row_ke_max);
  max.force_max = std::max(max.force_max, frame.force_max);
  max.dynamic_max = std::max(max.dynamic_max, frame.dynamic_max);
}

RunScales run_scales_from_impact(const gp::Scene& scene, double top_row) {
  // A mass defect may sit in the top row: bound with the heavier mass.
  const double ratio = scene.defects.mass_fraction > 0 ? std::max(1.0, scene.defects.mass_ratio) : 1.0;
  const double v = scene.impulse.velocity;
  RunScales run;
  run.max.ke_max = run.max.row_ke_max = top_row * 0.5 * scene.physics.mass * ratio * v * v;
  run.extra_decades = 2;
  return run;
}

namespace {

// The scales of a colour range, and its name for the colour bar.
void apply_colour_range(const gp::ColourRange& range, gp::Colouring colouring, const RunScales& run,
                        ViewOptions& v) {
  auto log_top = [&](double max, double decades) { return Range{std::log10(max) - decades, std::log10(max)}; };
  // The overview's per-row energies follow the run whenever its bound is known, so they compare too.
  if (range.kind != gp::ColourRangeKind::Frame && run.max.row_ke_max > 0)
    v.profile_log10 = log_top(run.max.row_ke_max, v.profile_decades + run.extra_decades);
  v.colour_range = "each frame";
  switch (range.kind) {
    case gp::ColourRangeKind::Frame: return;
    case gp::ColourRangeKind::Fixed:
      v.colour_range = "fixed";
      if (colouring == gp::Colouring::Kinetic) v.ke_log10 = {std::log10(range.lo), std::log10(range.hi)};
      if (colouring == gp::Colouring::ForceTotal) v.force_max = range.hi;  // [0, hi], checked by the scene
      if (colouring == gp::Colouring::ForceDynamic) v.dynamic_max = range.hi;  // [-hi, hi]
      return;
    case gp::ColourRangeKind::Run: break;
  }
  const double known = colouring == gp::Colouring::Kinetic      ? run.max.ke_max
                       : colouring == gp::Colouring::ForceTotal ? run.max.force_max
                                                                : run.max.dynamic_max;
  if (!(known > 0)) return;  // nothing known in advance: each frame's, and the bar says so
  v.colour_range = "whole run";
  if (colouring == gp::Colouring::Kinetic) v.ke_log10 = log_top(known, v.ke_decades + run.extra_decades);
  if (colouring == gp::Colouring::ForceTotal) v.force_max = known;
  if (colouring == gp::Colouring::ForceDynamic) v.dynamic_max = known;
}

}  // namespace

ViewOptions view_options(const gp::RenderDef& def, ViewOptions base, const RunScales& run) {
  base.width = def.width;
  base.height = def.height;
  base.colouring = def.colour;
  base.colour_map = def.colour_map;
  base.window_rows = def.window_rows;
  if (!def.camera.follow) {  // exactly rows top … bottom: centred between them, edges half a row beyond
    base.window_rows = def.camera.bottom - def.camera.top + 1;
    base.camera_depth = 0.5 * (def.camera.top + def.camera.bottom);
  }
  base.zoom = def.zoom;
  // A panel shows when the scene lists it and the caller has not turned it off.
  base.show_overview = base.show_overview && def.panels.has(gp::Panel::Overview);
  base.show_profiles = base.show_profiles || def.panels.has(gp::Panel::Profiles);
  base.show_colour_bar = base.show_colour_bar && def.panels.has(gp::Panel::ColourBar);
  if (!def.panels.has(gp::Panel::Closeup)) base.detail_rows = -1;
  apply_colour_range(def.colour_range, def.colour, run, base);
  return base;
}

std::vector<std::unique_ptr<gp::FrameSink>> make_frame_sinks(const gp::RenderDef& def, const SinkOptions& opt) {
  std::vector<std::unique_ptr<gp::FrameSink>> sinks;
  if (def.movie.empty() && def.frames.empty()) return sinks;
  auto renderer = std::make_shared<FrameRenderer>(view_options(def, opt.view, opt.run));
  if (!def.frames.empty())
    sinks.push_back(std::make_unique<PngFrameSink>(gp::output_path(opt.base_dir, def.frames), renderer,
                                                   png_threads(opt.png_threads)));
  if (!def.movie.empty()) {
    Mp4Options mp4 = opt.mp4;
    mp4.fps = def.fps;
    mp4.preset = def.x264_preset;
    mp4.crf = def.crf;
    const std::filesystem::path movie = gp::output_path(opt.base_dir, def.movie);
    if (movie.has_parent_path()) std::filesystem::create_directories(movie.parent_path());
    sinks.push_back(std::make_unique<Mp4FrameSink>(movie, renderer, mp4));
  }
  return sinks;
}

}  // namespace gp::render
