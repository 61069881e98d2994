// Threads and the active region must not change a single bit of the trajectory.
#include <catch2/catch.hpp>

#include "columns.hpp"
#include "run/simulation.hpp"

using namespace gp;

namespace {

struct Outcome {
  std::uint64_t hash;
  int team;              // threads the last step ran on
  long fewest_grains;    // smallest number of grains a step integrated
};

// An asymmetric 2D column with voids (or a 1D chain), kicked at the top and
// stepped; min_grains_per_thread = 1 so that even small steps use the team.
Outcome run(int dim, Method method, int threads, bool active, int steps = 1200) {
  ColumnModel m = dim == 1 ? test::column_model({"column.grains=3000"})
                           : test::column_model({"column.dimension=2", "column.width=8", "column.grains=400"});
  if (dim == 2) test::punch_voids(m, test::void_sites(m, m.rows));
  StepConfig cfg{method, 2e-3, active, 32, threads};
  cfg.min_grains_per_thread = 1;
  Stepper st(m, cfg);
  ColumnState s = make_rest_state(m);
  test::asymmetric_kick(m, s, 0.05);
  test::FlushDenormals ftz;
  st.prepare(s);
  long fewest = long(m.grain_count());
  for (int k = 0; k < steps; ++k) {
    st.step(s);
    fewest = std::min(fewest, st.integrated_grains());
  }
  return {state_hash(s), st.last_team_size(), fewest};
}

}  // namespace

TEST_CASE("Trajectories are bit-identical for 1, 2 and 3 threads") {
  for (int dim : {1, 2})
    for (Method method : {Method::Verlet, Method::Gear3})
      for (bool active : {true, false}) {
        INFO(dim << "D " << method_name(method) << (active ? " active region" : " whole column"));
        const Outcome one = run(dim, method, 1, active);
        for (int threads : {2, 3}) {
          const Outcome many = run(dim, method, threads, active);
          INFO(threads << " threads");
          CHECK(many.hash == one.hash);
#if defined(_OPENMP)
          CHECK(many.team == threads);  // the team really ran (built without OpenMP it is always 1)
#endif
        }
      }
}

TEST_CASE("Active region gives a bitwise-identical trajectory on an asymmetric 2D column with voids, on any team") {
  for (Method method : {Method::Verlet, Method::Gear3})
    for (int threads : {1, 2}) {
      INFO(method_name(method) << ", " << threads << " threads");
      const Outcome active = run(2, method, threads, true), full = run(2, method, threads, false);
      CHECK(active.hash == full.hash);
      // The active region really skipped rows (this is not full against full).
      CHECK(active.fewest_grains < full.fewest_grains / 2);
    }
}

TEST_CASE("run.threads is a scene key with a checked range") {
  Scene s = parse_scene(default_scene_text(), "<test>", {"run.threads=2"});
  CHECK(s.run.threads == 2);
  CHECK(parse_scene(default_scene_text(), "<test>").run.threads == 1);
  try {
    parse_scene(default_scene_text(), "<test>", {"run.threads=0"});
    FAIL("run.threads = 0 was accepted");
  } catch (const SceneError& e) {
    CHECK(std::string(e.what()).find("run.threads") != std::string::npos);
  }
}
