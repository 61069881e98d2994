// Interruption and resume, tested on real child processes: a signal stops the
// run at a step boundary with valid outputs, and --resume ends with the same
// results as a run that was never interrupted.
#include <catch2/catch.hpp>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <thread>

#include <nlohmann/json.hpp>

#include "child_process.hpp"
#include "h5_compare.hpp"
#include "scenes.hpp"
#include "skip.hpp"
#include "sinks/run_file.hpp"

using namespace gp;
using namespace gp::test;
using Catch::Matchers::Contains;
namespace fs = std::filesystem;

namespace {

nlohmann::json summary_of(const fs::path& dir) {
  std::ifstream in(dir / "summary.json");
  REQUIRE(in);
  return nlohmann::json::parse(in);
}

Finished run_scene(const fs::path& out, const std::vector<std::string>& sets, std::vector<std::string> extra = {}) {
  std::vector<std::string> args = {"run", "--quiet", "--out", out.string()};
  args.insert(args.end(), extra.begin(), extra.end());
  return run_child({with_sets(args, sets)});
}

// Starts a run and sends `sig` once it is stepping (its first periodic checkpoint exists).
int interrupt_run(const fs::path& out, const std::vector<std::string>& sets, int sig, std::string* err = nullptr) {
  Child c(with_sets({"run", "--quiet", "--out", out.string()}, sets));
  REQUIRE(wait_for_file(out / ".checkpoint.h5", 120));
  c.signal(sig);
  const int code = c.wait();
  if (err) *err = c.err();
  return code;
}

void require_same_results(const fs::path& reference, const fs::path& resumed) {
  CHECK(summary_of(resumed)["status"] == "completed");
  CHECK(summary_of(resumed)["state_hash"] == summary_of(reference)["state_hash"]);
  CHECK(stored_state_hash(resumed / "run.h5") == stored_state_hash(reference / "run.h5"));
  CHECK(compare_datasets(reference / "run.h5", resumed / "run.h5") == "");
  CHECK(summary_of(resumed)["slope"] == summary_of(reference)["slope"]);
}

}  // namespace

TEST_CASE("SIGINT stops a run at a step boundary, leaving a valid run.h5 and summary.json marked interrupted") {
  const fs::path out = fresh_dir("sigint");
  std::string err;
  const int code = interrupt_run(out, kChain1D, SIGINT, &err);
  CHECK(code == 130);
  CHECK_THAT(err, Contains("interrupted at step") && Contains("--resume"));
  auto s = summary_of(out);
  CHECK(s["status"] == "interrupted");
  CHECK(s["interrupted_by"] == "Interrupt");
  CHECK(s["steps"].get<long>() > 0);
  CHECK_FALSE(fs::exists(out / ".run.h5.tmp"));
  CHECK_FALSE(fs::exists(out / ".checkpoint.h5"));  // superseded by the checkpoint in run.h5
  RunFileInfo info = validate_run_file(out / "run.h5");  // throws on any structural problem
  CHECK(info.status == "interrupted");
  CHECK(info.has_checkpoint);
  CHECK(root_string_attr(out / "run.h5", "status") == "interrupted");
  // The checkpoint is exactly where the run stopped.
  auto ck = read_run_checkpoint(out / "run.h5");
  REQUIRE(ck);
  CHECK(ck->checkpoint.state.step == s["steps"].get<long>());
}

TEST_CASE("Resuming after SIGINT ends with the bit-identical final state and datasets of an uninterrupted 1D run") {
  const fs::path ref = fresh_dir("ref1d"), out = fresh_dir("resume1d");
  REQUIRE(run_scene(ref, kChain1D).code == 0);
  REQUIRE(interrupt_run(out, kChain1D, SIGINT) == 130);
  const long stopped = summary_of(out)["steps"].get<long>();
  CHECK(stopped < summary_of(ref)["steps"].get<long>());
  const double stepped_before = summary_of(out)["wall_step_s"].get<double>();
  auto r = run_child({{"run", "--quiet", "--resume", out.string()}});
  INFO(r.err);
  REQUIRE(r.code == 0);
  const auto s = summary_of(out);
  CHECK(s["resumed_from_step"].get<long>() == stopped);
  // The cost after a resume: the stepping before it, as the interrupted run's summary said, apart
  // from this process's own, which fits inside this process's wall time.
  CHECK(s["wall_step_s_before_resume"].get<double>() == stepped_before);
  CHECK(s["wall_step_s"].get<double>() - s["wall_step_s_before_resume"].get<double>() <= s["wall_s"].get<double>());
  require_same_results(ref, out);
}

TEST_CASE("Resuming after SIGTERM continues a 2D Gear3 run with snapshots to the same results") {
  const fs::path ref = fresh_dir("ref2d"), out = fresh_dir("resume2d");
  REQUIRE(run_scene(ref, kLattice2D).code == 0);
  REQUIRE(interrupt_run(out, kLattice2D, SIGTERM) == 143);
  CHECK(summary_of(out)["status"] == "interrupted");
  auto r = run_child({{"run", "--quiet", "--resume", out.string()}});
  INFO(r.err);
  REQUIRE(r.code == 0);
  require_same_results(ref, out);
  CHECK(validate_run_file(out / "run.h5").snapshot_frames == validate_run_file(ref / "run.h5").snapshot_frames);
}

// Kills a run outright once its first periodic checkpoint exists, then resumes it.
void kill_and_resume(const fs::path& out, const std::vector<std::string>& sets) {
  {
    Child c(with_sets({"run", "--quiet", "--out", out.string()}, sets));
    REQUIRE(wait_for_file(out / ".checkpoint.h5", 120));
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    c.signal(SIGKILL);
    REQUIRE(c.wait() == 128 + SIGKILL);
  }
  REQUIRE_FALSE(fs::exists(out / "run.h5"));  // nothing half-written appears under the real name
  REQUIRE(fs::exists(out / ".checkpoint.h5"));
  auto r = run_child({{"run", "--quiet", "--resume", out.string()}});
  INFO(r.err);
  REQUIRE(r.code == 0);
  CHECK(summary_of(out)["resumed_from_step"].get<long>() > 0);
  CHECK_FALSE(summary_of(out).contains("snapshot_frames_lost"));
  for (const char* leftover : {".checkpoint.h5", ".run.h5.tmp", ".run.h5.resume"}) CHECK_FALSE(fs::exists(out / leftover));
}

TEST_CASE("A 1D run killed outright (SIGKILL) resumes from its periodic checkpoint to the same results") {
  const fs::path ref = fresh_dir("refkill"), out = fresh_dir("kill");
  REQUIRE(run_scene(ref, kChain1D).code == 0);
  kill_and_resume(out, kChain1D);
  require_same_results(ref, out);
}

TEST_CASE("A 2D run with snapshots killed outright resumes with its earlier frames to the same results") {
  const fs::path ref = fresh_dir("refkill2d"), out = fresh_dir("kill2d");
  REQUIRE(run_scene(ref, kLattice2D).code == 0);
  kill_and_resume(out, kLattice2D);
  require_same_results(ref, out);
}

TEST_CASE("A run interrupted twice and resumed twice still ends with the uninterrupted results") {
  const fs::path ref = fresh_dir("reftwice"), out = fresh_dir("twice");
  REQUIRE(run_scene(ref, kChain1D).code == 0);
  REQUIRE(interrupt_run(out, kChain1D, SIGINT) == 130);
  const long first = summary_of(out)["steps"].get<long>();
  int second_code = -1;
  {
    Child c(ChildOptions({"run", "--quiet", "--resume", out.string()}));
    REQUIRE(wait_for_file(out / ".checkpoint.h5", 120));
    c.signal(SIGINT);
    second_code = c.wait();
    REQUIRE((second_code == 130 || second_code == 0));  // a fast machine may finish first
  }
  // Finished before the second signal, the run was interrupted once, which the tests above cover.
  if (second_code == 0) GP_SKIP("the resumed run completed before the second SIGINT arrived: not interrupted twice");
  CHECK(summary_of(out)["status"] == "interrupted");
  CHECK(summary_of(out)["steps"].get<long>() > first);
  REQUIRE(run_child({{"run", "--quiet", "--resume", out.string()}}).code == 0);
  require_same_results(ref, out);
}

TEST_CASE("A second signal leaves at once without writing run.h5") {
  const fs::path out = fresh_dir("twosignals");
  Child c(with_sets({"run", "--quiet", "--out", out.string()}, kChain1D));
  REQUIRE(wait_for_file(out / ".checkpoint.h5", 120));
  // Stopped, the child holds both signals pending (two of the same kind would
  // merge into one) and takes them back to back when it continues.
  c.signal(SIGSTOP);
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  c.signal(SIGINT);
  c.signal(SIGTERM);
  c.signal(SIGCONT);
  const int code = c.wait();
  CHECK((code == 130 || code == 143));
  CHECK_THAT(c.err(), Contains("second signal"));
  CHECK_FALSE(fs::exists(out / "run.h5"));
  CHECK_FALSE(fs::exists(out / "summary.json"));
}

TEST_CASE("Resume refuses what it cannot continue, saying why") {
  SECTION("an empty folder") {
    const fs::path out = fresh_dir("resume_empty");
    auto r = run_child({{"run", "--resume", out.string()}});
    CHECK(r.code != 0);
    CHECK_THAT(r.err, Contains(out.string()) && Contains("nothing to resume"));
  }
  SECTION("a completed run") {
    const fs::path out = fresh_dir("resume_done");
    REQUIRE(run_scene(out, {"column.grains=300", "run.until_depth=250", "analysis.fit_from=20", "analysis.fit_to=200"}).code == 0);
    auto r = run_child({{"run", "--resume", out.string()}});
    CHECK(r.code != 0);
    CHECK_THAT(r.err, Contains("completed") && Contains("nothing to resume"));
  }
  SECTION("a scene or --set given with --resume") {
    const fs::path out = fresh_dir("resume_set");
    auto r = run_child({{"run", "--resume", out.string(), "--set", "physics.n=3"}});
    CHECK(r.code != 0);
    CHECK_THAT(r.err, Contains("--resume continues the stored scene unchanged"));
  }
  SECTION("a corrupt run.h5") {
    const fs::path out = fresh_dir("resume_corrupt");
    std::ofstream(out / "run.h5") << "this is not HDF5\n";
    auto r = run_child({{"run", "--resume", out.string()}});
    CHECK(r.code != 0);
    CHECK_THAT(r.err, Contains((out / "run.h5").string()) && Contains("not an HDF5 file"));
  }
}
