// Pictures the user controls, end to end (issue 20, deliverables 5 and 6): the render keys'
// ranges, the 1D profiles panel on a real run, the exact frame count, one snapshot by time,
// output paths relative to the output folder, and the movie's container from its extension.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <stb/stb_image.h>

#include "../mp4_frames.hpp"
#include "cli_util.hpp"
#include "frame_sinks.hpp"
#include "run/simulation.hpp"
#include "scene/scene.hpp"
#include "sinks/h5md_reader.hpp"

namespace fs = std::filesystem;

namespace {

using gp::test::png_count;
using gp::test::run;

std::string read_text(const fs::path& p) {
  std::ifstream in(p);
  return {std::istreambuf_iterator<char>(in), {}};
}
fs::path fresh(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("gp_pictures_" + name);
  fs::remove_all(dir);
  return dir;
}
std::vector<unsigned char> pixels(const fs::path& png, int& w, int& h) {
  int comp = 0;
  unsigned char* data = stbi_load(png.c_str(), &w, &h, &comp, 3);
  REQUIRE(data);
  std::vector<unsigned char> out(data, data + std::size_t(w) * h * 3);
  stbi_image_free(data);
  return out;
}

const std::string kSmall1D = "--set column.grains=300 --set run.until_depth=250 --set analysis.fit_from=20 "
                             "--set analysis.fit_to=200 --set render.size=[320,180]";

gp::Scene scene_1d(const std::vector<std::string>& overrides) {
  std::vector<std::string> all = {"column.grains=300", "run.until_depth=250", "analysis.fit_from=20",
                                  "analysis.fit_to=200"};
  all.insert(all.end(), overrides.begin(), overrides.end());
  return gp::parse_scene(gp::default_scene_text(), "pictures.toml", all);
}

std::string error_of(const std::vector<std::string>& overrides) {
  try {
    scene_1d(overrides);
  } catch (const gp::SceneError& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace

TEST_CASE("Out-of-range render keys are refused, each naming its key and the reason", "[pictures]") {
  using Catch::Contains;
  CHECK_THAT(error_of({"render.camera=[80, 40]"}), Contains("key 'render.camera'") && Contains("top < bottom"));
  CHECK_THAT(error_of({"render.camera=[0, 300]"}), Contains("render.camera") && Contains("299"));
  CHECK_THAT(error_of({"render.camera=[1.5, 40]"}), Contains("render.camera") && Contains("whole rows"));
  CHECK_THAT(error_of({"render.camera=\"front\""}), Contains("render.camera") && Contains("\"follow\" or [top, bottom]"));
  CHECK_THAT(error_of({"render.zoom=1.2"}), Contains("key 'render.zoom'") && Contains("[1.5, 1000]"));
  CHECK_THAT(error_of({"render.panels=[\"overview\"]"}), Contains("key 'render.panels'") && Contains("\"window\""));
  CHECK_THAT(error_of({"render.panels=[\"window\", \"graphs\"]"}),
             Contains("render.panels") && Contains("'graphs' is not a panel") && Contains("profiles"));
  CHECK_THAT(error_of({"render.panels=[\"window\", \"window\"]"}), Contains("render.panels") && Contains("twice"));
  CHECK_THAT(error_of({"render.colour_map=\"jet\""}), Contains("key 'render.colour_map'") && Contains("viridis"));
  CHECK_THAT(error_of({"render.frame_count=-1"}), Contains("key 'render.frame_count'"));
  CHECK_THAT(error_of({"render.movie=\"m.webm\""}),
             Contains("key 'render.movie'") && Contains("'.webm'") && Contains(".mp4, .mkv, .mov"));
  CHECK_THAT(error_of({"render.movie=\"movie\""}), Contains("render.movie") && Contains("no extension"));
  CHECK_NOTHROW(scene_1d({"render.movie=\"M.MKV\""}));
}

TEST_CASE("The render keys survive the scene's round trip through TOML", "[pictures]") {
  const gp::Scene s = scene_1d({"render.camera=[10, 60]", "render.zoom=4", "render.panels=[\"profiles\", \"window\"]",
                                "render.colour_map=\"inferno\"", "render.frame_count=12"});
  const gp::Scene back = gp::parse_scene(gp::scene_to_toml(s), "back.toml");
  CHECK_FALSE(back.render.camera.follow);
  CHECK(back.render.camera.top == 10);
  CHECK(back.render.camera.bottom == 60);
  CHECK(back.render.zoom == 4);
  CHECK(back.render.panels == gp::PanelSet{}.with(gp::Panel::Window).with(gp::Panel::Profiles));
  CHECK(back.render.colour_map == gp::ColourMapId::Inferno);
  CHECK(back.render.frame_count == 12);
  const gp::Scene plain = gp::parse_scene(gp::scene_to_toml(scene_1d({})), "plain.toml");
  CHECK(plain.render.camera.follow);
  CHECK_FALSE(plain.render.colour_map.has_value());
  CHECK(plain.render.panels == gp::kDefaultPanels);
}

TEST_CASE("Frame counts above a few thousand, and render.every beside render.frame_count, are warned about",
          "[pictures]") {
  auto warned = [](const gp::Scene& s, const std::string& key) {
    for (const auto& w : s.warnings)
      if (w.find(key) != std::string::npos) return true;
    return false;
  };
  CHECK(warned(scene_1d({"render.frame_count=5000"}), "render.frame_count"));
  CHECK_FALSE(warned(scene_1d({"render.frame_count=300"}), "render.frame_count"));
  CHECK(warned(scene_1d({"render.frame_count=30", "render.every=0.5"}), "render.every"));
}

TEST_CASE("The 1D profiles panel's velocity curve peaks at the depth of the run's pulse front", "[pictures]") {
  gp::Scene scene = scene_1d({"render.panels=[\"window\", \"profiles\"]", "render.camera=[60, 159]"});
  gp::Simulation sim(scene);
  while (sim.front_depth() < 110 && !sim.finished()) sim.advance(20);
  REQUIRE(sim.front_depth() >= 110);
  const gp::ColumnSnapshot snap = sim.snapshot(true);
  const double front = sim.front_track().back().depth;  // the front observable, as run.h5 stores it
  const gp::render::DrawList list = gp::render::build_draw_list(snap, gp::render::view_options(scene.render));
  const gp::render::ProfilePlot* velocity = nullptr;
  for (const auto& p : list.profile_plots)
    if (p.quantity == "velocity") velocity = &p;
  REQUIRE(velocity);
  REQUIRE(velocity->curve.size() >= 100);
  auto peak = velocity->curve.front();
  for (const auto& pt : velocity->curve)
    if (pt.x > peak.x) peak = pt;
  // Rows 60…159 fill the plot's height: depth 59.5 at its top, 159.5 at its bottom.
  const auto& r = velocity->rect;
  const double depth = 59.5 + (peak.y - r.y0) / (r.y1 - r.y0) * 100.0;
  CHECK(std::fabs(depth - front) <= 1.0);
  CHECK(peak.x > velocity->zero_x + 0.9 * (r.x1 - velocity->zero_x) - 3);  // the peak is the plot's full scale
  const std::vector<std::string> quantities = {list.profile_plots[0].quantity, list.profile_plots[1].quantity,
                                               list.profile_plots[2].quantity};
  CHECK(quantities == std::vector<std::string>{"velocity", "kinetic energy", "dynamic force"});
  CHECK(list.profile_plots[2].curve.size() >= 99);  // one point per contact between the rows
}

TEST_CASE("run --movie m.mkv with render.frame_count = 7 writes a Matroska movie of exactly 7 frames into --out",
          "[pictures]") {
  const fs::path out = fresh("mkv");
  REQUIRE(run("run " + kSmall1D + " --set render.frame_count=7 --movie m.mkv --quiet --out " + out.string()) == 0);
  CHECK_FALSE(fs::exists("m.mkv"));  // relative to --out, not to the current folder
  CHECK(gp::test::mp4_video_frames(out / "m.mkv") == 7);
  const auto j = nlohmann::json::parse(read_text(out / "summary.json"));
  CHECK(long(j["outputs"][0]["frames"]) == 7);
}

TEST_CASE("A scene movie whose extension no H.264 container has is refused before the run, naming render.movie",
          "[pictures]") {
  const fs::path out = fresh("webm");
  fs::create_directories(out);
  CHECK(run("run " + kSmall1D + " --movie m.webm --quiet --out " + out.string() + " 2>" + (out / "err").string()) == 2);
  CHECK_THAT(read_text(out / "err"), Catch::Contains("render.movie") && Catch::Contains(".mkv"));
  CHECK_FALSE(fs::exists(out / "run.h5"));
}

TEST_CASE("render --time T --png draws the stored snapshot nearest T, and refuses a T outside the stored times",
          "[pictures]") {
  const fs::path out = fresh("time");
  const std::string fixed = " --set 'render.colour_range=[1e-10, 1e-4]' --set 'render.camera=[0, 119]'";
  REQUIRE(run("run " + kSmall1D + fixed + " --set render.snapshots=true --set render.frame_count=5 --quiet --out " +
              out.string()) == 0);
  std::vector<double> times;
  {
    gp::RunFile rf(out / "run.h5");
    REQUIRE(rf.snapshot_count() == 5);
    double t = 0;
    std::int64_t step = 0;
    std::vector<double> pos, vel;
    for (std::size_t k = 0; k < 5; ++k) rf.read_snapshot(k, t, step, pos, vel), times.push_back(t);
  }
  // A time a little nearer the third snapshot than the second: the third is drawn.
  const double t = times[1] + 0.6 * (times[2] - times[1]);
  const std::string h5 = (out / "run.h5").string();
  REQUIRE(run("render " + h5 + fixed + " --time " + std::to_string(t) + " --png still.png --quiet") == 0);
  REQUIRE(fs::exists(out / "still.png"));  // relative to the run file's folder
  REQUIRE(run("render " + h5 + fixed + " --frames all --quiet") == 0);
  int w1 = 0, h1 = 0, w2 = 0, h2 = 0;
  CHECK(pixels(out / "still.png", w1, h1) == pixels(out / "all" / "frame_000002.png", w2, h2));
  CHECK(w1 == 320);

  const fs::path err = out / "err";
  CHECK(run("render " + h5 + " --time " + std::to_string(times[4] * 2 + 1) + " --png late.png 2>" + err.string()) != 0);
  CHECK_THAT(read_text(err), Catch::Contains("--time") && Catch::Contains("outside") && Catch::Contains("(5 stored)"));
  CHECK_FALSE(fs::exists(out / "late.png"));

  SECTION("render.frame_count picks that many of the stored snapshots, and no more than are stored") {
    REQUIRE(run("render " + h5 + " --frames three --set render.frame_count=3 --quiet") == 0);
    CHECK(png_count(out / "three") == 3);
    CHECK(run("render " + h5 + " --frames nine --set render.frame_count=9 --quiet 2>" + err.string()) == 2);
    CHECK_THAT(read_text(err), Catch::Contains("render.frame_count") && Catch::Contains("5 snapshots"));
  }
}

TEST_CASE("A run whose render.every draws more than a few thousand frames is warned about, and honoured", "[pictures]") {
  const fs::path out = fresh("many");
  fs::create_directories(out);
  // A snapshot every step of a 300-grain chain (a few thousand, a few MB), no pictures drawn.
  REQUIRE(run("run " + kSmall1D + " --set integrator.dt=0.002 --set render.every=0.002 --set render.snapshots=true --out " +
              out.string() + " >/dev/null 2>" + (out / "err").string()) == 0);
  CHECK_THAT(read_text(out / "err"), Catch::Contains("render.every") && Catch::Contains("frames expected"));
  const double t_end = nlohmann::json::parse(read_text(out / "summary.json"))["time"];
  CHECK(long(gp::RunFile(out / "run.h5").snapshot_count()) == std::lround(t_end / 0.002) + 1);  // t = 0 and every step
  CHECK(t_end / 0.002 > double(gp::kManyFrames));
}
