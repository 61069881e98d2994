// The cost model behind a run's progress bar and a sweep's ETA (sweep/run_cost.hpp), against the
// grain-steps a run really takes (Simulation::stats().grain_steps, counted by the stepper). No
// clock is read: an ETA is elapsed time × (cost ahead / cost done), so its error is the model's
// error in that ratio, as long as a grain-step costs the same all along.
#include <catch2/catch.hpp>

#include <cmath>
#include <string>
#include <vector>

#include "run/simulation.hpp"
#include "scene/scene.hpp"
#include "sweep/run_cost.hpp"

using namespace gp;

// Issue 20: on an 8 × 8000 column "ETA 5 s" stood for 14 s left at 27 % because the bar went by
// depth. Here the column is 8 × 4000 (the same active-region growth, half the cost). Measured: the
// predicted remaining grain-steps are within 3 % of the actual ones from the 30 % point on.
TEST_CASE("The cost model predicts the grain-steps a 2D run has left within 25 percent over the second half of the run") {
  const Scene scene = parse_scene(default_scene_text(), "<test>",
                                  {"column.dimension=2", "column.width=8", "column.grains=4000", "run.until_depth=3600",
                                   "analysis.fit_to=2800", "integrator.tolerance=1e-2"});
  Simulation sim(scene);
  const double Z = scene.run.until_depth;
  struct Mark {
    double depth;
    std::int64_t done;
    double predicted_left;
  };
  std::vector<Mark> marks;
  double next = 0.3 * Z;
  while (!sim.finished()) {
    sim.advance(200);
    const double z = sim.front_depth();
    if (z >= next && z < Z) {
      const std::int64_t done = sim.stats().grain_steps;
      const double ratio = sweep::front_travel_cost(scene, z, Z) / sweep::front_travel_cost(scene, 0.0, z);
      marks.push_back({z, done, done * ratio});
      next += 0.1 * Z;
    }
  }
  REQUIRE(sim.status() == RunStatus::Completed);
  REQUIRE(marks.size() >= 5);
  const double total = double(sim.stats().grain_steps);
  for (const auto& m : marks) {
    const double left = total - double(m.done);
    INFO("front at " << m.depth << ": predicted " << m.predicted_left << " grain-steps left, actual " << left);
    if (m.depth >= 0.5 * Z) CHECK(std::fabs(m.predicted_left / left - 1) < 0.25);
    CHECK(m.predicted_left > 0);
  }
}

TEST_CASE("The cost of the front's way splits exactly: from 0 to z plus from z to the end is the whole") {
  for (int dim : {1, 2, 3}) {
    std::vector<std::string> o{"column.dimension=" + std::to_string(dim), "column.grains=2000", "run.until_depth=1800",
                               "analysis.fit_to=1400"};
    if (dim == 3) o.push_back("column.width=4"), o.push_back("column.breadth=4");
    const Scene s = parse_scene(default_scene_text(), "<test>", o);
    const double whole = sweep::front_travel_cost(s, 0, 1800);
    REQUIRE(whole > 0);
    for (double z : {1.0, 37.5, 300.0, 1799.0})
      CHECK(sweep::front_travel_cost(s, 0, z) + sweep::front_travel_cost(s, z, 1800) == Approx(whole).epsilon(1e-12));
    CHECK(sweep::front_travel_cost(s, 0, 900) < 0.5 * whole);  // the deeper half costs more: more grains move
  }
}
