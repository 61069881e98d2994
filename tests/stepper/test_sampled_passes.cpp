// A run takes the steps between energy samples in passes of many steps and samples the front
// inside them from what the passes record (Simulation's advance_recorded, Stepper::step_many's
// StepRecording). Against the reference, the same run stepped one step at a time with the tracker
// reading the live state after each (a step observer makes advance() do that): the same front
// track, c(z), fit, energies, summary and end state, bit for bit, whether the run completes, reaches
// run.until_depth at a sample inside a pass, or fails there.
#include <catch2/catch.hpp>

#include <string>
#include <vector>

#include "run/simulation.hpp"
#include "sinks/summary.hpp"

using namespace gp;

namespace {

struct Outcome {
  RunStatus status = RunStatus::Running;
  std::string why;
  nlohmann::json summary;
  SimulationStats stats;
};

Outcome run(const std::vector<std::string>& keys, bool stepped_singly, Simulation*& sim_out,
            std::unique_ptr<Simulation>& keep) {
  std::vector<std::string> all{"run.until_depth=10", "analysis.fit_from=2", "analysis.fit_to=8"};
  all.insert(all.end(), keys.begin(), keys.end());
  keep = std::make_unique<Simulation>(parse_scene(default_scene_text(), "<test>", all));
  Simulation& sim = *keep;
  sim_out = &sim;
  if (stepped_singly) sim.set_step_observer([](const ColumnState&) {});
  Outcome o;
  try {
    while (!sim.finished()) sim.advance(5000);  // chunks as grainpulse run takes them, not on sample steps
  } catch (const NumericalFailure& e) {
    o.why = e.what();
  }
  o.status = sim.status();
  o.summary = make_summary(sim, o.status == RunStatus::Failed ? "failed" : "completed", 0.0);
  for (const char* timed : {"written_utc", "wall_s", "wall_build_s", "wall_step_s", "grain_steps_per_s", "grain_steps_per_s_effective"})
    o.summary.erase(timed);
  o.stats = sim.stats();
  return o;
}

// The two runs of `keys`; returns the run in passes.
Outcome check_same_run(const std::vector<std::string>& keys) {
  Simulation *a = nullptr, *b = nullptr;
  std::unique_ptr<Simulation> ka, kb;
  const Outcome single = run(keys, true, a, ka), passes = run(keys, false, b, kb);
  CHECK(single.stats.recorded_samples == 0);
  CHECK(single.status == passes.status);
  CHECK(single.why == passes.why);
  CHECK(state_hash(a->state()) == state_hash(b->state()));
  CHECK(a->state().step == b->state().step);
  CHECK(a->state().active_from == b->state().active_from);
  CHECK(single.stats.grain_steps == passes.stats.grain_steps);
  CHECK(single.stats.grain_steps_effective == passes.stats.grain_steps_effective);
  CHECK(single.stats.force_evaluations == passes.stats.force_evaluations);
  const auto &fa = a->front_track(), &fb = b->front_track();
  REQUIRE(fa.size() == fb.size());
  for (std::size_t i = 0; i < fa.size(); ++i) {
    INFO("sample " << i);
    CHECK(fa[i].step == fb[i].step);
    CHECK(fa[i].time == fb[i].time);
    CHECK(fa[i].depth == fb[i].depth);
    CHECK(fa[i].row == fb[i].row);
    CHECK(fa[i].speed == fb[i].speed);
    CHECK(fa[i].edge == fb[i].edge);
  }
  const auto &ca = a->speed_profile(), &cb = b->speed_profile();
  REQUIRE(ca.size() == cb.size());
  for (std::size_t i = 0; i < ca.size(); ++i) {
    CHECK(ca[i].depth == cb[i].depth);
    CHECK((ca[i].c == cb[i].c || (ca[i].c != ca[i].c && cb[i].c != cb[i].c)));  // equal, or both NaN
  }
  const auto &ea = a->energies(), &eb = b->energies();
  REQUIRE(ea.size() == eb.size());
  for (std::size_t i = 0; i < ea.size(); ++i) {
    CHECK(ea[i].step == eb[i].step);
    CHECK(ea[i].total == eb[i].total);
  }
  CHECK(single.summary.dump() == passes.summary.dump());  // slope, c table, arrivals, steps, time, energies
  return passes;
}

}  // namespace

TEST_CASE("A run sampling the front every 2 steps inside passes gives the run sampled between single steps, bit for bit") {
  // The auto interval (2 steps here); the front reaches run.until_depth at a sample inside a pass.
  const Outcome o = check_same_run({"column.grains=3000", "run.until_depth=2500", "analysis.fit_from=10",
                                    "analysis.fit_to=2000"});
  CHECK(o.status == RunStatus::Completed);
  CHECK(o.stats.recorded_samples > 1000);
  CHECK(o.stats.longest_pass >= 16);  // passes spanned many samples
}

TEST_CASE("Front samples inside passes equal single steps' on a team, with the pulse crossing the team's border") {
  // 10 000 grains: two parts of 5 000; the front passes the border (depth ≈ 5 000) on its way down.
  const Outcome o = check_same_run({"column.grains=10000", "run.until_depth=6000", "analysis.fit_from=10",
                                    "analysis.fit_to=5000", "run.threads=2"});
  CHECK(o.status == RunStatus::Completed);
  CHECK(o.stats.recorded_samples > 1000);
  CHECK(o.stats.longest_pass >= 16);
}

TEST_CASE("Front samples inside passes equal single steps' over the whole chain, with sample_every 3 and energies every few passes") {
  const Outcome o = check_same_run({"column.grains=3000", "run.until_depth=2000", "analysis.fit_from=10",
                                    "analysis.fit_to=1500", "run.active_region=false", "run.sample_every=3",
                                    "run.energy_every=0.37", "run.max_time=30.123"});
  CHECK(o.stats.recorded_samples > 100);
}

TEST_CASE("A run that fails at a sample inside a pass fails there, as stepped singly: lost front and stall") {
  // Heavy grains near the surface keep the fastest row behind the pulse (the lost-front stop), and
  // grains a million times heavier trap the pulse (the stall): each is detected at a sample step
  // that a pass has already stepped past, so the run rewinds to it. (The stall's auto interval
  // is longer than a pass, so it is set here.)
  const Outcome lost = check_same_run({"column.grains=2000", "run.until_depth=1800", "analysis.fit_from=30",
                                               "analysis.fit_to=1400", "analysis.track_window=16", "analysis.window=0.2",
                                               "defects.mass_fraction=0.5", "defects.mass_ratio=5"});
  CHECK(lost.status == RunStatus::Failed);
  CHECK(lost.why.find("behind the pulse's leading edge") != std::string::npos);
  CHECK(lost.stats.recorded_samples > 100);
  const Outcome stall = check_same_run({"column.grains=2000", "defects.mass_fraction=0.3", "defects.mass_ratio=1e6",
                                                "physics.a=1e9", "impulse.velocity=1", "analysis.fit_from=20",
                                                "analysis.fit_to=1500", "run.until_depth=1800", "run.sample_every=2"});
  CHECK(stall.status == RunStatus::Failed);
  CHECK(stall.why.find("stalled") != std::string::npos);
  CHECK(stall.stats.recorded_samples > 100);
}
