#include <catch2/catch.hpp>

#include <cmath>

#include "helpers.hpp"
#include "model/column.hpp"
#include "run/simulation.hpp"

using namespace gp;

namespace {
// Max energy error relative to the injected energy over a fixed simulated time.
double energy_error(const std::string& method, double dt, double v) {
  Scene s = test::scene_with({"column.grains=600", "run.until_depth=500", "analysis.fit_to=400", "impulse.velocity=" + std::to_string(v),
                              "integrator.method=" + method, "integrator.dt=" + std::to_string(dt), "run.max_time=6",
                              "run.energy_every=0.01"});
  Simulation sim(s);
  while (!sim.finished()) sim.advance(100000);
  return sim.stats().energy_drift_max;
}
}  // namespace

TEST_CASE("Verlet energy error shrinks as dt^2") {
  // A strong-ish pulse makes the error far larger than round-off at every dt.
  const double e1 = energy_error("verlet", 2e-3, 0.2);
  const double e2 = energy_error("verlet", 1e-3, 0.2);
  const double e3 = energy_error("verlet", 5e-4, 0.2);
  INFO("errors " << e1 << " " << e2 << " " << e3);
  // Second order: halving dt divides the error by 4 (3.5–4.5 allows the O(dt^4) term).
  CHECK(e1 / e2 == Approx(4.0).margin(0.5));
  CHECK(e2 / e3 == Approx(4.0).margin(0.5));
}

TEST_CASE("Gear and Verlet agree on arrival times at small dt") {
  auto arrivals = [](const std::string& method) {
    Scene s = test::scene_with({"column.grains=2000", "run.until_depth=1500", "analysis.fit_to=1000",
                                "integrator.method=" + method, "integrator.dt=2e-4"});
    Simulation sim(s);
    while (!sim.finished()) sim.advance(1000000);
    return sim.arrival_times();
  };
  auto tv = arrivals("verlet"), tg = arrivals("gear3");
  for (int z : {100, 300, 1000}) {
    INFO("depth " << z << ": verlet " << tv[z] << " gear " << tg[z]);
    // Both resolve the front's sub-grain position; their difference is the O(dt^2) phase error (~1e-6 here).
    CHECK(std::fabs(tv[z] - tg[z]) < 1e-4 * tv[z]);
  }
}

TEST_CASE("Active region gives a bitwise-identical trajectory to integrating every grain") {
  for (const char* method : {"verlet", "gear3"})
    for (int dim : {1, 2}) {
      auto run = [&](bool active) {
        Scene s = test::scene_with({"column.dimension=" + std::to_string(dim), "column.grains=400", "run.until_depth=300",
                                    "analysis.fit_to=200", std::string("integrator.method=") + method,
                                    std::string("run.active_region=") + (active ? "true" : "false"), "impulse.velocity=0.05"});
        Simulation sim(s);
        sim.advance(3000);
        return std::make_pair(state_hash(sim.state()), sim.front_track().back().depth);
      };
      auto a = run(true), b = run(false);
      INFO(method << " " << dim << "D");
      CHECK(a.first == b.first);
      CHECK(a.second == b.second);
    }
}

TEST_CASE("Energy is conserved to a small fraction of the injected energy in 1D and 2D") {
  for (int dim : {1, 2}) {
    Scene s = test::scene_with({"column.dimension=" + std::to_string(dim), "column.grains=1000", "run.until_depth=800",
                                "analysis.fit_to=600"});
    Simulation sim(s);
    while (!sim.finished()) sim.advance(100000);
    INFO(dim << "D drift " << sim.stats().energy_drift_max);
    // auto dt targets a 1e-3 phase error of the fastest mode; the pulse's energy error is far smaller.
    CHECK(sim.stats().energy_drift_max < 1e-3);
    CHECK(sim.stats().energy_drift_max > 0.0);  // it is measured, not skipped
  }
}

TEST_CASE("A snapshot without forces carries the same grains and leaves the contact forces out") {
  Scene s = test::scene_with({"column.dimension=2", "column.width=4", "column.grains=60", "run.until_depth=40",
                              "analysis.fit_from=5", "analysis.fit_to=30"});
  Simulation sim(s);
  sim.advance(400);  // a pulse under way, so the dynamic forces are not all zero
  const ColumnSnapshot full = sim.snapshot(), lean = sim.snapshot(false);
  CHECK(lean.x == full.x);
  CHECK(lean.z == full.z);
  CHECK(lean.vx == full.vx);
  CHECK(lean.vz == full.vz);
  CHECK(lean.ca == full.ca);
  CHECK(lean.front_depth == full.front_depth);
  REQUIRE(full.force_total.size() == full.ca.size());
  CHECK(lean.force_total.empty());
  CHECK(lean.force_dynamic.empty());
}
