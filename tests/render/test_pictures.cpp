// Pictures the user controls (issue 20, deliverables 5 and 6): the camera's fixed depth range,
// the panels a frame shows, the close-up's zoom, the colour map, and the movie's container.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <set>
#include <string>
#include <vector>

extern "C" {
#include <libavcodec/avcodec.h>  // FF_COMPLIANCE_NORMAL
#include <libavformat/avformat.h>
}

#include "../mp4_frames.hpp"
#include "colour_map.hpp"
#include "frame_renderer.hpp"
#include "frame_sinks.hpp"
#include "mp4_encoder.hpp"
#include "synthetic_snapshot.hpp"
#include "test_util.hpp"

using namespace gp::render;

namespace {

gp::ColumnSnapshot column_2d(double pulse_depth = 150) {
  SyntheticColumn spec;
  spec.dimension = 2;
  spec.rows = 400;
  spec.pulse_depth = pulse_depth;
  return synthetic_snapshot(spec);
}

bool inside(const Rect& r, Vec2 p) { return p.x >= r.x0 && p.x <= r.x1 && p.y >= r.y0 && p.y <= r.y1; }

// Depths (rows below the surface) of the grains whose centres the main view's panel shows.
std::set<int> depths_shown(const gp::ColumnSnapshot& s, const DrawList& list) {
  std::set<int> depths;
  for (const Disk& d : list.column.disks)
    if (!d.ghost && d.grain >= 0 && inside(list.column.clip, d.centre)) depths.insert(s.rows - 1 - d.grain / s.width);
  return depths;
}

// Pixels of `img` inside `r` that differ from the background by more than anti-aliasing does.
long non_background_pixels(const RgbaImage& img, const Rect& r) {
  long n = 0;
  const Rgba bg{12, 13, 18, 255};  // the frame's background (frame_geometry.hpp's kBackground)
  for (int y = int(std::ceil(r.y0)); y < int(r.y1); ++y)
    for (int x = int(std::ceil(r.x0)); x < int(r.x1); ++x) n += test::channel_diff(img, x, y, bg) > 8;
  return n;
}

}  // namespace

TEST_CASE("A fixed depth-range camera shows exactly the rows asked for, wherever the front is", "[pictures]") {
  gp::RenderDef def;
  def.camera = {false, 40, 79};
  for (double front : {20.0, 60.0, 300.0}) {
    const gp::ColumnSnapshot s = column_2d(front);
    const DrawList list = build_draw_list(s, view_options(def));
    std::set<int> want;
    for (int d = 40; d <= 79; ++d) want.insert(d);
    CHECK(depths_shown(s, list) == want);
  }
}

TEST_CASE("The fixed camera's rows fill the main view's panel from its top edge to its bottom edge", "[pictures]") {
  // Rows 40…79 of a lattice whose rows are r_c √3/2 apart in the ground state (gravity compresses
  // them slightly): the top row's centre sits half a row below the panel's top, the bottom row's
  // half a row above its bottom.
  gp::RenderDef def;
  def.camera = {false, 40, 79};
  const gp::ColumnSnapshot s = column_2d();
  const DrawList list = build_draw_list(s, view_options(def));
  const Rect P = list.column.clip;
  const double row_px = P.height() / 40.0;
  float top = 1e9f, bottom = -1e9f;
  for (const Disk& d : list.column.disks)
    if (!d.ghost && inside(P, d.centre)) top = std::min(top, d.centre.y), bottom = std::max(bottom, d.centre.y);
  CHECK(std::fabs((top - P.y0) - 0.5 * row_px) < 0.1 * row_px);
  CHECK(std::fabs((P.y1 - bottom) - 0.5 * row_px) < 0.1 * row_px);
}

TEST_CASE("A panel left out of render.panels is absent from the frame, and its room goes to the others", "[pictures]") {
  const gp::ColumnSnapshot s = column_2d();
  gp::RenderDef all;
  all.width = 640, all.height = 360;
  gp::RenderDef no_overview = all;
  no_overview.panels = gp::kDefaultPanels.without(gp::Panel::Overview);
  const DrawList with = build_draw_list(s, view_options(all));
  const DrawList without = build_draw_list(s, view_options(no_overview));
  REQUIRE(!with.overview.clip.empty());
  CHECK(without.overview.rects.empty());
  const RgbaImage img = render_image(s, view_options(no_overview));
  // Where the overview was, nothing is drawn at all (the column views are centred elsewhere).
  const Rect was = with.overview.clip;
  CHECK(non_background_pixels(img, {was.x0, was.y0, std::min(was.x1, without.column.clip.x0 - 80), was.y1}) == 0);
  CHECK(non_background_pixels(render_image(s, view_options(all)), was) > 1000);

  gp::RenderDef no_bar = all;
  no_bar.panels = gp::kDefaultPanels.without(gp::Panel::ColourBar);
  CHECK_FALSE(build_draw_list(s, view_options(no_bar)).has_colour_bar);
  gp::RenderDef no_closeup = all;
  no_closeup.panels = gp::kDefaultPanels.without(gp::Panel::Closeup);
  CHECK(build_draw_list(s, view_options(no_closeup)).detail.disks.empty());
  CHECK(with.profiles.rects.empty());  // profiles only when asked for
}

TEST_CASE("render.zoom: the close-up shows the window's rows divided by the zoom, around the front", "[pictures]") {
  const gp::ColumnSnapshot s = column_2d(150);
  gp::RenderDef def;
  def.window_rows = 120;
  def.zoom = 10;  // 12 rows
  const DrawList list = build_draw_list(s, view_options(def));
  std::set<int> depths;
  for (const Disk& d : list.detail.disks)
    if (!d.ghost && inside(list.detail.clip, d.centre)) depths.insert(s.rows - 1 - d.grain / s.width);
  REQUIRE(!depths.empty());
  CHECK(int(depths.size()) >= 11);
  CHECK(int(depths.size()) <= 13);  // partial rows at the edges
  CHECK(*depths.begin() <= 150);
  CHECK(*depths.rbegin() >= 150);
}

TEST_CASE("render.colour_map recolours the grains with the chosen map, from where it shows on black", "[pictures]") {
  const gp::ColumnSnapshot s = column_2d();
  gp::RenderDef def;
  def.colour_range = {gp::ColourRangeKind::Fixed, 1e-8, 1e-4};
  def.colour_map = gp::ColourMapId::Inferno;
  const DrawList list = build_draw_list(s, view_options(def));
  int checked = 0;
  for (const Disk& d : list.column.disks) {
    if (d.ghost || d.grain < 0) continue;
    const double m = s.mass.empty() ? s.pristine_mass : s.mass[d.grain];
    const double v2 = s.vx[d.grain] * s.vx[d.grain] + s.vz[d.grain] * s.vz[d.grain];
    const double t = std::clamp((std::log10(0.5 * m * v2) + 8) / 4, 0.0, 1.0);
    CHECK(d.fill == sample(gp::ColourMapId::Inferno, 0.18 + 0.82 * t));  // inferno's darkest fifth left out
    ++checked;
  }
  CHECK(checked > 100);
  CHECK(std::string(colour_map_name(gp::ColourMapId::Diverging)) == "dark diverging");
}

TEST_CASE("Every movie extension the scene accepts has a libavformat muxer that takes H.264, and WebM's does not",
          "[pictures][movie]") {
  for (const char* ext : gp::kMovieExtensions) {
    const AVOutputFormat* f = av_guess_format(nullptr, (std::string("m") + ext).c_str(), nullptr);
    INFO(ext);
    REQUIRE(f);
    CHECK(avformat_query_codec(f, AV_CODEC_ID_H264, FF_COMPLIANCE_NORMAL) == 1);
  }
  const AVOutputFormat* webm = av_guess_format(nullptr, "m.webm", nullptr);
  REQUIRE(webm);
  CHECK(avformat_query_codec(webm, AV_CODEC_ID_H264, FF_COMPLIANCE_NORMAL) != 1);
}

TEST_CASE("An .mkv movie is a Matroska file that libavformat opens, with every frame written", "[pictures][movie]") {
  const auto dir = test::scratch_dir("mkv");
  const auto path = dir / "m.mkv";
  std::vector<std::uint8_t> rgba(64 * 48 * 4, 0);
  {
    Mp4Encoder enc(path, 64, 48);
    for (int k = 0; k < 17; ++k) {
      std::fill(rgba.begin(), rgba.end(), std::uint8_t(10 * k));
      enc.add_frame(rgba.data());
    }
    enc.finish();
  }
  CHECK(gp::test::mp4_video_frames(path) == 17);
  AVFormatContext* fmt = nullptr;
  REQUIRE(avformat_open_input(&fmt, path.c_str(), nullptr, nullptr) == 0);
  CHECK(std::string(fmt->iformat->name).find("matroska") != std::string::npos);
  avformat_close_input(&fmt);
}

TEST_CASE("A movie whose extension names no container taking H.264 is refused before a frame", "[pictures][movie]") {
  const auto dir = test::scratch_dir("webm");
  CHECK_THROWS_WITH(Mp4Encoder(dir / "m.webm", 64, 48), Catch::Contains("does not take H.264"));
  CHECK_THROWS_WITH(Mp4Encoder(dir / "m.nosuchext", 64, 48), Catch::Contains("no container"));
  CHECK(std::filesystem::is_empty(dir));
}
