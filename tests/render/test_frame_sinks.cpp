// The FrameSink implementations as the run driver uses them.
#include <catch2/catch.hpp>

#include <filesystem>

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
