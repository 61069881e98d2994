// Temporal blocking (Stepper::step_many, stepper/chain_blocked.hpp) must give the
// step-by-step chain bit for bit: state, time, active region, force evaluations.
#include <catch2/catch.hpp>

#include <cmath>

#include "columns.hpp"
#include "run/simulation.hpp"

using namespace gp;

namespace {

enum class Chain { Pristine, MassDefects, Residual };

const char* chain_name(Chain c) {
  return c == Chain::Pristine ? "pristine" : c == Chain::MassDefects ? "mass defects" : "residual forces";
}

ColumnModel chain(Chain kind) {
  if (kind == Chain::MassDefects) {
    // Every 7th grain three times as heavy, every 11th a fifth as heavy.
    Scene sc = parse_scene(default_scene_text(), "<test>",
                           {"run.until_depth=10", "analysis.fit_from=2", "analysis.fit_to=8", "column.grains=3000"});
    std::vector<double> masses(3000, sc.physics.mass);
    for (int i = 1; i < 3000; ++i) masses[i] *= i % 7 == 0 ? 3.0 : i % 11 == 0 ? 0.2 : 1.0;
    return build_chain_1d(sc, masses);
  }
  ColumnModel m = test::column_model({"column.grains=3000"});
  if (kind == Chain::Residual) {
    // A static imbalance on the upper half only: the lower half starts exactly at rest, so
    // the active region starts at mid-column and must still grow.
    m.residual_fz.assign(m.grain_count(), 0.0);
    for (int i = m.rows / 2; i < m.rows; ++i) m.residual_fz[i] = 1e-7 * std::sin(0.37 * i);
  }
  return m;
}

struct Trajectory {
  ColumnState state;
  long long force_evals = 0, grain_steps = 0;
  int longest_pass = 1;           // most steps the last pass of a step_many call took
  bool passed_in_region = false;  // a pass of several steps ran while the active region was partial
  int team = 1;
};

// `steps` steps of a kicked chain: one step() each (chunks empty), or step_many over the chunks in turn.
// shaken: every grain starts moving too, so the borders between the team's parts lie in moving grains.
Trajectory run(const ColumnModel& m, int threads, bool active, int steps, const std::vector<int>& chunks,
               int pass_steps, bool shaken = false) {
  StepConfig cfg{Method::Verlet, 2e-3, active, 32, threads};
  cfg.min_grains_per_thread = 1;
  cfg.chain_pass_steps = pass_steps;
  Stepper st(m, cfg);
  Trajectory r{make_rest_state(m)};
  test::asymmetric_kick(m, r.state, 0.05);
  if (shaken)
    for (int i = 1; i < m.rows; ++i) r.state.vz[i] += 1e-3 * std::sin(1.3 * i);
  test::FlushDenormals ftz;
  st.prepare(r.state);
  if (chunks.empty()) {
    for (int k = 0; k < steps; ++k) {
      st.step(r.state);
      r.grain_steps += st.integrated_grains();
    }
  } else {
    for (int done = 0, j = 0; done < steps; ++j) {
      const int k = std::min(chunks[j % chunks.size()], steps - done);
      const bool partial = r.state.active_from > 1;
      r.grain_steps += st.step_many(r.state, k);
      done += k;
      r.longest_pass = std::max(r.longest_pass, st.last_pass_steps());
      r.passed_in_region |= partial && st.last_pass_steps() > 1;
    }
  }
  r.force_evals = st.force_evaluations();
  r.team = st.last_team_size();
  return r;
}

void check_same(const Trajectory& a, const Trajectory& b) {
  CHECK(test::same_bits(a.state.uz, b.state.uz));
  CHECK(test::same_bits(a.state.vz, b.state.vz));
  CHECK(test::same_bits(a.state.az, b.state.az));
  CHECK(state_hash(a.state) == state_hash(b.state));
  CHECK(a.state.step == b.state.step);
  CHECK(a.state.time == b.state.time);
  CHECK(a.state.active_from == b.state.active_from);
  CHECK(a.force_evals == b.force_evals);
  CHECK(a.grain_steps == b.grain_steps);
}

// 300 steps by step() and by one step_many(300): the two hashes, and the last pass's steps.
void check_step_many_is_steps(const ColumnModel& m, Method method) {
  StepConfig cfg{method, 2e-3, true, 32, 1};
  Stepper a(m, cfg), b(m, cfg);
  ColumnState sa = make_rest_state(m), sb = make_rest_state(m);
  test::asymmetric_kick(m, sa, 0.05);
  test::asymmetric_kick(m, sb, 0.05);
  test::FlushDenormals ftz;
  a.prepare(sa);
  b.prepare(sb);
  for (int k = 0; k < 300; ++k) a.step(sa);
  b.step_many(sb, 300);
  CHECK(state_hash(sa) == state_hash(sb));
  CHECK(b.last_pass_steps() == 1);
}

}  // namespace

TEST_CASE("Blocked Verlet passes give the step-by-step chain bit for bit") {
  // 1237 steps in chunks that are not multiples of the pass depth, and single steps between.
  const std::vector<int> chunks{37, 1, 16, 100, 5, 250};
  for (Chain kind : {Chain::Pristine, Chain::MassDefects, Chain::Residual}) {
    const ColumnModel m = chain(kind);
    for (bool active : {true, false}) {
      const Trajectory stepped = run(m, 1, active, 1237, {}, 16);
      for (int threads : {1, 2, 3})
        for (int depth : {7, 16, 32}) {
          INFO(chain_name(kind) << (active ? ", active region" : ", whole chain") << ", " << threads
                                << " threads, passes of up to " << depth << " steps");
          const Trajectory blocked = run(m, threads, active, 1237, chunks, depth);
          check_same(blocked, stepped);
          CHECK(blocked.longest_pass > 1);  // the passes really took several steps
          CHECK(blocked.longest_pass <= depth);
          if (active) CHECK(blocked.passed_in_region);
#if defined(_OPENMP)
          CHECK(blocked.team == threads);
#endif
        }
    }
  }
}

TEST_CASE("Blocked Verlet passes give the step-by-step chain bit for bit where every grain moves") {
  // The ghosts at the team's borders are exact only if computed from enough grains around them:
  // here the grains there move, so a ghost one grain short shows.
  const std::vector<int> chunks{37, 1, 16, 100, 5, 250};
  for (Chain kind : {Chain::Pristine, Chain::MassDefects, Chain::Residual})
    for (bool active : {true, false}) {
      const ColumnModel m = chain(kind);
      const Trajectory stepped = run(m, 1, active, 600, {}, 16, true);
      for (int threads : {1, 2, 3})
        for (int depth : {7, 32}) {
          INFO(chain_name(kind) << (active ? ", active region" : ", whole chain") << ", " << threads
                                << " threads, passes of up to " << depth << " steps");
          const Trajectory blocked = run(m, threads, active, 600, chunks, depth, true);
          check_same(blocked, stepped);
          CHECK(blocked.longest_pass > 1);
        }
    }
}

TEST_CASE("The active region reaches the same rows stepped in passes as stepped singly") {
  // The growth rule runs only between passes; a pass is cut short before the edge rows
  // could move. Chunks of 64 would otherwise let the disturbance run past the region.
  const ColumnModel m = chain(Chain::Pristine);
  const Trajectory stepped = run(m, 1, true, 5000, {}, 16);
  for (int threads : {1, 2}) {
    INFO(threads << " threads");
    const Trajectory blocked = run(m, threads, true, 5000, {64}, 64);
    check_same(blocked, stepped);
    CHECK(blocked.passed_in_region);
  }
  CHECK(stepped.state.active_from > 1);  // still partial: this compares growing regions
  CHECK(stepped.state.active_from < m.rows - 300);
}

TEST_CASE("step_many on other methods and 2D columns is step() repeated") {
  for (Method method : {Method::Gear3, Method::Yoshida4}) {
    INFO(method_name(method));
    check_step_many_is_steps(chain(Chain::Pristine), method);
  }
  check_step_many_is_steps(test::column_model({"column.dimension=2", "column.width=8", "column.grains=200"}),
                           Method::Verlet);
}

TEST_CASE("steps_until_time finds the first step whose time reaches t") {
  // Against counting steps one by one with step()'s own time, (step + k)·dt.
  for (double dt : {1e-3, 2.16e-4, 0.1, 1.0 / 3.0})
    for (double t : {0.5, 1.0, 7.3, 100.0, 1e-9})
      for (std::int64_t step : {0, 3, 1000}) {
        ColumnState s;
        s.step = step;
        std::int64_t k = 1;
        while (double(step + k) * dt < t) ++k;
        INFO("dt " << dt << " t " << t << " from step " << step);
        CHECK(steps_until_time(s, dt, t) == k);
      }
  ColumnState s;
  CHECK(steps_until_time(s, 1e-3, 1e300) == std::numeric_limits<std::int64_t>::max());
  CHECK(steps_until_time(s, 1e-3, INFINITY) == std::numeric_limits<std::int64_t>::max());
}

TEST_CASE("A run stepped in passes samples the same front, energies and end as one stepped singly") {
  // A step observer makes Simulation::advance take one step at a time; without one it passes
  // between samples. run.max_time is not on a sample step, so the last pass is cut at it.
  const std::vector<std::string> keys{"column.grains=4000", "run.until_depth=3500", "analysis.fit_from=10",
                                      "analysis.fit_to=2000", "run.max_time=41.2345", "run.sample_every=23",
                                      "run.energy_every=0.517"};
  Scene sc = parse_scene(default_scene_text(), "<test>", keys);
  Simulation single(sc), passes(sc);
  long observed = 0;
  single.set_step_observer([&](const ColumnState&) { ++observed; });
  single.advance(1000000000);
  passes.advance(1000000000);
  REQUIRE(single.finished());
  REQUIRE(passes.finished());
  CHECK(observed == single.state().step);
  CHECK(state_hash(single.state()) == state_hash(passes.state()));
  CHECK(single.state().step == passes.state().step);
  const auto &fa = single.front_track(), &fb = passes.front_track();
  REQUIRE(fa.size() == fb.size());
  REQUIRE(fa.size() > 50);
  for (std::size_t i = 0; i < fa.size(); ++i) {
    INFO("sample " << i);
    CHECK(fa[i].step == fb[i].step);
    CHECK(fa[i].step % 23 == 0);
    CHECK(fa[i].depth == fb[i].depth);
    CHECK(fa[i].speed == fb[i].speed);
    CHECK(fa[i].edge == fb[i].edge);
  }
  const auto &ea = single.energies(), &eb = passes.energies();
  REQUIRE(ea.size() == eb.size());
  for (std::size_t i = 0; i < ea.size(); ++i) {
    CHECK(ea[i].step == eb[i].step);
    CHECK(ea[i].total == eb[i].total);
  }
}
