// Weak-pulse speeds against the reference c0(z) of tests/reference/c0_reference.hpp (the
// formula written out from physics.md; not the program's c0_pristine), and log–log slopes
// against the slope of that reference over the same depths.
//
// How precise the measurement is (measured on these scenes, Verlet, auto dt; the runs are
// deterministic, so the numbers below are what every run gives on this build):
// - c/c0 − 1 is a systematic lag or lead of the fastest-grain front, not noise: it shrinks
//   smoothly with depth (physics.md: a single-grain kick's fastest grain runs at c0 with a
//   lag that shrinks with depth). Each band is about 2× the largest |c/c0 − 1| measured in
//   its depth range (the comment beside it gives the measurement).
// - The fit's nominal standard error is not honest on its own: its residuals are the smooth
//   c/c0 trend, correlated from one depth to the next (lag-1 autocorrelation 0.3–0.7, so the
//   effective σ is 1.4–2.5× the nominal one), and the slope's offset from the reference is
//   set by that trend (|Δ ln(c/c0)| / ln(z_max/z_min)), 1.6–8 effective σ. Each slope band
//   is therefore ~2–3× the measured offset, stated beside it.
// The front tracker's fastest-row track (which c(z) uses) is meant to stay bit-identical
// for pristine columns while its leading-edge front is added; a band within 2× of its
// measurement is marked so.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <vector>

#include "../reference/c0_reference.hpp"
#include "helpers.hpp"
#include "observers/speed_profile.hpp"
#include "run/simulation.hpp"

using namespace gp;

namespace {
Simulation& run_to_end(Simulation& sim) {
  while (!sim.finished()) sim.advance(1000000);
  return sim;
}

double reference_c0(const Simulation& sim, double z) {
  const auto& p = sim.scene().physics;
  const ref::Law L{p.n, p.a};
  return sim.model().dimension == 1 ? ref::c0_1d(L, p.g, p.mass, z) : ref::c0_2d(L, p.g, p.mass, z);
}

// |c/c0_ref − 1| < tol at every profile depth ≥ from (the last band with from ≤ z applies).
struct Band {
  double from, tol;
};
struct Deviation {
  double z, dev;
};
std::vector<Deviation> check_speed_against_reference(const Simulation& sim, std::vector<Band> bands) {
  std::vector<Deviation> out;
  for (const auto& p : sim.speed_profile()) {
    if (p.depth < bands.front().from) continue;
    double tol = 0;
    for (const auto& b : bands)
      if (p.depth >= b.from) tol = b.tol;
    const double c0 = reference_c0(sim, p.depth);
    const double dev = p.c / c0 - 1.0;
    INFO("depth " << p.depth << " c " << p.c << " c0_ref " << c0 << " c/c0 − 1 = " << dev << " (band " << tol << ")");
    CHECK(std::fabs(p.c0 / c0 - 1.0) < 1e-12);  // the profile's own c0 column is the reference too
    CHECK(std::fabs(dev) < tol);
    out.push_back({p.depth, dev});
  }
  std::printf("%s: c/c0_ref − 1 at", sim.scene().source_name.c_str());
  for (const auto& d : out) std::printf(" %.0f: %+.2e", d.z, d.dev);
  std::printf("\n");
  return out;
}

// Slope of the reference c0(z) over the depths sim.fit() used.
double reference_slope(const Simulation& sim, const PowerLawFit& fit) {
  std::vector<double> z = log_spaced_depths(sim.scene().analysis.fit_from, fit.to, 16), c;
  for (double zz : z) c.push_back(reference_c0(sim, zz));
  return fit_power_law(z, c).slope;
}

double deviation_near(const std::vector<Deviation>& d, double z) {
  const Deviation* best = &d.front();
  for (const auto& x : d)
    if (std::fabs(std::log(x.z / z)) < std::fabs(std::log(best->z / z))) best = &x;
  return best->dev;
}

PowerLawFit report_fit(const Simulation& sim, double slope_ref) {
  const auto fit = sim.fit();
  std::printf("%s: slope %.6f ± %.6f (nominal) over %g–%g (%d points); reference c0 slope %.6f; offset %+.2e\n",
              sim.scene().source_name.c_str(), fit.slope, fit.slope_err, fit.from, fit.to, fit.points, slope_ref, fit.slope - slope_ref);
  return fit;
}
}  // namespace

// Measured: slope 0.166797 ± 0.000036 (nominal; residual lag-1 autocorrelation 0.66, σ_eff ≈
// 8e-5), offset from 1/6 +1.3e-4, from c/c0 rising from 0.9990 (z = 315) to 0.9998 (z = 8570).
// Profile depths: c/c0 − 1 in [−1.22e-3, −4.6e-4] for 100 ≤ z < 1000 (worst at z = 204) and
// [−7.0e-4, −2.3e-4] for z ≥ 1000.
TEST_CASE("1D weak pulse, n = 5/2: slope 1/6 within 4e-4, c/c0_ref within 2.5e-3 below depth 100 (1.5e-3 below 1000), approaching 1 from below") {
  Scene s = load_scene(GP_SOURCE_DIR "/assets/scenes/1d_hertz_weak.toml");
  Simulation sim(s);
  run_to_end(sim);
  const auto fit = sim.fit();
  const double p_ref = reference_slope(sim, fit);
  report_fit(sim, p_ref);
  INFO("slope " << fit.slope << " ± " << fit.slope_err << " over " << fit.from << "–" << fit.to);
  CHECK(fit.to > 5000);
  CHECK(std::fabs(p_ref - 1.0 / 6.0) < 1e-12);  // 1D: c0 ∝ z^(1/6) exactly (load of z grains)
  CHECK(std::fabs(sim.predicted_slope() - 1.0 / 6.0) < 1e-15);
  CHECK(std::fabs(fit.slope - 1.0 / 6.0) < 4e-4);  // 3× the measured offset, 5 σ_eff
  const auto d = check_speed_against_reference(sim, {{100, 2.5e-3}, {1000, 1.5e-3}});  // 2.0× and 2.1× the measured max (within 2×)
  REQUIRE(d.back().z > 8000);
  for (const auto& x : d)
    if (x.z >= 300) CHECK(x.dev < 0);  // from below
  // and towards 1: measured |c/c0 − 1| 2.3e-4 at z = 8570 against 1.03e-3 at z = 315 (ratio 0.23)
  CHECK(std::fabs(d.back().dev) < 0.4 * std::fabs(deviation_near(d, 300)));
}

// Measured: slope 0.398640 ± 0.000118 (nominal; lag-1 autocorrelation 0.72, σ_eff ≈ 3e-4),
// offset from 2/5 −1.36e-3: this weak pulse runs *ahead* of c0 near the surface, c/c0 − 1 =
// +6.1e-3 at z = 115 (+7.4e-3 at the fit's z = 100), +2.6e-3 at 315, +7.8e-4 at 1150, −2e-5
// at 8570 — a smooth trend that biases the slope low by 11 nominal σ.
TEST_CASE("1D weak pulse, n = 6: slope 2/5 within 3e-3, c/c0_ref within 1.2e-2 below depth 100, 5e-3 below 300, 1.6e-3 below 1000, approaching 1 from above") {
  Scene s = load_scene(GP_SOURCE_DIR "/assets/scenes/1d_n6_weak.toml");
  Simulation sim(s);
  run_to_end(sim);
  const auto fit = sim.fit();
  const double p_ref = reference_slope(sim, fit);
  report_fit(sim, p_ref);
  INFO("slope " << fit.slope << " ± " << fit.slope_err);
  CHECK(std::fabs(p_ref - 0.4) < 1e-12);
  CHECK(std::fabs(fit.slope - 0.4) < 3e-3);  // 2.2× the measured offset
  const auto d = check_speed_against_reference(sim, {{100, 1.2e-2}, {300, 5e-3}, {1000, 1.6e-3}});  // each 2× the measured max (within 2×)
  REQUIRE(d.back().z > 8000);
  for (const auto& x : d)
    if (x.z <= 5000) CHECK(x.dev > 0);  // from above
  CHECK(std::fabs(d.back().dev) < 0.1 * std::fabs(deviation_near(d, 300)));  // measured ratio 0.008
}

// Measured: slope 0.165731 ± 0.000112 (nominal; lag-1 autocorrelation 0.30, σ_eff ≈ 1.5e-4);
// the reference c0's own slope over 100–1500 is 0.166092 (1/6 − 5.7e-4: cos θ and the
// pre-stress term grow with depth), offset −3.6e-4 from it. c/c0 − 1 in [−9.6e-4, +3.4e-4]
// for z ≥ 100 (+1.6e-3 at z = 98).
TEST_CASE("2D weak pulse (W = 8), n = 5/2: slope within 8e-4 of the reference c0's (1/6 − 5.7e-4), plane-wave c/c0_ref within 2e-3 below depth 100, lattice symmetric") {
  Scene s = load_scene(GP_SOURCE_DIR "/assets/scenes/2d_hertz_weak.toml");
  Simulation sim(s);
  run_to_end(sim);
  const auto fit = sim.fit();
  const double p_ref = reference_slope(sim, fit);
  report_fit(sim, p_ref);
  INFO("slope " << fit.slope << " ± " << fit.slope_err << ", reference " << p_ref);
  CHECK(fit.to > 1400);
  CHECK(std::fabs(p_ref - (1.0 / 6.0 - 5.7e-4)) < 2e-5);  // the formula's curvature (printed 0.166092)
  CHECK(std::fabs(fit.slope - p_ref) < 8e-4);             // 2.2× the measured offset, 5 σ_eff
  check_speed_against_reference(sim, {{100, 2e-3}});      // 2.1× the measured max (within 2.1×)
  CHECK(sim.stats().symmetry_broken_time < 0);
}

// H = 1000 (the shipped scene's 2000 rows shortened for time). Measured: slope 0.396214 ±
// 0.000200 (nominal; lag-1 autocorrelation 0.51, σ_eff ≈ 3.5e-4); reference slope over 100–800
// 0.399010; offset −2.8e-3, from c/c0 − 1 falling from +6.5e-3 (z = 115) to +1.1e-3 (z = 850),
// as in the 1D n = 6 chain; +2.4e-3 at z = 313.
TEST_CASE("2D weak pulse (W = 8), n = 6: slope within 6e-3 of the reference c0's, plane-wave c/c0_ref within 1.3e-2 below depth 100 and 5e-3 below 300, lattice symmetric") {
  Scene s = load_scene(GP_SOURCE_DIR "/assets/scenes/2d_n6_weak.toml", {"column.grains=1000", "run.until_depth=900",
                                                                         "analysis.fit_to=800"});
  Simulation sim(s);
  run_to_end(sim);
  const auto fit = sim.fit();
  const double p_ref = reference_slope(sim, fit);
  report_fit(sim, p_ref);
  INFO("slope " << fit.slope << " ± " << fit.slope_err << ", reference " << p_ref);
  CHECK(std::fabs(fit.slope - p_ref) < 6e-3);                  // 2.1× the measured offset
  check_speed_against_reference(sim, {{100, 1.3e-2}, {300, 5e-3}});  // 2× the measured max in each range (within 2×)
  CHECK(sim.stats().symmetry_broken_time < 0);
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
