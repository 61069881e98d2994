// Stability limits and phase errors of the fixed-step integrators: from their
// amplification matrices (stepper/mode_analysis.cpp), checked against the
// closed forms where they exist and against the real stepper on a harmonic
// chain, whose highest frequency is computed independently (Eigen).
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include <Eigen/Dense>

#include "sim_helpers.hpp"
#include "stepper/mode_analysis.hpp"

using namespace gp;

TEST_CASE("Verlet's mode response matches its closed form: limit ω dt = 2, phase error (ω dt)²/24") {
  CHECK(stability_limit_omega_dt(Method::Verlet) == 2.0);
  for (double x : {0.01, 0.1, 0.5, 1.5}) {
    const ModeResponse r = mode_response(Method::Verlet, x);
    // Exact: sin(ω̃ dt/2) = ω dt/2, |λ| = 1.
    const double exact = 2.0 * std::asin(x / 2.0) / x - 1.0;
    INFO("x = " << x);
    CHECK(r.phase_error == Approx(exact).epsilon(1e-9));
    CHECK(std::fabs(r.amplitude_error) < 1e-12);
  }
  CHECK(mode_response(Method::Verlet, 0.01).phase_error == Approx(1e-4 / 24).epsilon(1e-4));
  CHECK(mode_response(Method::Verlet, 2.001).spectral_radius > 1.0);
}

TEST_CASE("Yoshida4 is fourth order and symplectic on a mode, and Gear3 damps it") {
  // Phase error ∝ x^4: halving x divides it by 16 (to the next-order term).
  const double y1 = mode_response(Method::Yoshida4, 0.1).phase_error, y2 = mode_response(Method::Yoshida4, 0.05).phase_error;
  CHECK(y1 / y2 == Approx(16.0).epsilon(0.01));
  CHECK(std::fabs(mode_response(Method::Yoshida4, 0.5).amplitude_error) < 1e-12);
  // Gear's principal root lies inside the unit circle: a small damping, ∝ x^6 per step.
  const double g1 = mode_response(Method::Gear3, 0.2).amplitude_error, g2 = mode_response(Method::Gear3, 0.1).amplitude_error;
  CHECK(g1 < 0);
  CHECK(g1 / g2 == Approx(64.0).epsilon(0.02));
}

namespace {
// Trace of Yoshida's triple jump on a unit-frequency mode, multiplied out by hand (independent of mode_analysis.cpp):
// a symplectic 2×2 map (det 1) is stable iff |trace| ≤ 2.
double yoshida_trace(double x) {
  auto kdk = [](double h, double m[4]) {  // [x, v] ← K(h/2) D(h) K(h/2)
    const double a = 1 - h * h / 2, b = h, c = -h * (1 - h * h / 4), d = 1 - h * h / 2;
    m[0] = a, m[1] = b, m[2] = c, m[3] = d;
  };
  const double w1 = 1 / (2 - std::cbrt(2.0)), w0 = 1 - 2 * w1;
  double A[4], B[4], C[4];
  kdk(w1 * x, A), kdk(w0 * x, B), kdk(w1 * x, C);
  const double AB[4] = {A[0] * B[0] + A[1] * B[2], A[0] * B[1] + A[1] * B[3], A[2] * B[0] + A[3] * B[2], A[2] * B[1] + A[3] * B[3]};
  return AB[0] * C[0] + AB[1] * C[2] + AB[2] * C[1] + AB[3] * C[3];
}
}  // namespace

TEST_CASE("Stability limits: Yoshida4 1.57340, Gear3 √2 (bisection on the amplification matrices)") {
  const double ly = stability_limit_omega_dt(Method::Yoshida4), lg = stability_limit_omega_dt(Method::Gear3);
  CHECK(std::fabs(yoshida_trace(0.9999 * ly)) <= 2.0);
  CHECK(std::fabs(yoshida_trace(1.0001 * ly)) > 2.0);
  CHECK(ly == Approx(1.57340).epsilon(1e-5));
  CHECK(lg == Approx(std::sqrt(2.0)).epsilon(1e-8));
  CHECK(mode_response(Method::Yoshida4, 0.999 * ly).spectral_radius <= 1.0 + 1e-12);
  CHECK(mode_response(Method::Yoshida4, 1.001 * ly).spectral_radius > 1.0);
  CHECK(mode_response(Method::Gear3, 1.001 * lg).spectral_radius > 1.0);
  CHECK(std::isinf(stability_limit_omega_dt(Method::DormandPrince)));
}

namespace {
// Highest normal-mode frequency of a fixed-bottom harmonic chain (n = 2: k = 2a for every contact), by Eigen.
double chain_omega_max(int grains, double k) {
  const int n = grains - 1;  // free grains 1..grains−1; the top one has a single contact
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(n, n);
  for (int i = 0; i < n; ++i) {
    K(i, i) = i == n - 1 ? k : 2 * k;
    if (i + 1 < n) K(i, i + 1) = K(i + 1, i) = -k;
  }
  return std::sqrt(Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(K).eigenvalues().maxCoeff());
}

// Largest |u| after `steps` steps from a tiny random displacement, with the real stepper.
double growth(Method method, double dt, int grains, int steps) {
  Scene s = test::scene_with({"column.grains=" + std::to_string(grains), "run.until_depth=10", "analysis.fit_from=2",
                              "analysis.fit_to=8", "physics.n=2", "physics.a=100"});
  ColumnModel m = build_chain_1d(s);
  ColumnState st = make_rest_state(m);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-1e-9, 1e-9);  // ≪ the smallest overlap (5e-5): the chain stays linear
  for (int i = 1; i < grains; ++i) st.uz[i] = u(rng);
  StepConfig cfg{method, dt, false, 32};
  Stepper stepper(m, cfg);
  stepper.prepare(st);
  double worst = 0;
  for (int k = 0; k < steps; ++k) stepper.step(st);
  for (double x : st.uz) worst = std::max(worst, std::fabs(x));
  return worst;
}
}  // namespace

TEST_CASE("The stepper blows up just beyond each method's limit and stays bounded just below it") {
  const int grains = 40;
  const double w = chain_omega_max(grains, 2 * 100.0);  // k = a n (n−1) δ^0 = 2a
  for (Method m : {Method::Verlet, Method::Yoshida4, Method::Gear3}) {
    const double L = stability_limit_omega_dt(m);
    const double below = growth(m, 0.98 * L / w, grains, 3000), above = growth(m, 1.03 * L / w, grains, 3000);
    INFO(method_name(m) << ": max |u| " << below << " at 0.98 of the limit, " << above << " at 1.03");
    CHECK(below < 1e-8);   // started at 1e-9: bounded (symplectic) or decaying (Gear)
    CHECK(above > 1e-3);   // exponential growth of the highest mode
  }
}

TEST_CASE("Auto dt: the fastest mode's error per radian equals the tolerance") {
  for (Method m : {Method::Verlet, Method::Yoshida4, Method::Gear3})
    for (double tol : {1e-6, 1e-3}) {
      const double x = omega_dt_for_tolerance(m, tol);
      INFO(method_name(m) << " tol " << tol << " → ω dt = " << x);
      CHECK(mode_response(m, x).error_per_radian == Approx(tol).epsilon(1e-6));
    }
  // Verlet's reduces to the old formula sqrt(24 tol) for small tol.
  CHECK(omega_dt_for_tolerance(Method::Verlet, 1e-6) == Approx(std::sqrt(24e-6)).epsilon(1e-5));
}
