// The grainpulse program end to end: a run with a movie and stored snapshots,
// then re-rendering those snapshots with another colouring, without re-simulating.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <stb/stb_image.h>

#include "../mp4_frames.hpp"
#include "cli_util.hpp"

namespace fs = std::filesystem;

namespace {
using gp::test::png_count;
using gp::test::run;
// The colour bar's part of a frame (bar, tick labels, title): right of x0, below the header.
std::vector<unsigned char> colour_bar_pixels(const fs::path& png, int x0, int y0) {
  int w = 0, h = 0, comp = 0;
  unsigned char* data = stbi_load(png.c_str(), &w, &h, &comp, 3);
  REQUIRE(data);
  std::vector<unsigned char> out;
  for (int y = y0; y < h; ++y) out.insert(out.end(), data + (y * w + x0) * 3, data + (y * w + w) * 3);
  stbi_image_free(data);
  return out;
}
const std::string kSmall2D =
    "--set column.dimension=2 --set column.grains=200 --set run.until_depth=150 --set analysis.fit_from=20 "
    "--set analysis.fit_to=100 --set render.size=[320,180] --set render.every=0.25";
}  // namespace

TEST_CASE("run --movie writes a playable MP4 with one frame per render.every, and stores snapshots only when asked") {
  fs::path out = fs::temp_directory_path() / "gp_cli_movie";
  fs::remove_all(out);
  REQUIRE(run("run " + kSmall2D + " --set render.snapshots=true --movie " + (out / "m.mp4").string() + " --quiet --out " +
              out.string()) == 0);
  std::ifstream in(out / "summary.json");
  auto j = nlohmann::json::parse(in);
  REQUIRE(j["outputs"].size() == 1);
  const long frames = j["outputs"][0]["frames"];
  // Frames at t = 0, 0.25, 0.5, … up to the end of the run.
  const double t_end = j["time"];
  CHECK(frames == long(t_end / 0.25) + 1);
  CHECK(gp::test::mp4_video_frames(out / "m.mp4") == frames);

  SECTION("render re-draws the stored snapshots with another colouring") {
    fs::path fr = out / "again";
    REQUIRE(run("render " + (out / "run.h5").string() + " --frames " + fr.string() +
                " --set render.colour=force_dynamic --quiet") == 0);
    CHECK(long(png_count(fr)) == frames);
  }
  SECTION("render with the run's range (a first pass over the snapshots) keeps one colour bar in every frame") {
    auto bar_of = [&](const std::string& range, const char* frame) {
      const fs::path fr = out / ("range_" + range);
      REQUIRE(run("render " + (out / "run.h5").string() + " --frames " + fr.string() +
                  " --set 'render.colour_range=\"" + range + "\"' --quiet") == 0);
      return colour_bar_pixels(fr / frame, 248, 50);  // 320×180: the close-up ends at x = 243, the bar starts at 253
    };
    const std::string second = "frame_000002.png", last = "frame_" + std::string(6 - std::to_string(frames - 1).size(), '0') +
                                                           std::to_string(frames - 1) + ".png";
    CHECK(bar_of("run", second.c_str()) == bar_of("run", last.c_str()));
    CHECK(bar_of("frame", second.c_str()) != bar_of("frame", last.c_str()));  // the pulse's peak did change
  }
  SECTION("render refuses to change physics keys") {
    CHECK(run("render " + (out / "run.h5").string() + " --frames " + (out / "x").string() +
              " --set physics.n=3 --quiet 2>/dev/null") != 0);
  }
}

TEST_CASE("render refuses a run without snapshots and a file that is not a grainpulse run") {
  fs::path out = fs::temp_directory_path() / "gp_cli_nosnap";
  fs::remove_all(out);
  REQUIRE(run("run " + kSmall2D + " --quiet --out " + out.string()) == 0);
  CHECK(run("render " + (out / "run.h5").string() + " --frames " + (out / "f").string() + " 2>/dev/null") == 2);
  std::ofstream(out / "junk.h5") << "not hdf5";
  CHECK(run("render " + (out / "junk.h5").string() + " --frames " + (out / "f").string() + " 2>/dev/null") == 2);
}

TEST_CASE("run of a small 3D column with render.movie and render.frames writes a playable MP4 and PNG frames of the "
          "requested size") {
  const fs::path out = fs::temp_directory_path() / "gp_cli_movie_3d";
  fs::remove_all(out);
  const std::string small_3d =
      "--set column.dimension=3 --set column.width=4 --set column.breadth=4 --set column.grains=120 "
      "--set run.until_depth=80 --set analysis.fit_from=10 --set analysis.fit_to=60 --set render.size=[320,180] "
      "--set render.every=0.25 --set 'render.movie=\"m.mp4\"' --set 'render.frames=\"frames\"'";
  REQUIRE(run("run " + small_3d + " --quiet --out " + out.string()) == 0);
  std::ifstream in(out / "summary.json");
  auto j = nlohmann::json::parse(in);
  REQUIRE(j["outputs"].size() == 2);
  const double t_end = j["time"];
  const long frames = long(t_end / 0.25) + 1;  // t = 0, 0.25, … up to the end of the run
  for (const auto& o : j["outputs"]) CHECK(long(o["frames"]) == frames);
  CHECK(gp::test::mp4_video_frames(out / "m.mp4") == frames);
  REQUIRE(long(png_count(out / "frames")) == frames);
  // A middle frame: 320×180, and its close-up is not blank (320×180 with a 4-wide column: the close-up spans
  // x ≈ 188…243, y ≈ 40…165).
  int w = 0, h = 0, comp = 0;
  unsigned char* data = stbi_load((out / "frames" / "frame_000002.png").c_str(), &w, &h, &comp, 3);
  REQUIRE(data);
  CHECK(w == 320);
  CHECK(h == 180);
  std::vector<int> distinct(1 << 15, 0);
  for (int y = 50; y < 155; ++y)
    for (int x = 195; x < 236; ++x) {
      const unsigned char* p = data + 3 * (y * w + x);
      distinct[(p[0] >> 3) << 10 | (p[1] >> 3) << 5 | (p[2] >> 3)] = 1;
    }
  stbi_image_free(data);
  int colours = 0;
  for (int c : distinct) colours += c;
  CHECK(colours > 30);  // shaded spheres in several colours, not one flat panel
}

// Issue 20: a frame drawn during the run and the same frame re-drawn by `grainpulse render` from
// run.h5 showed different c and c/c0 (57.3 / 0.994 against 57.68 / 1.001). Both now read the front
// track up to the frame's time through one function, c0 at the depth c is read at; with the same
// fixed colour range every re-drawn frame is the run's own, pixel for pixel — header text included.
TEST_CASE("A frame re-rendered from run.h5 is the frame the run drew, pixel for pixel, its c and c/c0 included") {
  const fs::path out = fs::temp_directory_path() / "gp_cli_same_frame";
  fs::remove_all(out);
  const std::string fixed = " --set 'render.colour_range=[1e-10, 1e-4]'";
  REQUIRE(run("run " + kSmall2D + fixed + " --set render.snapshots=true --set 'render.frames=\"live\"' --quiet --out " +
              out.string()) == 0);
  REQUIRE(run("render " + (out / "run.h5").string() + fixed + " --frames " + (out / "again").string() + " --quiet") == 0);
  const std::size_t n = png_count(out / "live");
  REQUIRE(n > 10);
  REQUIRE(png_count(out / "again") == n);
  std::size_t differing = 0;
  for (std::size_t k = 0; k < n; ++k) {
    char name[32];
    std::snprintf(name, sizeof name, "frame_%06zu.png", k);
    int w1 = 0, h1 = 0, w2 = 0, h2 = 0, c = 0;
    unsigned char* a = stbi_load((out / "live" / name).c_str(), &w1, &h1, &c, 3);
    unsigned char* b = stbi_load((out / "again" / name).c_str(), &w2, &h2, &c, 3);
    REQUIRE(a);
    REQUIRE(b);
    REQUIRE(w1 == w2);
    REQUIRE(h1 == h2);
    differing += std::equal(a, a + 3 * w1 * h1, b) ? 0 : 1;
    stbi_image_free(a), stbi_image_free(b);
  }
  CHECK(differing == 0);
}
