#include <catch2/catch.hpp>

#include <cmath>

#include "helpers.hpp"
#include "run/simulation.hpp"

using namespace gp;

namespace {
Simulation& run_to_end(Simulation& sim) {
  while (!sim.finished()) sim.advance(1000000);
  return sim;
}
void check_speed_matches_c0(const Simulation& sim, double from_depth, double tol) {
  for (const auto& p : sim.speed_profile()) {
    if (p.depth < from_depth) continue;
    INFO("depth " << p.depth << " c " << p.c << " c0 " << p.c0);
    CHECK(std::fabs(p.c / p.c0 - 1.0) < tol);
  }
}
}  // namespace

TEST_CASE("1D weak pulse, n = 5/2: slope 1/6 within 0.02 and c/c0 within 1% below depth 300") {
  Scene s = load_scene(GP_SOURCE_DIR "/assets/scenes/1d_hertz_weak.toml");
  Simulation sim(s);
  run_to_end(sim);
  auto fit = sim.fit();
  INFO("slope " << fit.slope << " ± " << fit.slope_err << " over " << fit.from << "–" << fit.to);
  CHECK(fit.to > 5000);
  CHECK(std::fabs(fit.slope - 1.0 / 6.0) < 0.02);
  check_speed_matches_c0(sim, 300, 0.01);
}

TEST_CASE("1D weak pulse, n = 6: slope 2/5 within 0.02 and c/c0 within 1% below depth 300") {
  Scene s = load_scene(GP_SOURCE_DIR "/assets/scenes/1d_n6_weak.toml");
  Simulation sim(s);
  run_to_end(sim);
  auto fit = sim.fit();
  INFO("slope " << fit.slope << " ± " << fit.slope_err);
  CHECK(std::fabs(fit.slope - 0.4) < 0.02);
  check_speed_matches_c0(sim, 300, 0.01);
}

TEST_CASE("2D weak pulse (W = 8), n = 5/2: slope 1/6 within 0.03, plane-wave c0 within 1%") {
  Scene s = load_scene(GP_SOURCE_DIR "/assets/scenes/2d_hertz_weak.toml");
  Simulation sim(s);
  run_to_end(sim);
  auto fit = sim.fit();
  INFO("slope " << fit.slope << " ± " << fit.slope_err);
  CHECK(std::fabs(fit.slope - 1.0 / 6.0) < 0.03);
  check_speed_matches_c0(sim, 300, 0.01);
  CHECK(sim.stats().symmetry_broken_time < 0);
}

TEST_CASE("2D weak pulse (W = 8), n = 6: slope 2/5 within 0.03") {
  Scene s = load_scene(GP_SOURCE_DIR "/assets/scenes/2d_n6_weak.toml", {"column.grains=1000", "run.until_depth=900",
                                                                         "analysis.fit_to=800"});
  Simulation sim(s);
  run_to_end(sim);
  auto fit = sim.fit();
  INFO("slope " << fit.slope << " ± " << fit.slope_err);
  CHECK(std::fabs(fit.slope - 0.4) < 0.03);
}

TEST_CASE("Strong pulse is faster than weak at shallow depth and converges to it at depth") {
  Scene weak = load_scene(GP_SOURCE_DIR "/assets/scenes/1d_hertz_weak.toml");
  Scene strong = load_scene(GP_SOURCE_DIR "/assets/scenes/1d_hertz_strong.toml");
  Simulation sw(weak), ss(strong);
  run_to_end(sw);
  run_to_end(ss);
  auto xi = [&](double z) { return ss.speed_at(z).c / sw.speed_at(z).c - 1.0; };
  INFO("xi(100) " << xi(100) << " xi(1000) " << xi(1000) << " xi(8000) " << xi(8000));
  CHECK(xi(100) > 0.1);               // a v = 0.5 kick runs well ahead of sound near the surface
  CHECK(xi(1000) < xi(100));
  CHECK(xi(8000) < xi(1000));         // and relaxes toward it as the static force grows
  CHECK(xi(8000) < 0.5 * xi(100));
}
