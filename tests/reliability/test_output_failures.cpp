// Each output fails alone (issue 20, deliverable 1): when the movie or the PNG frames cannot be
// written, the run still ends with a complete run.h5 and summary.json, the other picture output is
// complete, the summary names what failed and why, and the exit code says something failed.
// (run.h5 failing alone: tests/reliability/test_bad_input.cpp, "A full disk under run.h5 …".)
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "../mp4_frames.hpp"

#include "child_process.hpp"
#include "h5_compare.hpp"
#include "scenes.hpp"
#include "sinks/run_file.hpp"

using namespace gp::test;
using Catch::Matchers::Contains;
namespace fs = std::filesystem;

namespace {

// A 500-grain chain to depth 450 with a 320×180 movie and PNG frames: run.h5 ≈ 420 kB, the movie
// ≈ 790 kB, a frame ≈ 10 kB (measured).
std::vector<std::string> run_args(const fs::path& out) {
  return with_sets({"run", "--quiet", "--out", out.string()},
                   {"column.grains=500", "run.until_depth=450", "analysis.fit_to=300", "render.movie=m.mp4", "render.frames=fr",
                    "render.size=[320,180]"});
}


long png_files(const fs::path& dir) {
  long n = 0;
  for (const auto& e : fs::directory_iterator(dir)) n += e.path().extension() == ".png";
  return n;
}

nlohmann::json output_of(const nlohmann::json& summary, const std::string& kind) {
  for (const auto& o : summary["outputs"])
    if (o["kind"] == kind) return o;
  FAIL("summary.json has no " << kind << " output");
  return {};
}

}  // namespace

TEST_CASE("A PNG frame that cannot be written stops the frames alone: the movie, run.h5 and summary.json are complete, and the summary says which frame failed") {
  const fs::path ref = fresh_dir("fail_alone_ref"), out = fresh_dir("fail_alone_png");
  REQUIRE(run_child({run_args(ref)}).code == 0);
  // Frame 5's temporary name is taken by a folder: writing it fails (EISDIR), as an unwritable file would.
  fs::create_directories(out / "fr" / "frame_000005.png.tmp" / "x");
  const auto r = run_child({run_args(out)});
  INFO(r.err);
  CHECK(r.code == 1);
  CHECK_THAT(r.err, Contains("the PNG frames in") && Contains("frame_000005.png") && Contains("the other outputs are complete"));
  std::ifstream in(out / "summary.json");
  const auto s = nlohmann::json::parse(in);
  CHECK(s["status"] == "completed");
  REQUIRE(s["output_errors"].size() == 1);
  CHECK_THAT(s["output_errors"][0]["error"].get<std::string>(), Contains("frame_000005.png"));
  CHECK_THAT(output_of(s, "png")["error"].get<std::string>(), Contains("Is a directory"));
  // Frames 0–4, written before the failure, are kept; frame 5 is not there. (Frames the encoder
  // pool had in hand beside frame 5 may also be written: it encodes several at once.)
  for (int k = 0; k < 5; ++k) CHECK(fs::exists(out / "fr" / ("frame_00000" + std::to_string(k) + ".png")));
  CHECK_FALSE(fs::exists(out / "fr" / "frame_000005.png"));
  CHECK(png_files(out / "fr") < png_files(ref / "fr"));
  // The movie has every frame of the run without failures.
  const long all = gp::test::mp4_video_frames(ref / "m.mp4");
  REQUIRE(all > 100);
  CHECK(gp::test::mp4_video_frames(out / "m.mp4") == all);
  CHECK_FALSE(output_of(s, "mp4").contains("error"));
  // run.h5 is complete and ends where the reference ends.
  CHECK_NOTHROW(gp::validate_run_file(out / "run.h5"));
  CHECK(stored_state_hash(out / "run.h5") == stored_state_hash(ref / "run.h5"));
}

TEST_CASE("A full disk under the movie stops the movie alone, leaving no half-written movie, while the frames, run.h5 and summary.json are complete") {
  const fs::path ref = fresh_dir("fail_alone_ref2"), out = fresh_dir("fail_alone_mp4");
  REQUIRE(run_child({run_args(ref)}).code == 0);
  const auto movie_bytes = fs::file_size(ref / "m.mp4"), h5_bytes = fs::file_size(ref / "run.h5");
  // A file-size limit between run.h5's size and the movie's: only the movie reaches it.
  REQUIRE(h5_bytes + 100000 < movie_bytes);
  ChildOptions o{run_args(out)};
  o.file_limit = (h5_bytes + movie_bytes) / 2;
  const auto r = run_child(o);
  INFO(r.err);
  CHECK(r.code == 1);
  CHECK_THAT(r.err, Contains("the movie") && Contains("m.mp4") && Contains("the other outputs are complete"));
  std::ifstream in(out / "summary.json");
  const auto s = nlohmann::json::parse(in);
  CHECK(s["status"] == "completed");
  REQUIRE(s["output_errors"].size() == 1);
  CHECK(output_of(s, "mp4").contains("error"));
  CHECK_FALSE(output_of(s, "png").contains("error"));
  CHECK(png_files(out / "fr") == png_files(ref / "fr"));
  CHECK_NOTHROW(gp::validate_run_file(out / "run.h5"));
  CHECK(stored_state_hash(out / "run.h5") == stored_state_hash(ref / "run.h5"));
  // An MP4 whose trailer could not be written does not play: it is not left behind under its name.
  CHECK_FALSE(fs::exists(out / "m.mp4"));
}
