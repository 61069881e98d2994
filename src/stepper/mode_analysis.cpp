#include "stepper/mode_analysis.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>

namespace gp {

namespace {

using Mat = Eigen::MatrixXd;

// Kick–drift–kick Verlet substep of length h on [x, v].
// (ω = 1 throughout: h stands for ω h.)
Mat verlet_matrix(double h) {
  Mat K(2, 2), D(2, 2);
  K << 1, 0, -0.5 * h, 1;
  D << 1, h, 0, 1;
  return K * D * K;
}

// Yoshida's triple jump: Verlet substeps of w1 h, w0 h, w1 h (w0 = 1 − 2 w1 < 0).
Mat yoshida_matrix(double h) {
  const double c = std::cbrt(2.0), w1 = 1.0 / (2.0 - c), w0 = 1.0 - 2.0 * w1;
  return verlet_matrix(w1 * h) * verlet_matrix(w0 * h) * verlet_matrix(w1 * h);
}

// Gear's 4-value predictor–corrector on [x, v, a, b] (b = da/dt), exactly as stepper.cpp applies it:
// Taylor predictor, a_eval = −x_pred, Δa = a_eval − a_pred, corrector (1/6, 5/6, 1, 1/3) on (dt²/2) Δa.
Mat gear_matrix(double h) {
  Mat P(4, 4);
  P << 1, h, h * h / 2, h * h * h / 6, 0, 1, h, h * h / 2, 0, 0, 1, h, 0, 0, 0, 1;
  Eigen::RowVectorXd da = -P.row(0) - P.row(2);
  Mat C = P;
  C.row(0) += (1.0 / 6.0) * (h * h / 2.0) * da;
  C.row(1) += (5.0 / 6.0) * (h / 2.0) * da;
  C.row(2) = -P.row(0);
  C.row(3) += (1.0 / 3.0) * (3.0 / h) * da;
  return C;
}

}  // namespace

ModeResponse mode_response(Method m, double x) {
  Mat A;
  switch (m) {
    case Method::Verlet: A = verlet_matrix(x); break;
    case Method::Yoshida4: A = yoshida_matrix(x); break;
    case Method::Gear3: A = gear_matrix(x); break;
    case Method::DormandPrince: throw std::invalid_argument("mode_response: dopri5 is adaptive (no fixed amplification matrix)");
  }
  Eigen::EigenSolver<Mat> es(A, false);
  ModeResponse r;
  const std::complex<double> exact = std::polar(1.0, x);
  double best = std::numeric_limits<double>::infinity();
  for (int i = 0; i < A.rows(); ++i) {
    const std::complex<double> l = es.eigenvalues()[i];
    r.spectral_radius = std::max(r.spectral_radius, std::abs(l));
    // The principal root is the one closest to the exact rotation (Gear's other roots are spurious and decay).
    if (l.imag() >= 0 && std::abs(l - exact) < best) {
      best = std::abs(l - exact);
      r.lambda = l;
    }
  }
  r.phase_error = std::arg(r.lambda) / x - 1.0;
  r.amplitude_error = std::abs(r.lambda) - 1.0;
  r.error_per_radian = std::abs(r.lambda - exact) / x;
  return r;
}

namespace {
double compute_stability_limit(Method m) {
  // Largest x such that every x' ≤ x is stable: scan up, then bisect the first unstable interval.
  auto stable = [m](double x) { return mode_response(m, x).spectral_radius <= 1.0 + 1e-12; };
  double lo = 0.0;
  const double step = 1e-3;
  while (stable(lo + step)) lo += step;
  double hi = lo + step;
  for (int i = 0; i < 60; ++i) {
    double mid = 0.5 * (lo + hi);
    (stable(mid) ? lo : hi) = mid;
  }
  return lo;
}
}  // namespace

double stability_limit_omega_dt(Method m) {
  if (m == Method::DormandPrince) return std::numeric_limits<double>::infinity();
  if (m == Method::Verlet) return 2.0;  // exact: trace of the KDK matrix is 2 − x²
  // ~1500 eigenvalue problems each: computed once (the run-time stability check asks often).
  static const double yoshida = compute_stability_limit(Method::Yoshida4);
  static const double gear = compute_stability_limit(Method::Gear3);
  return m == Method::Yoshida4 ? yoshida : gear;
}

double omega_dt_for_tolerance(Method m, double tol) {
  if (m == Method::DormandPrince) throw std::invalid_argument("omega_dt_for_tolerance: dopri5 is adaptive");
  // error_per_radian grows monotonically with x for all three methods below half their stability limit.
  double lo = 0.0, hi = 0.5 * stability_limit_omega_dt(m);
  if (mode_response(m, hi).error_per_radian <= tol) return hi;
  for (int i = 0; i < 80; ++i) {
    double mid = 0.5 * (lo + hi);
    (mode_response(m, mid).error_per_radian <= tol ? lo : hi) = mid;
  }
  return lo;
}

int formal_order(Method m) {
  switch (m) {
    case Method::Verlet: return 2;
    case Method::Gear3: return 3;  // "third order" as in Allen & Tildesley; on a linear mode its phase error is O(dt^4)
    case Method::Yoshida4: return 4;
    case Method::DormandPrince: return 5;
  }
  return 0;
}

}  // namespace gp
