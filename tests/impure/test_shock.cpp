#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <memory>
#include <random>

#include "analysis/shock.hpp"
#include "builder/ground_state.hpp"
#include "helpers.hpp"
#include "observers/speed_profile.hpp"

using namespace gp;
using namespace gp::test;

namespace {
std::vector<std::string> shock_scene(double a, double v) {
  return {"column.grains=6000", "run.until_depth=5600", "analysis.fit_from=100", "analysis.fit_to=4500",
          "analysis.window=0.2", "physics.n=3", "physics.a=" + std::to_string(a), "impulse.velocity=" + std::to_string(v)};
}
struct ShockRun {
  Simulation sim;
  std::vector<double> f0, fm;
  explicit ShockRun(const Scene& s) : sim(s) {
    PeakForceProbe probe(sim.model());
    while (!sim.finished()) {
      sim.advance(4);
      probe.sample(sim.model(), sim.state(), sim.front_track().back().row);
    }
    f0 = probe.static_force(), fm = probe.peak_force();
  }
};
double paper_eq14(double z) {
  return 0.04107 + 0.2519 * std::exp(-0.0003244 * z) + 0.4527 * std::exp(-0.001911 * z) + 0.8019 * std::exp(-0.01019 * z);
}
}  // namespace

// n = 3, v = 1 at a = 3.6e5 (Π ≈ 6e5, physics.md), 6000 grains.
TEST_CASE("Shock excess ξ(z) (n = 3, v = 1) is positive, decreases with depth, and falls below 12 % of ξ(100) by z = 4500") {
  ShockRun strong(scene_with(shock_scene(3.6e5, 1.0)));
  Simulation weak(scene_with(shock_scene(3.6e5, 0.01)));
  run_to_end(weak);
  const auto depths = log_spaced_depths(10, 4500, 8);
  const auto xi = xi_profile(strong.sim, weak, depths);
  REQUIRE(xi.size() >= depths.size() - 1);
  for (std::size_t i = 0; i < xi.size(); ++i) {
    INFO("z = " << xi[i].z << " ξ = " << xi[i].xi);
    CHECK(xi[i].xi > 0);
    if (i >= 1) CHECK(xi[i].xi < xi[i - 1].xi);  // an eighth of a decade apart: well above the ~1e-3 noise of c
  }
  auto at = [&](double z) { return strong.sim.speed_at(z).c / weak.speed_at(z).c - 1.0; };
  std::printf("shock: xi(100) = %.4f (Eq. 14: %.4f), xi(1000) = %.4f (%.4f), xi(5000) = %.4f (%.4f)\n", at(100), paper_eq14(100),
              at(1000), paper_eq14(1000), xi.back().xi, paper_eq14(xi.back().z));
  CHECK(xi.back().xi < 0.12 * at(100));
}

// physics.md: Eq. (14) is reproduced "to a few per cent" at Π ≈ 6e5. Measured at the 11 depths
// 100 … 4500 (6 per decade): ξ/ξ_Eq14 − 1 from −1.8 % to −3.6 % (the paper's a is not stated,
// 3.6e5 is a fit); band 6 % (1.7× the largest, within 2×); was 10 %.
// Nesterenko's long-wave ξ from the measured F_m/F0 at the same depths: ξ_N/ξ − 1 from −2.7 %
// (z = 4500) to −4.9 % (z = 146), always low; absolute ξ_N − ξ from −0.039 (z = 146) to
// −0.0027 (z = 4500). Part of it is the probe: F_m sampled every 4 steps under-reads the peak
// (sampling every step, measured: −4.5 % at z = 146, −2.7 % at 4500, 1.5× the run time); the
// rest is the long-wave theory's own error for a pulse a few grains wide. Band 8 % of ξ (1.6×
// the largest, within 2×); was 0.02 + 0.1 ξ, i.e. 0.030 at z = 4500 where the offset is 0.0027.
TEST_CASE("At a = 3.6e5 the measured ξ(z) reproduces the paper's Eq. (14) within 6 %, and Nesterenko's ξ from the measured force amplitude within 8 %, for 100 ≤ z ≤ 4500") {
  ShockRun strong(scene_with(shock_scene(3.6e5, 1.0)));
  Simulation weak(scene_with(shock_scene(3.6e5, 0.01)));
  run_to_end(weak);
  for (const auto& p : xi_profile(strong.sim, weak, log_spaced_depths(100, 4500, 6))) {
    INFO("z = " << p.z << " ξ = " << p.xi << " Eq. 14: " << paper_eq14(p.z));
    std::printf("shock z = %.0f: xi/xi_Eq14 - 1 = %+.4f\n", p.z, p.xi / paper_eq14(p.z) - 1);
    CHECK(std::fabs(p.xi / paper_eq14(p.z) - 1) < 0.06);
  }
  // And Nesterenko's long-wave theory from the measured force amplitude (PeakForceProbe: the
  // bond below the grain at depth z, so F0 carries z + 1 grains; one grain's shift in ξ is
  // ~1e-3 of ξ at z = 100).
  for (double z : log_spaced_depths(100, 4500, 6)) {
    const int i = int(std::lround(z));
    const double fr = strong.fm[i] / strong.f0[i];
    const double xi_n = nesterenko_speed_ratio(fr, 3.0) - 1.0;
    const double xi = strong.sim.speed_at(z).c / weak.speed_at(z).c - 1.0;
    INFO("z = " << z << " f_r = " << fr << " ξ_Nesterenko = " << xi_n << " ξ = " << xi);
    std::printf("shock z = %.0f: f_r = %.3f, xi_N/xi - 1 = %+.4f (xi_N - xi = %+.5f)\n", z, fr, xi_n / xi - 1, xi_n - xi);
    CHECK(std::fabs(xi_n - xi) < 0.08 * xi);
  }
}

TEST_CASE("Nesterenko's speed ratio: physics.md's Hertz form for n = 5/2, sqrt((√f_r + 2)/3) for n = 3, → 1 as f_r → 1") {
  for (double fr : {1.001, 1.5, 2.0, 8.0, 100.0, 1e4}) {
    const double s = std::pow(fr, 2.0 / 3.0);
    const double hertz = (1.0 / (s - 1.0)) * std::sqrt((4.0 / 15.0) * (3.0 + 2.0 * std::pow(fr, 5.0 / 3.0) - 5.0 * s));
    CHECK(nesterenko_speed_ratio(fr, 2.5) == Approx(hertz).epsilon(1e-9));
    CHECK(nesterenko_speed_ratio(fr, 3.0) == Approx(std::sqrt((std::sqrt(fr) + 2.0) / 3.0)).epsilon(1e-9));
  }
  CHECK(nesterenko_speed_ratio(1.0, 2.5) == 1.0);
  // Continuous across the small-amplitude series branch.
  CHECK(nesterenko_speed_ratio(1.0 + 1e-7, 2.5) == Approx(nesterenko_speed_ratio(1.0 + 1e-5, 2.5)).epsilon(1e-5));
  CHECK(nesterenko_speed_ratio(1.0 + 1e-7, 2.5) > 1.0);
}

// Two depth conventions side by side (physics.md "Depth convention"): c0(z) is that of the
// contact carrying z grains (the one above the grain at depth z), while PeakForceProbe indexes
// the bonds *below* the grain at depth z, which carry z + 1. Nesterenko's f_r = F_m/F0 is one
// bond's ratio either way; this pins the probe's convention down so the two are not confused.
TEST_CASE("PeakForceProbe's F0(z) is the static force of the bonds below the grain (row) at depth z: the load of z + 1 grains (rows)") {
  for (int dim : {1, 2}) {
    Scene s = scene_with({"column.dimension=" + std::to_string(dim), "column.width=8", "column.grains=400", "run.until_depth=300",
                          "analysis.fit_to=250"});
    const ColumnModel m = dim == 1 ? build_chain_1d(s) : build_lattice_2d(s);
    const PeakForceProbe probe(m);
    for (int z : {0, 1, 10, 100, 398}) {
      INFO(dim << "D z = " << z);
      // 1D: the force itself; 2D: per bond a n δ^(n−1) cos θ = m g (load)/2, cos θ from the bond.
      double load = probe.static_force()[z] / 0.01;
      if (dim == 2) {
        const int c = m.contact_row_begin[m.row_of_depth(z + 1)] + (m.row_of_depth(z + 1) >= 1 ? m.width : 0);
        load *= 2.0 * m.d0z[c] / m.r0[c];
      }
      CHECK(load == Approx(z + 1.0).epsilon(1e-12));
    }
  }
}

// d ln y / d ln z by least squares over ±0.25 decade: exact (to round-off) for a power law; for
// the broken power law y = z^−0.2 (1 + z/100)^−0.6, whose local slope −0.2 − 0.6 z/(z + 100) is
// written out here, it averages the slope over the window (measured worst deviation 0.0023 at 16
// points per decade, where the slope changes fastest, z ≈ 100); band 0.005.
TEST_CASE("Local log slope: exact for a power law, within 0.005 of the analytic slope of a broken power law (±0.25 decade windows)") {
  const auto z = log_spaced_depths(10, 10000, 16);
  std::vector<double> pow_law, broken;
  for (double x : z) pow_law.push_back(3.0 * std::pow(x, -0.7)), broken.push_back(std::pow(x, -0.2) * std::pow(1 + x / 100, -0.6));
  const auto s1 = local_log_slope(z, pow_law, 0.25), s2 = local_log_slope(z, broken, 0.25);
  double worst = 0;
  for (std::size_t i = 0; i < z.size(); ++i) {
    CHECK(s1[i] == Approx(-0.7).epsilon(1e-9));
    if (z[i] < 10 * std::pow(10, 0.25) || z[i] > 10000 / std::pow(10, 0.25)) continue;  // full windows only
    worst = std::max(worst, std::fabs(s2[i] - (-0.2 - 0.6 * z[i] / (z[i] + 100))));
  }
  INFO("worst |local slope − analytic| of the broken power law: " << worst);
  CHECK(worst < 0.005);
}

// The power-law test on inputs of known form, with 0.3 % noise (like measured ξ at z ≤ 1e4: the
// exponential-sum fit to v = 1 leaves 0.3–0.8 % relative residuals): a power law must come out
// with no curvature (|c2| < 3σ in at least 19 of 20 draws; measured 0.2–2.3σ) and a power-law
// rms residual at the noise (within the χ² 99.9 % range); the paper's Eq. (14) must come out
// curved (|c2| > 20σ; measured 36–42σ over the 20 draws) with a power-law residual over 10× the
// exponential sum's (measured 26–44×).
TEST_CASE("analyse_xi_shape tells a power law (log curvature within 3σ of 0) from the paper's Eq. (14) (curvature beyond 20σ, power-law residual over 10× the exponential sum's)") {
  const auto z = log_spaced_depths(100, 10000, 16);
  std::mt19937_64 rng(5);
  std::normal_distribution<double> noise(0.0, 0.003);
  int curved_within_3sigma = 0;
  for (int trial = 0; trial < 20; ++trial) {
    std::vector<double> pl, eq;
    for (double x : z) pl.push_back(2.0 * std::pow(x, -0.6) * (1 + noise(rng))), eq.push_back(paper_eq14(x) * (1 + noise(rng)));
    const XiShape a = analyse_xi_shape(z, pl, 100, 10000, 3), b = analyse_xi_shape(z, eq, 100, 10000, 3);
    INFO("trial " << trial << ": power law c2 = " << a.log_curvature << " ± " << a.log_curvature_err << ", rms " << a.power_rms_ln
                  << "; Eq. 14 c2 = " << b.log_curvature << " ± " << b.log_curvature_err << ", power rms " << b.power_rms_ln << ", exp rms "
                  << b.exp_rms_ln);
    CHECK(a.power_law.slope == Approx(-0.6).margin(0.005));
    CHECK(a.power_rms_ln > 0.6 * 0.003);  // the χ² 99.9 % range of an rms over 33 points, 31 degrees of freedom
    CHECK(a.power_rms_ln < 1.4 * 0.003);
    curved_within_3sigma += std::fabs(a.log_curvature) < 3 * a.log_curvature_err;
    CHECK(std::fabs(b.log_curvature) > 20 * b.log_curvature_err);
    CHECK(b.power_rms_ln > 10 * b.exp_rms_ln);
  }
  CHECK(curved_within_3sigma >= 19);  // 3σ: 99.7 % for Gaussian noise
}

// ξ's limit as z → 0 (analysis/shock.hpp): with no static load a chain of V = a δ^n has no scale
// of its own, so a kick v gives the solution of a kick v_w rescaled, speeds by (v/v_w)^((n−2)/n).
// With g = 0 that holds at every depth and the program's run is an exact rescaling (dt follows
// the impulse's stiffness): the ratio of the v = 1 and v = 0.01 fronts' speeds equals the
// prediction to 4e-15 at z = 20–200 (measured); band 1e-9, round-off. (At z = 3–5 the c(z)
// windows reach the first samples after the kick, 1 % off for n = 3: not checked.) The ξ of
// Fig. 7 (g = 0.01) stays below this limit (test_fig_pulse_spectra_shocks.cpp).
TEST_CASE("Without gravity the speeds of two kicks differ by exactly (v1/v2)^((n−2)/n) at every depth (n = 5/2, 3, 6): the finite limit of ξ as z → 0") {
  for (double n : {2.5, 3.0, 6.0}) {
    auto front = [&](double v) {
      auto s = std::make_unique<Simulation>(scene_with({"column.grains=400", "run.until_depth=300", "analysis.fit_from=10", "analysis.fit_to=200",
                                                        "analysis.window=0.2", "physics.g=0", "physics.n=" + std::to_string(n),
                                                        "physics.a=" + std::to_string(std::pow(3.6e5, n / 3)), "impulse.velocity=" + std::to_string(v)}));
      run_to_end(*s);
      return s;
    };
    const auto strong = front(1.0), weak = front(0.01);
    const double predicted = std::pow(100.0, (n - 2) / n);
    for (double z : {20.0, 50.0, 100.0, 200.0}) {
      const double ratio = strong->speed_at(z).c / weak->speed_at(z).c;
      INFO("n = " << n << ", z = " << z << ": c(v = 1)/c(v = 0.01) = " << ratio << ", (v1/v2)^((n−2)/n) = " << predicted);
      CHECK(std::fabs(ratio / predicted - 1) < 1e-9);
      CHECK(shallow_xi_limit(1.0, 0.01, n) == Approx(predicted - 1).epsilon(1e-12));
    }
  }
}
