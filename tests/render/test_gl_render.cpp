// Rasterised output: colours, size and orientation of real images.
#include <catch2/catch.hpp>

#include <cmath>

#include "colour_map.hpp"
#include "frame_renderer.hpp"
#include "gl_backend.hpp"
#include "png_writer.hpp"
#include "test_util.hpp"

using namespace gp::render;

TEST_CASE("a grain of known kinetic energy renders the colour map's colour at its centre (within 2 per channel)",
          "[gl]") {
  for (double ke : {1e-6, 1e-5, 1e-4, 1e-3, 1e-2}) {
    gp::ColumnSnapshot s;
    s.dimension = 1;
    s.width = 1;
    s.rows = 1;
    s.x = {0};
    s.z = {0.5};
    s.vx = {0};
    s.vz = {-std::sqrt(2 * ke)};  // m = 1: KE = v²/2
    s.mass = {1};
    s.present = {1};
    ViewOptions v = test::bare_view(96, 96);
    v.ke_log10 = {-6, -2};
    const DrawList list = build_draw_list(s, v);
    REQUIRE(list.column.disks.size() == 1);
    const Disk& d = list.column.disks[0];
    const RgbaImage img = render_image(s, v);
    const Rgba want = sample(ColourMapId::Viridis, (std::log10(ke) + 6) / 4);
    INFO("KE " << ke << " at pixel (" << d.centre.x << ", " << d.centre.y << ")");
    CHECK(test::channel_diff(img, static_cast<int>(d.centre.x), static_cast<int>(d.centre.y), want) <= 2);
  }
}

TEST_CASE("images have the requested size and the draw list's top is the PNG's top", "[gl]") {
  const int W = 120, H = 80;
  auto ctx = make_offscreen_context(W, H);
  GlRasteriser raster(*ctx);
  DrawList l;
  l.width = W;
  l.height = H;
  l.background = {0, 0, 0, 255};
  l.overlay.rects.push_back({{0, 0, static_cast<float>(W), 6}, {255, 0, 0, 255}, {}, 0});   // top band: red
  l.overlay.rects.push_back({{0, 0, 6, static_cast<float>(H)}, {0, 0, 255, 255}, {}, 0});   // left band: blue
  RgbaImage img;
  img.width = W;
  img.height = H;
  raster.render(l, img.pixels);
  const auto dir = test::scratch_dir("orientation");
  write_png(dir / "marker.png", img);
  const RgbaImage back = read_png(dir / "marker.png");
  REQUIRE(back.width == W);
  REQUIRE(back.height == H);
  for (int y = 0; y < 6; ++y) CHECK(test::channel_diff(back, W / 2, y, {255, 0, 0, 255}) == 0);
  CHECK(test::channel_diff(back, W / 2, H - 1, {0, 0, 0, 255}) == 0);  // bottom stays background
  CHECK(test::channel_diff(back, 2, H / 2, {0, 0, 255, 255}) == 0);    // left is left
  CHECK(test::channel_diff(back, W - 1, H / 2, {0, 0, 0, 255}) == 0);
}

TEST_CASE("a column frame is right way up: the surface row appears above deeper rows", "[gl]") {
  // A bright grain at the surface, dark ones below: the bright pixels must be near the top.
  gp::ColumnSnapshot s;
  s.dimension = 1;
  s.width = 1;
  s.rows = 4;
  s.x = {0, 0, 0, 0};
  s.z = {0.5, 1.5, 2.5, 3.5};
  s.vx = {0, 0, 0, 0};
  s.vz = {0, 0, 0, -0.1};  // row 3 = surface moves
  s.mass = {1, 1, 1, 1};
  s.present = {1, 1, 1, 1};
  ViewOptions v = test::bare_view(64, 128);
  v.window_rows = 4;
  const RgbaImage img = render_image(s, v);
  const Rgba top = sample(ColourMapId::Viridis, 1.0);
  int bright_y = -1;
  for (int y = 0; y < img.height && bright_y < 0; ++y)
    if (test::channel_diff(img, img.width / 2, y, top) <= 2) bright_y = y;
  REQUIRE(bright_y >= 0);
  CHECK(bright_y < img.height / 4);
}

TEST_CASE("disk edges are anti-aliased: partial coverage gives intermediate colours", "[gl]") {
  for (int samples : {0, 4}) {
    auto ctx = make_offscreen_context(64, 64);
    GlRasteriser raster(*ctx, samples);
    INFO(ctx->describe() << ", samples " << raster.samples());
    if (samples) CHECK(raster.samples() >= 2);  // llvmpipe multisamples when asked
    DrawList l;
    l.width = l.height = 64;
    l.background = {0, 0, 0, 255};
    l.column.disks.push_back({{32.3f, 31.7f}, 20.0f, {255, 255, 255, 255}, {}, 0});
    RgbaImage img;
    img.width = img.height = 64;
    raster.render(l, img.pixels);
    int partial = 0;
    for (int y = 0; y < 64; ++y)
      for (int x = 0; x < 64; ++x)
        if (img.at(x, y)[0] > 20 && img.at(x, y)[0] < 235) ++partial;
    CHECK(partial > 60);   // a soft rim all round (perimeter ≈ 126 px)…
    CHECK(partial < 600);  // …but not a blur
    CHECK(img.at(32, 32)[0] == 255);
    CHECK(img.at(2, 2)[0] == 0);
  }
}
