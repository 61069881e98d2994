// The stability matrix, small sizes (bench/stability-matrix.sh runs the large
// ones; docs/numerics.md lists every case with its outcome). Each case must
// end either with a bounded, reported error or with a stop that names the
// cause and the remedy — never silent garbage, never a hang.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include <fmt/format.h>

#include "run/time_step.hpp"
#include "sim_helpers.hpp"
#include "stepper/mode_analysis.hpp"
#include "stepper/stiffness_bound.hpp"

using namespace gp;
using Catch::Matchers::Contains;

namespace {

constexpr int kGrains = 300;
const std::vector<std::string> kSmall = {"column.grains=300", "run.until_depth=250", "analysis.fit_from=20",
                                         "analysis.fit_to=200"};

std::vector<std::string> with(std::vector<std::string> extra) {
  std::vector<std::string> ov = kSmall;
  ov.insert(ov.end(), extra.begin(), extra.end());
  return ov;
}

// a for which the bottom contact of a kGrains chain has overlap δ (sum rule a n δ^(n−1) = m g N).
double a_for_overlap(double n, double delta) { return 0.01 * (kGrains - 1) / (n * std::pow(delta, n - 1)); }

std::string scene_error(const std::vector<std::string>& ov) {
  try {
    test::scene_with(ov);
  } catch (const SceneError& e) {
    return e.what();
  }
  return "";
}

// Auto dt bounds the fastest mode's error per radian by tol = 1e-3; Verlet's energy error on that mode
// is (ω dt)²/4 = 6 tol at most, and the whole column's, measured over this matrix, at most 1.2 tol
// (the harmonic chain, whose kick excites the fastest modes fully). 2 tol leaves room for rounding of that.
constexpr double kEnergyBound = 2e-3;

}  // namespace

TEST_CASE("Matrix 1D: n = 2…10 and v_impact = 1e-4…10 complete with a bounded, reported energy error") {
  for (double n : {2.0, 2.5, 3.0, 6.0, 10.0})
    for (double v : {1e-4, 1e-2, 1.0, 10.0}) {
      const auto ov = with({fmt::format("physics.n={}", n), fmt::format("physics.a={:.6g}", a_for_overlap(n, 0.02)),
                            fmt::format("impulse.velocity={}", v)});
      INFO("n = " << n << ", v = " << v);
      if (std::pow(v * v / (2 * a_for_overlap(n, 0.02)), 1 / n) + 0.02 >= 0.5) {
        // ½ m v² = a δ^n on top of δ_max reaches r_c/2 (n = 2 and 5/2 at v = 10): refused before any work,
        // naming the key and the condition.
        CHECK_THAT(scene_error(ov), Contains("impulse.velocity") && Contains("r_c/2"));
        continue;
      }
      Simulation sim(test::scene_with(ov));
      REQUIRE(test::run_to_end(sim) == "");
      const auto st = sim.stats();
      INFO("energy error " << st.energy_drift_max << " after " << sim.state().step << " steps");
      CHECK(st.energy_drift_max < kEnergyBound);
      CHECK(st.energy_drift_max > 0);  // measured, not skipped
      CHECK(sim.front_depth() >= 250);
    }
}

TEST_CASE("Matrix: compaction approaching r_c/2 warns citing δ_max ≪ r_c/2, and is refused at r_c/2") {
  for (double d : {0.3, 0.45}) {  // (at 0.49 the impact of v = 0.01 adds 0.012: refused, see below)
    Scene s = test::scene_with(with({fmt::format("physics.a={:.8g}", a_for_overlap(2.5, d))}));
    INFO("δ_max = " << d);
    REQUIRE(s.warnings.size() == 1);
    CHECK_THAT(s.warnings[0], Contains("physics.a") && Contains("≪ r_c/2"));
    Simulation sim(s);
    REQUIRE(test::run_to_end(sim) == "");
    CHECK(sim.stats().energy_drift_max < kEnergyBound);
  }
  CHECK_THAT(scene_error(with({fmt::format("physics.a={:.8g}", a_for_overlap(2.5, 0.51))})),
             Contains("physics.a") && Contains("compaction beyond r_c/2"));
  CHECK(test::scene_with(kSmall).warnings.empty());  // the paper's regime: no warning
}

TEST_CASE("Matrix: an impact that would push overlaps towards r_c/2 warns, and is refused at r_c/2") {
  // a = 1e4, n = 5/2: ½ m v² = a δ^n gives δ ≈ 0.12 at v = 10 (warned) and 0.63 at v = 100 (refused).
  Scene s = test::scene_with(with({"impulse.velocity=10"}));
  REQUIRE(s.warnings.size() == 1);
  CHECK_THAT(s.warnings[0], Contains("impulse.velocity"));
  Simulation sim(s);
  REQUIRE(test::run_to_end(sim) == "");
  CHECK(sim.stats().energy_drift_max < kEnergyBound);
  CHECK_THAT(scene_error(with({"impulse.velocity=100"})), Contains("impulse.velocity") && Contains("r_c/2"));
}

TEST_CASE("Matrix: stiff contacts (a up to 1e16) cost the same steps per depth and keep the error bounded") {
  // ω ∝ a^(1/3) and c ∝ a^(1/3) for n = 5/2: dt·c is independent of a, so is the step count to a depth.
  std::vector<long> steps;
  for (double a : {1e4, 1e8, 1e12, 1e16}) {
    Simulation sim(test::scene_with(with({fmt::format("physics.a={:g}", a), "impulse.velocity=0.01"})));
    REQUIRE(test::run_to_end(sim) == "");
    INFO("a = " << a << ": " << sim.state().step << " steps, energy error " << sim.stats().energy_drift_max);
    CHECK(sim.stats().energy_drift_max < kEnergyBound);
    steps.push_back(sim.state().step);
  }
  for (long s : steps) CHECK(double(s) == Approx(double(steps[0])).epsilon(0.25));
}

TEST_CASE("Matrix: dt at each method's stability limit is refused, and just below it the run ends bounded or stops named") {
  for (Method m : {Method::Verlet, Method::Gear3, Method::Yoshida4}) {
    Scene s = test::scene_with(with({std::string("integrator.method=") + method_name(m)}));
    const double limit = choose_time_step(build_chain_1d(s), s).stability_dt;
    INFO(method_name(m) << ": limit " << limit);
    CHECK_THAT(test::failure_of(with({std::string("integrator.method=") + method_name(m),
                                      fmt::format("integrator.dt={:.17g}", limit)})),
               Contains("stability limit") && Contains("use a smaller dt"));
    const std::string below = test::failure_of(
        with({std::string("integrator.method=") + method_name(m), fmt::format("integrator.dt={:.17g}", 0.95 * limit)}));
    INFO("at 0.95 of the limit: '" << below << "'");
    CHECK((below.empty() || below.find("stability limit") != std::string::npos ||
           below.find("energy error") != std::string::npos));
  }
}

TEST_CASE("Matrix: a dt below the static limit but beyond the impact-compressed one is refused, naming the impact") {
  const auto ov = with({"impulse.velocity=1"});
  Scene s = test::scene_with(ov);
  const TimeStepChoice t = choose_time_step(build_chain_1d(s), s);
  REQUIRE(t.k_impulse_max > t.k_static_max);
  // Static-only bound: the Gershgorin bound with the ground-state overlaps alone.
  ColumnModel m = build_chain_1d(s);
  const double static_limit = 2.0 / stiffness_bound(m, [&](std::size_t c) { return m.delta0[c]; }).omega_max;
  REQUIRE(static_limit > 1.05 * t.stability_dt);
  const double dt = 0.5 * (static_limit + t.stability_dt);
  CHECK_THAT(test::failure_of(with({"impulse.velocity=1", fmt::format("integrator.dt={:.17g}", dt)})),
             Contains("stability limit") && Contains("impact-compressed"));
}

TEST_CASE("Matrix: the start-up impact estimate bounds the stiffness the pulse really reaches") {
  for (double n : {2.5, 3.0, 6.0, 10.0})
    for (double v : {0.1, 1.0, 10.0}) {
      Scene s = test::scene_with(with({fmt::format("physics.n={}", n), fmt::format("physics.a={:.6g}", a_for_overlap(n, 0.02)),
                                       fmt::format("impulse.velocity={}", v)}));
      ColumnModel m = build_chain_1d(s);
      const TimeStepChoice t = choose_time_step(m, s);
      ColumnState st = make_rest_state(m);
      st.vz[m.rows - 1] = -v;
      Stepper stepper(m, StepConfig{Method::Verlet, t.dt, false, 32});
      stepper.prepare(st);
      double worst = 0;
      for (int k = 0; k * t.dt < 3.0; ++k) {  // the first collisions and the pulse's first ~100 grains
        stepper.step(st);
        if (k % 4 == 0) worst = std::max(worst, stiffness_bound(m, st).omega_max);
      }
      INFO("n = " << n << ", v = " << v << ": estimated ω_max " << t.omega_max << ", reached " << worst);
      CHECK(worst <= t.omega_max);
      CHECK(worst > 0.5 * t.omega_max);  // and not absurdly pessimistic
    }
}

TEST_CASE("Matrix: a pulse that compresses contacts beyond the start-up estimate is stopped by the run-time check") {
  // dt just below the static limit of the stiffest (deepest) contacts: the pulse adds compression there.
  const auto base = std::vector<std::string>{"column.grains=400", "run.until_depth=390", "analysis.fit_to=300",
                                             "impulse.velocity=0.05"};
  Scene s = test::scene_with(base);
  const double limit = choose_time_step(build_chain_1d(s), s).stability_dt;
  auto ov = base;
  ov.push_back(fmt::format("integrator.dt={:.17g}", 0.99 * limit));
  CHECK_THAT(test::failure_of(ov), Contains("beyond the stability limit") && Contains("compressed it beyond the start-up") &&
                                       Contains("lower integrator.dt"));
  // Without energy samples (where the check runs) the blow-up is caught by the front tracker as non-finite speeds
  // or, once samples resume, by the energy threshold.
  ov.push_back("run.energy_every=1000");
  const std::string late = test::failure_of(ov);
  INFO(late);
  CHECK((late.find("non-finite") != std::string::npos || late.find("stability limit") != std::string::npos ||
         late.find("energy error") != std::string::npos));
}

TEST_CASE("Matrix: mass ratios 1e-2…1e2 (per-grain masses via build_chain_1d): dt follows the lightest grain, error bounded") {
  // The impure-columns builder is not on main yet: masses are passed to build_chain_1d directly.
  for (double ratio : {1e-2, 1e-1, 10.0, 1e2}) {
    Scene s = test::scene_with(with({"impulse.velocity=0.05"}));
    std::vector<double> mass(kGrains, 1.0);
    std::mt19937_64 rng(7);
    std::bernoulli_distribution defect(0.3);
    for (int i = 1; i < kGrains - 1; ++i)
      if (defect(rng)) mass[i] = ratio;
    ColumnModel m = build_chain_1d(s, mass);
    const TimeStepChoice t = choose_time_step(m, s);
    ColumnState st = make_rest_state(m);
    st.vz[m.rows - 1] = -0.05;
    const double injected = 0.5 * m.mass[m.rows - 1] * 0.05 * 0.05;
    Stepper stepper(m, StepConfig{Method::Verlet, t.dt, true, 32});
    stepper.prepare(st);
    const double e0 = measure_energy(m, st).total;
    double worst = 0;
    const long steps = std::lround(6.0 / t.dt);  // ~ the time the pulse needs for 250 pristine grains
    for (long k = 1; k <= steps; ++k) {
      stepper.step(st);
      if (k % 50 == 0) worst = std::max(worst, std::fabs(measure_energy(m, st).total - e0) / injected);
    }
    INFO("mass ratio " << ratio << ": dt " << t.dt << " (ω_max " << t.omega_max << "), energy error " << worst);
    REQUIRE(std::isfinite(worst));
    CHECK(worst < kEnergyBound);
    CHECK(worst > 0);
    if (ratio < 1) {
      // Light grains are stiffer oscillators: the limit shrinks like sqrt(m_min).
      Scene p = s;
      const double pristine = choose_time_step(build_chain_1d(p), p).stability_dt;
      CHECK(t.stability_dt == Approx(pristine * std::sqrt(ratio)).epsilon(0.1));
    }
  }
}

TEST_CASE("Matrix 2D: n = 5/2 and 6, weak and strong, complete with a bounded error and exact left–right symmetry") {
  for (auto [n, a] : {std::pair{2.5, 1e4}, std::pair{6.0, 1e8}})
    for (double v : {0.01, 1.0}) {
      Simulation sim(test::scene_with({"column.dimension=2", "column.grains=150", "run.until_depth=120", "analysis.fit_from=10",
                                       "analysis.fit_to=100", fmt::format("physics.n={}", n), fmt::format("physics.a={:g}", a),
                                       fmt::format("impulse.velocity={}", v)}));
      INFO("2D n = " << n << ", v = " << v);
      REQUIRE(test::run_to_end(sim) == "");
      CHECK(sim.stats().energy_drift_max < kEnergyBound);
      CHECK(sim.stats().sideways_ke_max == 0.0);
      CHECK(sim.stats().symmetry_broken_time < 0);
    }
}

TEST_CASE("Matrix: a run that cannot reach its depth stops, naming the cause, instead of running to max_time") {
  // The deepest free grain is at depth N − 2; the pulse reflects from the fixed bottom before reaching N − 1.
  const std::string why = test::failure_of({"column.grains=300", "run.until_depth=299", "analysis.fit_from=20",
                                            "analysis.fit_to=200"});
  CHECK_THAT(why, Contains("cannot reach run.until_depth") && Contains("lower run.until_depth"));
}

TEST_CASE("Matrix: heavy mass defects that would compact the ground state beyond r_c/2 are refused, naming defects.mass_ratio") {
  // 300 grains, n = 5/2, a = 1e4: δ_max = 0.0024 pristine; every grain 1e4 times heavier gives
  // (1e4)^(2/3) × 0.0024 ≈ 1.1 r_c. Before the mean mass entered the check this column ran to the end.
  CHECK_THAT(scene_error(with({"defects.mass_fraction=1", "defects.mass_ratio=1e4"})),
             Contains("compaction beyond r_c/2") && Contains("defects.mass_ratio"));
  // 100 times heavier: δ ≈ 0.052, below the warning band, and the run completes bounded.
  Simulation sim(test::scene_with(with({"defects.mass_fraction=1", "defects.mass_ratio=100"})));
  REQUIRE(test::run_to_end(sim) == "");
  CHECK(sim.stats().energy_drift_max < kEnergyBound);
}

TEST_CASE("Matrix 2D: a load the flattening rows cannot carry is refused by the scene, not by the lattice builder") {
  // W = 8, 300 rows, n = 5/2: with cos θ fixed at √3/2 a = 4 looked like δ_max = 0.31 (warned); the rows' real
  // capacity a n δ^(n−1) cos θ(δ), sin θ = (r_c/2)/(r_c − δ), peaks below the bottom load, so no ground state
  // exists (the builder used to throw a bare domain_error).
  const std::vector<std::string> col = {"column.dimension=2", "column.grains=300", "run.until_depth=50",
                                        "analysis.fit_from=5", "analysis.fit_to=40"};
  auto with_a = [&](const char* a) {
    auto ov = col;
    ov.push_back(a);
    return ov;
  };
  CHECK_THAT(scene_error(with_a("physics.a=4")), Contains("physics.a") && Contains("compaction beyond r_c/2"));
  // a = 6 is carried (δ ≈ 0.26): warned, citing the condition, and the run completes.
  Scene s = test::scene_with(with_a("physics.a=6"));
  REQUIRE(s.warnings.size() == 1);
  CHECK_THAT(s.warnings[0], Contains("≪ r_c/2"));
  Simulation sim(s);
  CHECK(test::run_to_end(sim) == "");
}

TEST_CASE("Matrix 2D: voids at the 12.5 % limit complete with a bounded error and report the symmetry they break") {
  // W = 8: one void per row, the most the key allows; the voids break left–right symmetry from the start,
  // so the run must say so (symmetry_broken_time ≥ 0) rather than pass for a symmetric lattice.
  for (double v : {0.01, 1.0}) {
    Simulation sim(test::scene_with({"column.dimension=2", "column.grains=150", "run.until_depth=120", "analysis.fit_from=10",
                                     "analysis.fit_to=100", "defects.void_fraction=0.125", fmt::format("impulse.velocity={}", v)}));
    INFO("v = " << v);
    REQUIRE(test::run_to_end(sim) == "");
    CHECK(sim.stats().energy_drift_max < kEnergyBound);
    CHECK(sim.stats().energy_drift_max > 0);
    CHECK(sim.stats().sideways_ke_max > 0);
    CHECK(sim.stats().symmetry_broken_time >= 0);
  }
  CHECK_THAT(scene_error({"column.dimension=2", "column.grains=150", "run.until_depth=120", "analysis.fit_from=10",
                          "analysis.fit_to=100", "defects.void_fraction=0.13"}),
             Contains("defects.void_fraction"));
}

// Issue 15: with 30 % of the grains 100 times heavier and a strong kick, a heavy kicked surface grain stays the
// fastest grain of the column long after the pulse has left it; a front defined by the fastest row alone stayed
// at depth 0 and the run went on towards run.max_time. Now the leading edge carries on, and the run either
// completes or stops at once saying that the paper's front (the fastest row) stayed behind the pulse.
TEST_CASE("Matrix: strong kicks on heavy (×100) and light (×0.01) defects end soon, completed or with the lost front named") {
  for (double ratio : {100.0, 0.01}) {
    const Scene s = test::scene_with({"column.grains=2000", "defects.mass_fraction=0.3",
                                      fmt::format("defects.mass_ratio={}", ratio), "impulse.velocity=1",
                                      "analysis.fit_from=20", "analysis.fit_to=1500"});
    Simulation sim(s);
    const std::string why = test::run_to_end(sim);
    INFO("mass ratio " << ratio << ": " << (why.empty() ? "completed" : why));
    CHECK(sim.stats().energy_drift_max < kEnergyBound);
    CHECK(sim.leading_edge_depth() >= sim.front_depth());
    // ∫ dz / c0(z) with the mean mass (Eq. 18), from c0 at 100 depths: the time sound needs to get there.
    double t_c0 = 0;
    for (int k = 0; k < 100; ++k) {
      const double z0 = s.run.until_depth * k / 100.0, z1 = s.run.until_depth * (k + 1) / 100.0;
      t_c0 += (z1 - z0) / sim.c0_at_depth(std::max(1.0, 0.5 * (z0 + z1)));
    }
    INFO("t = " << sim.state().time << ", ∫ dz/c0 = " << t_c0);
    if (why.empty()) {
      CHECK(sim.front_depth() >= s.run.until_depth);
      CHECK(sim.state().time < 3.0 * t_c0);  // the front got there at about c0, not by crawling
      CHECK(sim.state().time > t_c0 / 3.0);
    } else {
      CHECK_THAT(why, Contains("the fastest row (the paper's pulse front)") && Contains("behind the pulse's leading edge"));
      CHECK(sim.state().time < t_c0);  // said as soon as it happened
    }
  }
}

TEST_CASE("Matrix 2D: a strong kick on 30 % heavy (×100) grains (W = 6, n = 3) ends soon, with a named stop when the surface stays fastest") {
  // 150 rows: the pulse reaches the bottom while the heavy kicked surface grains stay the fastest row (the
  // paper's front), so c(z) cannot be read to run.until_depth; the run must say so within a few crossing times.
  Simulation sim(test::scene_with({"column.dimension=2", "column.width=6", "column.grains=150", "physics.n=3",
                                   "physics.a=1e5", "defects.mass_fraction=0.3", "defects.mass_ratio=100",
                                   "impulse.velocity=1", "analysis.fit_from=10", "analysis.fit_to=100"}));
  const std::string why = test::run_to_end(sim);
  INFO(why << " (t = " << sim.state().time << ", expected " << sim.expected_duration() << ")");
  if (why.empty()) {
    CHECK(sim.front_depth() >= sim.scene().run.until_depth);
  } else {
    CHECK_THAT(why, Contains("the fastest row") && Contains("leading edge reached the bottom") &&
                        Contains("lower run.until_depth"));
    CHECK(sim.leading_edge_depth() >= 140);
  }
  CHECK(sim.state().time < 3 * sim.expected_duration());
  CHECK(sim.stats().energy_drift_max < kEnergyBound);
}

TEST_CASE("Matrix: a pulse trapped by grains a million times heavier stops as a named stall, soon, with a remedy") {
  Simulation sim(test::scene_with({"column.grains=2000", "defects.mass_fraction=0.3", "defects.mass_ratio=1e6",
                                   "physics.a=1e9", "impulse.velocity=1", "analysis.fit_from=20", "analysis.fit_to=1500"}));
  const std::string why = test::run_to_end(sim);
  INFO(why);
  CHECK(sim.status() == RunStatus::Failed);
  CHECK_THAT(why, Contains("the pulse front stalled at depth") && Contains("Lower run.until_depth") &&
                      Contains("defects.mass_ratio"));
  // The guard's patience is the time sound needs to cross 50 rows plus a tenth of the run: seconds, not max_time.
  CHECK(sim.state().time < 10.0);
  CHECK(sim.leading_edge_depth() < 100);
}

TEST_CASE("Matrix 2D: sideways noise of 1e-6 (whole column moving) does not capture the leading edge") {
  // The edge's threshold is at least 10 × the median row speed ahead of it, so noise everywhere is not a pulse:
  // the edge leads the fastest row by what the pulse's precursor gives it in the noiseless column.
  auto largest_lead = [](double noise) {
    Simulation sim(test::scene_with({"column.dimension=2", "column.grains=300", fmt::format("impulse.sideways_noise={}", noise),
                                     "run.active_region=false", "analysis.fit_from=10", "analysis.fit_to=200"}));
    double lead = 0;
    while (!sim.finished()) {
      sim.advance(200);
      const auto& f = sim.front_track().back();
      lead = std::max(lead, f.edge - f.depth);
    }
    CHECK(sim.status() == RunStatus::Completed);
    return lead;
  };
  const double quiet = largest_lead(0.0), noisy = largest_lead(1e-6);
  INFO("largest lead of the edge over the fastest row: " << quiet << " rows without noise, " << noisy << " with");
  CHECK(noisy <= quiet + 5);  // noise would put the edge at the bottom, 270 rows ahead at the start
}

// 3D (4 × 4 layers): the stiff, strong, heavy and voided cases of the 1D/2D matrix. Each ends completed with a
// bounded error, or with a stop that names its cause — never silent garbage or a run to max_time.
TEST_CASE("Matrix 3D: stiff (n = 10), strong (v = 1), heavy defects (×100) and 12.5 % voids end bounded or named") {
  const std::vector<std::string> col = {"column.dimension=3", "column.width=4", "column.breadth=4", "column.grains=100",
                                        "run.until_depth=80", "analysis.fit_from=10", "analysis.fit_to=70"};
  struct Case {
    const char* what;
    std::vector<std::string> keys;
    bool may_stop;  // heavy kicked surface grains may leave the fastest row behind (named stop)
  };
  const std::vector<Case> cases = {
      {"n = 10, weak", {"physics.n=10", "physics.a=1e20"}, false},
      {"n = 10, strong", {"physics.n=10", "physics.a=1e20", "impulse.velocity=1"}, false},
      {"n = 5/2, strong", {"impulse.velocity=1"}, false},
      {"voids 12.5 %, weak", {"defects.void_fraction=0.125"}, false},
      {"voids 12.5 %, strong", {"defects.void_fraction=0.125", "impulse.velocity=1"}, false},
      {"30 % ×100 heavy, strong", {"defects.mass_fraction=0.3", "defects.mass_ratio=100", "impulse.velocity=1"}, true},
      {"30 % ×0.01 light, strong", {"defects.mass_fraction=0.3", "defects.mass_ratio=0.01", "impulse.velocity=1"}, true},
  };
  for (const Case& c : cases) {
    auto ov = col;
    ov.insert(ov.end(), c.keys.begin(), c.keys.end());
    Simulation sim(test::scene_with(ov));
    const std::string why = test::run_to_end(sim);
    INFO("3D " << c.what << ": " << (why.empty() ? "completed" : why) << ", energy error " << sim.stats().energy_drift_max);
    if (!why.empty()) {
      CHECK(c.may_stop);
      CHECK_THAT(why, Contains("fastest row") || Contains("stalled"));
      CHECK(sim.state().time < 0.1 * sim.scene().run.max_time);
      continue;
    }
    CHECK(sim.stats().energy_drift_max < kEnergyBound);
    CHECK(std::isfinite(sim.stats().energy_drift_max));
  }
  // A load the flattening layers cannot carry has no ground state: refused by the scene, naming physics.a.
  auto soft = col;
  soft.push_back("physics.a=1");
  CHECK_THAT(scene_error(soft), Contains("physics.a") && Contains("no ground state"));
}
