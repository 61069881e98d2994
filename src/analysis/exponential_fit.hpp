// ξ(z) ≈ b0 + Σ_k b_k exp(−d_k z): nonlinear least squares by Levenberg–
// Marquardt (Eigen's unsupported LevenbergMarquardt module, MINPACK's lmder).
//
// The fit runs in transformed parameters that keep every term positive
// (b_k = e^φ) and resolved by the data (0 < d_k < 3/z_min, a sigmoid in θ):
// unconstrained, a term grows to ~1e10 with 1/d_k ≪ z_min to fit the one
// shallowest point (seen on measured ξ). The covariance is s² (JᵀJ)⁻¹ with J
// the Jacobian of the residuals in the natural parameters (b0, b_k, d_k) at
// the optimum, s² = SSR/(N − p); the uncertainties of α = b_{k+1}/b_k and
// β = d_{k+1}/d_k follow by first-order propagation with the full covariance
// (the b's and d's are strongly correlated). Several starting points are
// tried (the problem has many local minima); the lowest SSR wins.
// Terms are reported in order of increasing d (slowest decay first), as in
// the paper's Eq. (14).
#pragma once

#include <string>
#include <vector>

namespace gp {

struct ExponentialSumFit {
  bool ok = false;
  std::string status;         // LM termination reason
  int points = 0, iterations = 0;
  double b0 = 0, b0_err = 0;
  std::vector<double> b, b_err, d, d_err;          // size = terms
  std::vector<double> alpha, alpha_err, beta, beta_err;  // size = terms − 1
  double rms = 0;             // root-mean-square residual
  double eval(double z) const;
};

ExponentialSumFit fit_exponential_sum(const std::vector<double>& z, const std::vector<double>& y, int terms = 3);

}  // namespace gp
