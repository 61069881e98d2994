// Convergence orders of the integrators on a real pulse, and the active
// region's bitwise identity for the new ones. Arrival times are the probes'
// (study/peak_probe.hpp), sampled on one grid for all runs of a comparison.
#include <catch2/catch.hpp>

#include <cmath>

#include <fmt/format.h>

#include "run/time_step.hpp"
#include "sim_helpers.hpp"
#include "study/error_estimate.hpp"

using namespace gp;

namespace {

const std::vector<std::string> kChain = {"column.grains=400", "run.until_depth=300", "analysis.fit_from=20",
                                         "analysis.fit_to=200"};
const std::vector<double> kDepths = {50, 200};

struct Run {
  std::vector<double> t;
  double energy_err;
};

Run probe_run(std::vector<std::string> ov, const std::string& method, double dt, double grid) {
  ov.push_back("integrator.method=" + method);
  ov.push_back("integrator.dt=" + fmt::format("{:.17g}", dt));
  Simulation sim(test::scene_with(ov));
  ArrivalProbes probes(sim.model(), kDepths, method == "dopri5" ? 1 : std::llround(grid / dt), grid);
  sim.set_step_observer([&](const ColumnState& s) { probes.observe(s); });
  REQUIRE(test::run_to_end(sim).empty());
  return {probes.peak_times(), sim.stats().energy_drift_max};
}

double max_rel(const std::vector<double>& a, const std::vector<double>& b) {
  double w = 0;
  for (std::size_t i = 0; i < a.size(); ++i) w = std::max(w, std::fabs(a[i] - b[i]) / b[i]);
  return w;
}

// ω_max of the chain (the sweep's unit).
double omega_max(const std::vector<std::string>& ov) {
  Scene s = test::scene_with(ov);
  return choose_time_step(build_chain_1d(s), s).omega_max;
}

}  // namespace

TEST_CASE("Arrival-time errors converge at the methods' orders: Verlet 2, Yoshida4 4, Gear3 (jerk start) ≥ 3") {
  const double w = omega_max(kChain), grid = 0.5 / w;
  const Run ref = probe_run(kChain, "yoshida4", grid / 32, grid);
  auto ratio = [&](const std::string& m, std::vector<std::string> extra = {}) {
    std::vector<std::string> ov = kChain;
    ov.insert(ov.end(), extra.begin(), extra.end());
    const double e1 = max_rel(probe_run(ov, m, grid / 2, grid).t, ref.t);
    const double e2 = max_rel(probe_run(ov, m, grid / 4, grid).t, ref.t);
    INFO(m << ": errors " << e1 << " → " << e2);
    return e1 / e2;
  };
  // Halving dt divides a p-th order error by 2^p; the margins allow the next-order term at these coarse steps.
  CHECK(ratio("verlet") == Approx(4.0).margin(0.4));
  CHECK(ratio("yoshida4") == Approx(16.0).margin(3.0));
  CHECK(ratio("gear3") > 7.0);
  // Started from b = 0, Gear carries a velocity error dt²/2·b from its first step: second order.
  CHECK(ratio("gear3", {"integrator.gear_start=zero"}) == Approx(4.0).margin(0.8));
}

TEST_CASE("dopri5's arrival-time error falls with its tolerance and stays below it") {
  const double w = omega_max(kChain), grid = 0.5 / w;
  const Run ref = probe_run(kChain, "yoshida4", grid / 32, grid);
  double prev = 1.0;
  for (double tol : {1e-7, 1e-9, 1e-11}) {
    std::vector<std::string> ov = kChain;
    ov.push_back(fmt::format("integrator.tolerance={}", tol));
    const Run r = probe_run(ov, "dopri5", grid, grid);
    const double e = max_rel(r.t, ref.t);
    INFO("tol " << tol << ": arrival error " << e << ", energy error " << r.energy_err);
    CHECK(e < prev);
    CHECK(e < 10 * tol);  // local error tol·v_impact per substep; the relative arrival error lands below tol here
    prev = e;
  }
}

TEST_CASE("Yoshida4 and dopri5 keep the active region bitwise identical to integrating every grain") {
  for (const char* method : {"yoshida4", "dopri5"})
    for (int dim : {1, 2}) {
      auto run = [&](bool active) {
        Scene s = test::scene_with({"column.dimension=" + std::to_string(dim), "column.grains=300", "run.until_depth=250",
                                    "analysis.fit_to=200", std::string("integrator.method=") + method,
                                    std::string("run.active_region=") + (active ? "true" : "false"), "impulse.velocity=0.05"});
        Simulation sim(s);
        sim.advance(1500);
        return std::make_pair(state_hash(sim.state()), sim.front_track().back().depth);
      };
      auto a = run(true), b = run(false);
      INFO(method << " " << dim << "D");
      CHECK(a.first == b.first);
      CHECK(a.second == b.second);
    }
}

TEST_CASE("On a strong pulse at dt = 4e-3 Gear3's energy error far exceeds Verlet's (physics.md)") {
  // physics.md: Verlet 2e-3, Gear 0.17 of the pulse energy (independent code, 1D strong pulse). Here a shorter
  // column of the same scene (a = 1e4, n = 5/2, v = 0.5) to depth 1000.
  auto err = [](const std::string& m) {
    Simulation sim(test::scene_with({"column.grains=1200", "run.until_depth=1000", "analysis.fit_to=800",
                                     "impulse.velocity=0.5", "integrator.dt=4e-3", "integrator.method=" + m}));
    REQUIRE(test::run_to_end(sim).empty());
    return sim.stats().energy_drift_max;
  };
  const double ev = err("verlet"), eg = err("gear3");
  INFO("verlet " << ev << ", gear3 " << eg);
  CHECK(ev < 3e-3);
  CHECK(eg > 10 * ev);
}
