// With the renderer: an interrupted run finishes its movie (playable, every
// frame drawn so far), and a resumed run writes the rest to a second movie
// while run.h5 still ends identical to an uninterrupted run's.
#include <catch2/catch.hpp>

#include <csignal>
#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "../mp4_frames.hpp"

#include "child_process.hpp"
#include "h5_compare.hpp"
#include "scenes.hpp"

using namespace gp::test;
namespace fs = std::filesystem;

namespace {


nlohmann::json summary_of(const fs::path& dir) {
  std::ifstream in(dir / "summary.json");
  return nlohmann::json::parse(in);
}

long movie_frames_reported(const nlohmann::json& s) {
  long n = 0;
  for (const auto& o : s["outputs"]) n += o["frames"].get<long>();
  return n;
}

}  // namespace

TEST_CASE("An interrupted run's movie is finished and playable, and resuming writes the rest to a second movie") {
  auto sets = kLattice2D;
  for (const char* s : {"render.movie=m.mp4", "render.size=[320,180]"}) sets.push_back(s);
  const fs::path ref = fresh_dir("movie_ref"), out = fresh_dir("movie_int");
  REQUIRE(run_child({with_sets({"run", "--quiet", "--out", ref.string()}, sets)}).code == 0);
  const long all_frames = gp::test::mp4_video_frames(ref / "m.mp4");
  REQUIRE(all_frames > 10);

  {
    Child c(with_sets({"run", "--quiet", "--out", out.string()}, sets));
    REQUIRE(wait_for_file(out / ".checkpoint.h5", 120));
    c.signal(SIGINT);
    REQUIRE(c.wait() == 130);
  }
  const long first = gp::test::mp4_video_frames(out / "m.mp4");
  INFO("frames before the interruption: " << first << " of " << all_frames);
  CHECK(first > 0);
  CHECK(first < all_frames);
  CHECK(first == movie_frames_reported(summary_of(out)));

  auto r = run_child({{"run", "--quiet", "--resume", out.string()}});
  INFO(r.err);
  REQUIRE(r.code == 0);
  const long step = summary_of(out)["resumed_from_step"].get<long>();
  const fs::path second = out / ("m.resumed-" + std::to_string(step) + ".mp4");
  REQUIRE(fs::exists(second));
  CHECK(gp::test::mp4_video_frames(out / "m.mp4") == first);  // the first movie is kept as it was
  // Together the two movies hold every frame of the uninterrupted run once.
  CHECK(first + gp::test::mp4_video_frames(second) == all_frames);
  CHECK(compare_datasets(ref / "run.h5", out / "run.h5") == "");
}
