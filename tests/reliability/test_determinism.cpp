// Determinism: the same scene and seed give bit-identical trajectories and
// run.h5 datasets — in one process, across processes, across thread counts
// (run.threads = 1, 2, 4) and across a checkpoint/restore. Compared,
// as in Box2D's determinism test, by hashes of the state's bits.
#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>

#include "child_process.hpp"
#include "h5_compare.hpp"
#include "run/checkpoint.hpp"
#include "run/simulation.hpp"
#include "scene/scene.hpp"
#include "scenes.hpp"
#include "skip.hpp"
#include "sinks/checkpoint_io.hpp"

using namespace gp;
using namespace gp::test;
namespace fs = std::filesystem;

namespace {

Scene scene_with(std::vector<std::string> sets) { return parse_scene(default_scene_text(), "<test>", sets); }

// 2D lattice with Gear3: the most state (u, v, a, b in x and z).
const std::vector<std::string> kSmall2D = {"column.dimension=2", "column.width=8",  "column.grains=300",
                                           "run.until_depth=250", "analysis.fit_from=20", "analysis.fit_to=200",
                                           "integrator.method=gear3"};

// The thread counts to compare. run.threads is a scene key (tests/stepper checks its range); were it
// to disappear, the scene would be refused and these tests fail, instead of comparing one
// single-threaded run with another.
const std::vector<int> kThreadCounts = {1, 2, 4};

std::vector<std::string> with_threads(std::vector<std::string> sets, int threads) {
  sets.push_back("run.threads=" + std::to_string(threads));
  return sets;
}

// State hash after every chunk of `chunk` steps, to the end.
std::vector<std::uint64_t> hash_trace(const Scene& s, std::int64_t chunk) {
  Simulation sim(s);
  std::vector<std::uint64_t> h{state_hash(sim.state())};
  while (!sim.finished()) {
    sim.advance(chunk);
    h.push_back(state_hash(sim.state()));
  }
  return h;
}

}  // namespace

TEST_CASE("The same scene gives bit-identical state hashes step by step, whatever the thread count") {
#if !defined(_OPENMP)
  GP_SKIP("built without OpenMP: run.threads cannot start a team, so every run here would be single-threaded");
#endif
  const auto& threads = kThreadCounts;
  for (const auto& sets : {kSmall2D, std::vector<std::string>(kChain1D)}) {
    const auto reference = hash_trace(scene_with(with_threads(sets, threads[0])), 500);
    REQUIRE(reference.size() > 10);
    for (std::size_t k = 1; k < threads.size(); ++k) {
      INFO("threads = " << threads[k]);
      CHECK(hash_trace(scene_with(with_threads(sets, threads[k])), 500) == reference);
    }
  }
}

TEST_CASE("How a run is split into advance() calls does not change a bit") {
  const Scene s = scene_with(kSmall2D);
  Simulation a(s), b(s);
  while (!a.finished()) a.advance(1000000);
  std::int64_t n = 1;
  while (!b.finished()) b.advance(n), n = n % 97 + 1;  // ragged chunks
  CHECK(a.state().step == b.state().step);
  CHECK(state_hash(a.state()) == state_hash(b.state()));
}

TEST_CASE("Checkpoint and restore in memory continue the exact trajectory, with the observers' memory") {
  for (const auto& sets : {kSmall2D, std::vector<std::string>{"column.grains=1500", "run.until_depth=1400", "analysis.fit_to=1000"}}) {
    const Scene s = scene_with(sets);
    Simulation whole(s);
    while (!whole.finished()) whole.advance(1000000);

    Simulation first(s);
    first.advance(whole.state().step / 3);
    Checkpoint c = first.checkpoint();
    Simulation second(s);
    second.restore(c);
    while (!second.finished()) second.advance(1000000);

    CHECK(state_hash(second.state()) == state_hash(whole.state()));
    CHECK(second.front_track().size() == whole.front_track().size());
    CHECK(observer_hash(second.front_track(), second.energies()) == observer_hash(whole.front_track(), whole.energies()));
    CHECK(second.fit().slope == whole.fit().slope);
    CHECK(second.stats().grain_steps == whole.stats().grain_steps);
    CHECK(second.stats().energy_drift_max == whole.stats().energy_drift_max);
  }
}

TEST_CASE("A checkpoint read back from its file restores the same trajectory") {
  const Scene s = scene_with(kSmall2D);
  Simulation whole(s);
  while (!whole.finished()) whole.advance(1000000);

  const fs::path file = fresh_dir("ckpt_h5") / ".checkpoint.h5";
  Simulation first(s);
  first.advance(whole.state().step / 2);
  write_checkpoint_file(file, s, first.checkpoint(), 0);
  CheckpointFile stored = read_checkpoint_file(file);
  CHECK(stored.scene_toml == scene_to_toml(s));
  Simulation second(parse_scene(stored.scene_toml, stored.scene_name));
  second.restore(stored.checkpoint.checkpoint);
  while (!second.finished()) second.advance(1000000);
  CHECK(state_hash(second.state()) == state_hash(whole.state()));
}

TEST_CASE("Two processes running the same scene write bit-identical run.h5 datasets") {
  const auto& threads = kThreadCounts;
  const fs::path a = fresh_dir("det_a"), b = fresh_dir("det_b");
  auto sets = kLattice2D;
  REQUIRE(run_child({with_sets({"run", "--quiet", "--out", a.string()}, with_threads(sets, threads.front()))}).code == 0);
  REQUIRE(run_child({with_sets({"run", "--quiet", "--out", b.string()}, with_threads(sets, threads.back()))}).code == 0);
  CHECK(stored_state_hash(a / "run.h5") == stored_state_hash(b / "run.h5"));
  CHECK(compare_datasets(a / "run.h5", b / "run.h5") == "");
}

TEST_CASE("A restored checkpoint that does not belong to the column is refused") {
  const Scene s = scene_with(kSmall2D);
  Simulation a(s);
  a.advance(100);
  Checkpoint c = a.checkpoint();
  SECTION("another column") {
    Simulation other(scene_with({"column.dimension=2", "column.width=8", "column.grains=301", "run.until_depth=250",
                                 "analysis.fit_from=20", "analysis.fit_to=200", "integrator.method=gear3"}));
    CHECK_THROWS_WITH(other.restore(c), Catch::Matchers::Contains("differs from the checkpoint"));
  }
  SECTION("a flipped bit in the state") {
    c.state.uz[c.state.uz.size() - 1] = std::nextafter(c.state.uz.back(), 1.0);
    Simulation same(s);
    CHECK_THROWS_WITH(same.restore(c), Catch::Matchers::Contains("does not match its stored hash"));
  }
}

TEST_CASE("Checkpoint and restore continue the exact trajectory with every integrator") {
  for (const char* method : {"verlet", "gear3", "yoshida4", "dopri5"}) {
    INFO(method);
    const Scene s = scene_with({"column.grains=1500", "run.until_depth=1400", "analysis.fit_to=1000",
                                std::string("integrator.method=") + method});
    Simulation whole(s);
    while (!whole.finished()) whole.advance(1000000);
    Simulation first(s);
    first.advance(whole.state().step / 3);
    Simulation second(s);
    second.restore(first.checkpoint());
    while (!second.finished()) second.advance(1000000);
    CHECK(state_hash(second.state()) == state_hash(whole.state()));
    CHECK(observer_hash(second.front_track(), second.energies()) == observer_hash(whole.front_track(), whole.energies()));
  }
}

TEST_CASE("A dopri5 checkpoint read back from its file restores the same trajectory") {
  const Scene s = scene_with({"column.grains=1500", "run.until_depth=1400", "analysis.fit_to=1000", "integrator.method=dopri5"});
  Simulation whole(s);
  while (!whole.finished()) whole.advance(1000000);
  const fs::path file = fresh_dir("ckpt_dopri5") / ".checkpoint.h5";
  Simulation first(s);
  first.advance(whole.state().step / 2);
  REQUIRE(first.state().substep > 0);
  write_checkpoint_file(file, s, first.checkpoint(), 0);
  Simulation second(parse_scene(read_checkpoint_file(file).scene_toml, "<stored>"));
  second.restore(read_checkpoint_file(file).checkpoint.checkpoint);
  while (!second.finished()) second.advance(1000000);
  CHECK(state_hash(second.state()) == state_hash(whole.state()));
}

TEST_CASE("A run recording spectra and kinetic-energy profiles continues from its checkpoint file with every trace and profile bit-identical") {
  const Scene s = scene_with({"column.grains=1500", "run.until_depth=1400", "analysis.fit_to=1000",
                              "analysis.spectra_depths=[100, 200]", "analysis.ke_profile_times=[3, 10, 25]"});
  Simulation whole(s);
  while (!whole.finished()) whole.advance(1000000);
  REQUIRE(whole.velocity_traces().size() == 2);
  REQUIRE(whole.kinetic_profiles().size() == 3);
  const fs::path file = fresh_dir("ckpt_recorders") / ".checkpoint.h5";
  Simulation first(s);
  while (first.state().time < 15) first.advance(100);  // two profiles taken, one to come
  REQUIRE(first.kinetic_profiles().size() == 2);
  write_checkpoint_file(file, s, first.checkpoint(), 0);
  Simulation second(parse_scene(read_checkpoint_file(file).scene_toml, "<stored>"));
  second.restore(read_checkpoint_file(file).checkpoint.checkpoint);
  while (!second.finished()) second.advance(1000000);
  CHECK(state_hash(second.state()) == state_hash(whole.state()));
  const auto& a = second.velocity_traces();
  const auto& b = whole.velocity_traces();
  REQUIRE(a.size() == b.size());
  for (std::size_t k = 0; k < a.size(); ++k) {
    CHECK(a[k].depth == b[k].depth);
    CHECK(a[k].vz.size() == b[k].vz.size());
    CHECK(a[k].vz == b[k].vz);  // the exact doubles: nothing lost or added at the checkpoint
  }
  const auto& p = second.kinetic_profiles();
  const auto& q = whole.kinetic_profiles();
  REQUIRE(p.size() == q.size());
  for (std::size_t k = 0; k < p.size(); ++k) {
    CHECK(p[k].time == q[k].time);
    CHECK(p[k].ke_by_depth == q[k].ke_by_depth);
  }
}

TEST_CASE("A checkpoint without the recorders' samples (an older grainpulse's) is refused, naming the recorder") {
  const Scene s = scene_with({"column.grains=1500", "run.until_depth=1400", "analysis.fit_to=1000",
                              "analysis.spectra_depths=[100, 200]", "analysis.ke_profile_times=[5]"});
  Simulation first(s);
  while (first.state().time < 10) first.advance(100);
  {
    Checkpoint c = first.checkpoint();
    c.velocity_traces.clear();
    c.observer_hash = observer_hash(c);
    Simulation second(s);
    CHECK_THROWS_WITH(second.restore(c), Catch::Matchers::Contains("analysis.spectra_depths"));
  }
  {
    Checkpoint c = first.checkpoint();
    c.kinetic_profiles.clear();
    c.observer_hash = observer_hash(c);
    Simulation second(s);
    CHECK_THROWS_WITH(second.restore(c), Catch::Matchers::Contains("analysis.ke_profile_times"));
  }
}
