// The lean `grainpulse` front (src/cli/front.cpp): it loads only the core's libraries, runs
// what draws nothing itself, and hands everything else to grainpulse-pictures unchanged.
#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <memory>
#include <regex>
#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "process.hpp"
#include "skip.hpp"

using namespace gp::test;
using Catch::Matchers::Contains;
namespace fs = std::filesystem;

namespace {

// The shared libraries a program loads (ldd: its needed list and theirs) that belong to the
// drawing, encoding, plotting, UI or MPI stacks, by soname.
std::set<std::string> picture_libraries(const std::string& program) {
  const auto r = run_process({"/usr/bin/env", "ldd", program});
  REQUIRE(r.code == 0);
  static const std::regex offending(
      R"(^\s*(lib(OSMesa|LLVM|av(codec|format|util|device|filter)|sw(scale|resample)|plplot|cairo|imgui|glfw|GL|mpi|open-pal|open-rte|png16)[^ ]*))",
      std::regex::multiline);
  std::set<std::string> found;
  for (auto it = std::sregex_iterator(r.out.begin(), r.out.end(), offending); it != std::sregex_iterator(); ++it)
    found.insert((*it)[1]);
  return found;
}

void replace_all(std::string& s, const std::string& from, const std::string& to) {
  for (std::size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size())) s.replace(at, from.size(), to);
}

int png_count(const fs::path& dir) {
  int n = 0;
  std::error_code ec;
  for (auto& e : fs::directory_iterator(dir, ec)) n += e.path().extension() == ".png";
  return n;
}

// `run` of a 2D column of 200 rows, a frame every 0.25 time units: a fraction of a second.
const std::vector<std::string> kSmall2DRun = {
    "run",
    "--set", "column.dimension=2",    "--set", "column.grains=200",       "--set", "run.until_depth=150",
    "--set", "analysis.fit_from=20",  "--set", "analysis.fit_to=100",     "--set", "render.size=[320,180]",
    "--set", "render.every=0.25"};

std::vector<std::string> with(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

// The frames a run of `dir` wrote by its summary: t = 0, 0.25, … up to the end of the run.
int expected_frames(const fs::path& dir) {
  const auto summary = nlohmann::json::parse(read_file(dir / "summary.json"));
  return int(summary["time"].get<double>() / 0.25) + 1;
}

// A sweep of two such columns, each run writing PNG frames into its own folder.
const std::string kFramesSweep = R"([column]
dimension = 2
grains = 200

[run]
until_depth = 150

[analysis]
fit_from = 20
fit_to = 100

[render]
size = [320, 180]
every = 0.25
frames = "frames"

[sweep]
impulse.velocity = [0.01, 0.02]
)";

}  // namespace

TEST_CASE("The lean front loads no OSMesa, LLVM, libav, PLplot, cairo, ImGui or MPI library, and the same scan finds "
          "them in grainpulse-pictures") {
  const auto front = picture_libraries(GP_BINARY);
  std::string named;
  for (const auto& l : front) named += " " + l;
  INFO("the front loads:" << named);
  CHECK(front.empty());
  // The scan is not blind: the full program's figures link PLplot in every build.
  const auto full = picture_libraries(GP_PICTURES_BINARY);
  CHECK(std::any_of(full.begin(), full.end(), [](const std::string& l) { return l.rfind("libplplot", 0) == 0; }));
}

TEST_CASE("keys, scene, --help and usage errors read the same through the front as from grainpulse-pictures") {
  const std::vector<std::vector<std::string>> commands = {
      {"keys"}, {"scene"}, {"--help"}, {"run", "--help"}, {"sweep", "--help"}, {"figures", "--help"},
      {"run", "--bogus"}, {"bogus"}, {}, {"run", "/nonexistent/scene.toml"}, {"run", "--set", "physics.nn=3"}};
  for (const auto& args : commands) {
    std::string line;
    for (const auto& a : args) line += " " + a;
    INFO("grainpulse" << line);
    auto front = run_process(with({GP_BINARY}, args));
    auto full = run_process(with({GP_PICTURES_BINARY}, args));
    // Usage lines name the program as it was started.
    for (auto* s : {&front.out, &front.err}) replace_all(*s, GP_BINARY, "PROGRAM");
    for (auto* s : {&full.out, &full.err}) replace_all(*s, GP_PICTURES_BINARY, "PROGRAM");
    CHECK(front.code == full.code);
    CHECK(front.out == full.out);
    CHECK(front.err == full.err);
  }
}

TEST_CASE("A run asking for PNG frames through the front writes one frame per render.every") {
#ifndef GP_HAVE_RENDER
  GP_SKIP("this build has no renderer (grainpulse_render)");
#endif
  const fs::path d = fresh_dir("front_frames");
  // --frames, and render.frames in the scene (a path relative to --out): both are pictures.
  const auto a = grainpulse(with(kSmall2DRun, {"--frames", (d / "a-frames").string(), "--quiet", "--out", (d / "a").string()}));
  REQUIRE(a.code == 0);
  CHECK(png_count(d / "a-frames") == expected_frames(d / "a"));
  const auto b = grainpulse(with(kSmall2DRun, {"--set", "render.frames=\"frames\"", "--quiet", "--out", (d / "b").string()}));
  REQUIRE(b.code == 0);
  CHECK(png_count(d / "b/frames") == expected_frames(d / "b"));
}

TEST_CASE("A sweep whose runs write frames runs through the front, each run writing its frames") {
#ifndef GP_HAVE_RENDER
  GP_SKIP("this build has no renderer (grainpulse_render)");
#endif
  const fs::path d = fresh_dir("front_sweep");
  write_file(d / "sweep.toml", kFramesSweep);
  const auto r = grainpulse({"sweep", (d / "sweep.toml").string(), "--out", (d / "out").string(), "--quiet"});
  INFO(r.err);
  REQUIRE(r.code == 0);
  int runs = 0;
  for (const auto& e : fs::directory_iterator(d / "out/runs")) {
    INFO(e.path());
    CHECK(png_count(e.path() / "frames") == expected_frames(e.path()));
    ++runs;
  }
  CHECK(runs == 2);
}

TEST_CASE("Alone, without grainpulse-pictures beside it, the front runs, sweeps and lists keys itself, and refuses "
          "what draws naming the missing program") {
  const fs::path d = fresh_dir("front_alone");
  fs::copy_file(GP_BINARY, d / "grainpulse");
  const std::string alone = (d / "grainpulse").string();
  CHECK(run_process({alone, "keys"}).code == 0);
  const auto plain = run_process({alone, "run", "--set", "column.grains=300", "--quiet", "--out", (d / "plain").string()});
  INFO(plain.err);
  CHECK(plain.code == 0);
  CHECK(fs::exists(d / "plain/summary.json"));
  write_file(d / "sweep.toml", "[column]\ngrains = 300\n\n[sweep]\nphysics.n = [2.5, 3]\n");
  CHECK(run_process({alone, "sweep", (d / "sweep.toml").string(), "--quiet", "--out", (d / "sweep").string()}).code == 0);
  CHECK(fs::exists(d / "sweep/sweep.csv"));

  const auto frames = run_process({alone, "run", "--set", "column.grains=300", "--frames", (d / "f").string(), "--out", (d / "f-run").string()});
  CHECK(frames.code == 1);
  CHECK_THAT(frames.err, Contains("needs grainpulse-pictures") && Contains((d / "grainpulse-pictures").string()));
  CHECK_FALSE(fs::exists(d / "f-run"));  // refused before anything was written
  write_file(d / "frames-sweep.toml", kFramesSweep);
  const auto sweep = run_process({alone, "sweep", (d / "frames-sweep.toml").string(), "--out", (d / "fs").string()});
  CHECK(sweep.code == 1);
  CHECK_THAT(sweep.err, Contains("needs grainpulse-pictures"));
  CHECK(run_process({alone, "figures", "--quick", "--out", (d / "figs").string()}).code == 1);
}
