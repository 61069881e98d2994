// Looks at the screenshots the scripted panel wrote: the panel's own colours
// where the panel stands, a drawn column beside it, the red message where the
// panel reports a refused value. The app writes each screenshot's layout
// (panel, column and widget rectangles) beside it as NAME.layout.json.
#include <catch2/catch.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>

#include <nlohmann/json.hpp>

#include "image.hpp"
#include "png_writer.hpp"

namespace fs = std::filesystem;
using gp::render::RgbaImage;

namespace {

fs::path out_dir() {
  const char* d = std::getenv("GP_UI_OUT");
  return d ? fs::path(d) : fs::path("ui_out");
}

struct Shot {
  RgbaImage image;
  nlohmann::json layout;
};

Shot load(const std::string& name) {
  const fs::path png = out_dir() / (name + ".png"), json = out_dir() / (name + ".layout.json");
  INFO("screenshot " << png << " (written by the ui_script_* tests)");
  REQUIRE(fs::exists(png));
  REQUIRE(fs::exists(json));
  Shot s;
  s.image = gp::render::read_png(png);
  std::ifstream(json) >> s.layout;
  return s;
}

struct Box {
  int x0, y0, x1, y1;
};
Box widget(const Shot& s, const std::string& label) {
  INFO("widget " << label);
  REQUIRE(s.layout["widgets"].contains(label));
  auto r = s.layout["widgets"][label]["rect"];
  return {int(r[0].get<double>()), int(r[1].get<double>()), int(r[2].get<double>()), int(r[3].get<double>())};
}

// Fraction of pixels in the box for which pred(r, g, b) holds.
template <class Pred>
double fraction(const RgbaImage& im, Box b, Pred pred) {
  long n = 0, hit = 0;
  for (int y = std::max(0, b.y0); y < std::min(im.height, b.y1); ++y)
    for (int x = std::max(0, b.x0); x < std::min(im.width, b.x1); ++x) {
      const auto* p = im.at(x, y);
      ++n;
      hit += pred(p[0], p[1], p[2]) ? 1 : 0;
    }
  return n ? double(hit) / n : 0.0;
}

bool near(int a, int b, int tol = 2) { return std::abs(a - b) <= tol; }

}  // namespace

TEST_CASE("screenshot: the panel and the column stand side by side", "[ui][screenshot]") {
  Shot s = load("voids_run");
  const auto& L = s.layout;
  REQUIRE(s.image.width == L["size"][0].get<int>());
  REQUIRE(s.image.height == L["size"][1].get<int>());
  const int pw = L["panel"][2], W = s.image.width, H = s.image.height;
  const int bg[3] = {L["panel_background"][0], L["panel_background"][1], L["panel_background"][2]};

  // The panel's left margin (inside the window padding, below the title bar) is its background colour.
  const double panel_bg = fraction(s.image, {1, 30, 6, H - 4}, [&](int r, int g, int b) {
    return near(r, bg[0]) && near(g, bg[1]) && near(b, bg[2]);
  });
  CHECK(panel_bg > 0.98);
  // And the panel's background does not spill into the column.
  const double column_has_panel_bg = fraction(s.image, {pw + 2, 0, W, H}, [&](int r, int g, int b) {
    return near(r, bg[0], 0) && near(g, bg[1], 0) && near(b, bg[2], 0);
  });
  CHECK(column_has_panel_bg < 0.05);

  // The Run button is drawn in ImGui's blue button colours (hovered or not).
  const double blue = fraction(s.image, widget(s, "Run"), [](int r, int g, int b) { return b > r + 40 && b > 90; });
  CHECK(blue > 0.5);

  // The column picture: many pixels away from the renderer's near-black
  // background, in many colours (grains coloured by kinetic energy, labels).
  const Box column{pw, 0, W, H};
  const double drawn = fraction(s.image, column, [](int r, int g, int b) { return r + g + b > 3 * 40; });
  CHECK(drawn > 0.02);
  std::set<int> colours;
  for (int y = 0; y < H; y += 2)
    for (int x = pw; x < W; x += 2) {
      const auto* p = s.image.at(x, y);
      colours.insert((p[0] >> 3) << 10 | (p[1] >> 3) << 5 | (p[2] >> 3));
    }
  CHECK(colours.size() > 50);
}

TEST_CASE("screenshot: a refused value is shown in red", "[ui][screenshot]") {
  Shot s = load("invalid_values");
  const double red = fraction(s.image, widget(s, "error"), [](int r, int g, int b) { return r > 180 && g < 140 && b < 140; });
  CHECK(red > 0.01);
  // No simulation was built: the column area shows the empty-column message only.
  const int pw = s.layout["panel"][2];
  const double drawn = fraction(s.image, {pw, 0, s.image.width, s.image.height},
                                [](int r, int g, int b) { return r + g + b > 3 * 40; });
  CHECK(drawn < 0.02);
}

TEST_CASE("movie: record start/stop wrote an MP4", "[ui][movie]") {
  const fs::path mp4 = out_dir() / "voids_run.mp4";
  INFO(mp4);
  REQUIRE(fs::exists(mp4));
  CHECK(fs::file_size(mp4) > 10000);
  CHECK_FALSE(fs::exists(out_dir() / "voids_run.mp4.tmp"));
}
