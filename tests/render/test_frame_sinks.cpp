// The FrameSink implementations as the run driver uses them.
#include <catch2/catch.hpp>

#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "frame_sinks.hpp"
#include "png_writer.hpp"
#include "synthetic_snapshot.hpp"
#include "test_util.hpp"

using namespace gp::render;
namespace fs = std::filesystem;

TEST_CASE("make_frame_sinks makes a PNG and an MP4 sink that draw each frame once", "[sinks]") {
  const auto dir = test::scratch_dir("sinks");
  gp::RenderDef def;
  def.movie = "out/movie.mp4";  // folders are created
  def.frames = "frames";
  def.fps = 10;
  def.width = 320;
  def.height = 180;
  def.colour = gp::Colouring::ForceDynamic;
  def.window_rows = 40;
  SinkOptions opt;
  opt.base_dir = dir;
  auto sinks = make_frame_sinks(def, opt);
  REQUIRE(sinks.size() == 2);

  SyntheticColumn spec;
  spec.rows = 300;
  for (int k = 0; k < 6; ++k) {
    spec.pulse_depth = 20 + 15 * k;
    spec.time = 10.0 * k;
    const gp::ColumnSnapshot snap = synthetic_snapshot(spec);
    for (auto& s : sinks) s->on_frame(snap);
  }
  for (auto& s : sinks) s->finish();
  for (auto& s : sinks) s->finish();  // idempotent

  const gp::FrameSinkReport png = sinks[0]->report(), mp4 = sinks[1]->report();
  CHECK(png.kind == "png");
  CHECK(mp4.kind == "mp4");
  CHECK(png.frames == 6);
  CHECK(mp4.frames == 6);
  CHECK(png.render_s > 0);
  CHECK(mp4.render_s == 0);  // the shared renderer drew each frame once, charged to the first sink
  CHECK(png.encode_s > 0);
  CHECK(mp4.encode_s > 0);
  CHECK(fs::exists(dir / "out" / "movie.mp4"));
  CHECK(fs::exists(dir / "frames" / "frame_000005.png"));
  const RgbaImage img = read_png(dir / "frames" / "frame_000000.png");
  CHECK(img.width == 320);
  CHECK(img.height == 180);
}

TEST_CASE("make_frame_sinks makes nothing when no output is asked for", "[sinks]") {
  CHECK(make_frame_sinks(gp::RenderDef{}).empty());
}

TEST_CASE("make_frame_sinks rejects an odd movie size before any frame", "[sinks]") {
  const auto dir = test::scratch_dir("sinks_odd");
  gp::RenderDef def;
  def.movie = "m.mp4";
  def.width = 321;
  def.height = 180;
  SinkOptions opt;
  opt.base_dir = dir;
  CHECK_THROWS_AS(make_frame_sinks(def, opt), Mp4Error);
}

namespace {
std::vector<gp::ColumnSnapshot> moving_pulse(int frames) {
  std::vector<gp::ColumnSnapshot> out;
  SyntheticColumn spec;
  spec.rows = 300;
  for (int k = 0; k < frames; ++k) {
    spec.pulse_depth = 20 + 9 * k;
    spec.time = 10.0 * k;
    out.push_back(synthetic_snapshot(spec));
  }
  return out;
}

// PNG frames only, into `folder` under `dir`, on `threads` encoding threads.
std::vector<std::unique_ptr<gp::FrameSink>> png_sinks(const fs::path& dir, const std::string& folder, int w, int h,
                                                      int threads, gp::RenderDef& def) {
  def.frames = folder;
  def.width = w;
  def.height = h;
  def.window_rows = 40;
  SinkOptions opt;
  opt.base_dir = dir;
  opt.png_threads = threads;
  return make_frame_sinks(def, opt);
}

std::string frame_name(int k) {
  char name[32];
  std::snprintf(name, sizeof name, "frame_%06d.png", k);
  return name;
}
}  // namespace

TEST_CASE("PNG frames encoded on a pool decode equal to the same frames written one by one, numbered alike",
          "[sinks]") {
  const auto dir = test::scratch_dir("sinks_pool");
  gp::RenderDef def;
  const std::vector<gp::ColumnSnapshot> snaps = moving_pulse(24);
  {
    auto sinks = png_sinks(dir, "pool", 320, 180, 3, def);
    REQUIRE(sinks.size() == 1);
    for (const auto& s : snaps) sinks[0]->on_frame(s);
    sinks[0]->finish();
    CHECK(sinks[0]->report().frames == 24);
  }
  // The sequential reference: the same renderer settings, each image written as soon as it is drawn.
  FrameRenderer one_by_one(view_options(def));
  fs::create_directories(dir / "sequential");
  for (std::size_t k = 0; k < snaps.size(); ++k)
    write_png(dir / "sequential" / frame_name(static_cast<int>(k)), one_by_one.render(snaps[k]));

  long files = 0;
  for (const auto& e : fs::directory_iterator(dir / "pool")) {
    ++files;
    CHECK(e.path().extension() == ".png");  // no .tmp left behind
  }
  CHECK(files == 24);
  for (int k = 0; k < 24; ++k) {
    INFO("frame " << k);
    const RgbaImage pooled = read_png(dir / "pool" / frame_name(k));
    const RgbaImage sequential = read_png(dir / "sequential" / frame_name(k));
    CHECK(pooled.width == sequential.width);
    CHECK(pooled.pixels == sequential.pixels);
  }
  // Consecutive frames differ (the pulse moves), so equal files can't come from a mix-up of numbers.
  CHECK(read_png(dir / "pool" / frame_name(3)).pixels != read_png(dir / "pool" / frame_name(4)).pixels);
}

TEST_CASE("a PNG that cannot be written on the pool surfaces as an error of the run, not lost in a thread",
          "[sinks]") {
  const auto dir = test::scratch_dir("sinks_pool_error");
  gp::RenderDef def;
  auto sinks = png_sinks(dir, "gone", 160, 90, 2, def);
  REQUIRE(sinks.size() == 1);
  fs::remove_all(dir / "gone");  // every write from now on fails
  bool thrown = false;
  try {
    for (const auto& s : moving_pulse(12)) sinks[0]->on_frame(s);
    sinks[0]->finish();
  } catch (const PngError& e) {
    thrown = true;
    CHECK_THAT(e.what(), Catch::Contains("could not write PNG") && Catch::Contains("gone"));
  }
  CHECK(thrown);
  CHECK_THROWS_AS(sinks[0]->finish(), PngError);  // and finish() keeps saying so
}
