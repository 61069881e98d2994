#include "analysis/exponential_fit.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include <Eigen/Dense>
#include <unsupported/Eigen/LevenbergMarquardt>

namespace gp {

namespace {

// Fitted in x = (b0, φ_1..φ_K, θ_1..θ_K) with b_k = exp(φ_k) > 0 and
// d_k = d_max / (1 + exp(−θ_k)) in (0, d_max): every term positive and
// decaying over a length the data resolve (1/d_k > 1/d_max = z_min/3), so no
// term can grow huge to fit a single shallow point.
struct ExpSumFunctor : Eigen::DenseFunctor<double> {
  const std::vector<double>& z;
  const std::vector<double>& y;
  int K;
  double dmax;
  ExpSumFunctor(const std::vector<double>& z_, const std::vector<double>& y_, int K_, double dmax_)
      : Eigen::DenseFunctor<double>(1 + 2 * K_, int(z_.size())), z(z_), y(y_), K(K_), dmax(dmax_) {}

  double b(const InputType& x, int k) const { return std::exp(x[1 + k]); }
  double d(const InputType& x, int k) const { return dmax / (1.0 + std::exp(-x[1 + K + k])); }

  int operator()(const InputType& x, ValueType& f) const {
    for (std::size_t i = 0; i < z.size(); ++i) {
      double model = x[0];
      for (int k = 0; k < K; ++k) model += b(x, k) * std::exp(-d(x, k) * z[i]);
      f[i] = model - y[i];
    }
    return 0;
  }
  int df(const InputType& x, JacobianType& J) const {
    for (std::size_t i = 0; i < z.size(); ++i) {
      J(i, 0) = 1.0;
      for (int k = 0; k < K; ++k) {
        const double bk = b(x, k), dk = d(x, k), e = std::exp(-dk * z[i]);
        J(i, 1 + k) = bk * e;                                        // ∂/∂φ
        J(i, 1 + K + k) = -bk * z[i] * e * dk * (1.0 - dk / dmax);  // ∂/∂θ
      }
    }
    return 0;
  }
};

const char* status_text(Eigen::LevenbergMarquardtSpace::Status s) {
  using namespace Eigen::LevenbergMarquardtSpace;
  switch (s) {
    case RelativeReductionTooSmall: return "converged (relative reduction of SSR below ftol)";
    case RelativeErrorTooSmall: return "converged (relative change of parameters below xtol)";
    case RelativeErrorAndReductionTooSmall: return "converged (SSR and parameters)";
    case CosinusTooSmall: return "converged (residuals orthogonal to the Jacobian)";
    case TooManyFunctionEvaluation: return "stopped: too many function evaluations";
    case FtolTooSmall: return "stopped: ftol too small";
    case XtolTooSmall: return "stopped: xtol too small";
    case GtolTooSmall: return "stopped: gtol too small";
    case ImproperInputParameters: return "improper input";
    default: return "not converged";
  }
}

}  // namespace

double ExponentialSumFit::eval(double z) const {
  double v = b0;
  for (std::size_t k = 0; k < b.size(); ++k) v += b[k] * std::exp(-d[k] * z);
  return v;
}

ExponentialSumFit fit_exponential_sum(const std::vector<double>& z, const std::vector<double>& y, int K) {
  ExponentialSumFit out;
  const int N = int(z.size()), P = 1 + 2 * K;
  out.points = N;
  if (N <= P || y.size() != z.size()) {
    out.status = "too few points";
    return out;
  }
  const double zmin = *std::min_element(z.begin(), z.end()), zmax = *std::max_element(z.begin(), z.end());
  const double ymax = *std::max_element(y.begin(), y.end());
  double y_deep = y[std::distance(z.begin(), std::max_element(z.begin(), z.end()))];

  const double dmax = 3.0 / zmin;
  ExpSumFunctor f(z, y, K, dmax);
  auto theta_of = [&](double d) { return -std::log(dmax / d - 1.0); };
  Eigen::VectorXd best;
  double best_ssr = INFINITY;
  Eigen::LevenbergMarquardtSpace::Status best_status = Eigen::LevenbergMarquardtSpace::NotStarted;
  int best_iter = 0;
  // Starts: decay rates spread geometrically from ~1/z_max with several ratios.
  for (double spread : {2.0, 4.0, 6.0, 10.0})
    for (double d_first : {1.0 / zmax, 3.0 / zmax, 10.0 / zmax}) {
      Eigen::VectorXd x(P);
      x[0] = 0.5 * y_deep;
      for (int k = 0; k < K; ++k) {
        x[1 + k] = std::log(std::max(1e-6, (ymax - x[0]) / K));
        x[1 + K + k] = theta_of(std::min(d_first * std::pow(spread, k), 0.5 * dmax));
      }
      Eigen::LevenbergMarquardt<ExpSumFunctor> lm(f);
      lm.setMaxfev(4000);
      lm.setXtol(1e-12);
      lm.setFtol(1e-12);
      auto st = lm.minimize(x);
      Eigen::VectorXd r(N);
      f(x, r);
      const double ssr = r.squaredNorm();
      if (x.allFinite() && ssr < best_ssr) best_ssr = ssr, best = x, best_status = st, best_iter = int(lm.iterations());
    }
  if (!std::isfinite(best_ssr)) {
    out.status = "no start converged";
    return out;
  }
  // Natural parameters p = (b0, b_1..b_K, d_1..d_K) and their covariance s² (JᵀJ)⁻¹,
  // with J = ∂r/∂p at the optimum (to first order independent of how the fit was parametrised).
  Eigen::VectorXd p(P);
  p[0] = best[0];
  for (int k = 0; k < K; ++k) p[1 + k] = f.b(best, k), p[1 + K + k] = f.d(best, k);
  Eigen::MatrixXd J(N, P);
  for (int i = 0; i < N; ++i) {
    J(i, 0) = 1.0;
    for (int k = 0; k < K; ++k) {
      const double e = std::exp(-p[1 + K + k] * z[i]);
      J(i, 1 + k) = e;
      J(i, 1 + K + k) = -p[1 + k] * z[i] * e;
    }
  }
  const double s2 = best_ssr / (N - P);
  Eigen::MatrixXd cov = s2 * (J.transpose() * J).ldlt().solve(Eigen::MatrixXd::Identity(P, P));
  std::vector<int> order(K);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) { return p[1 + K + a] < p[1 + K + b]; });
  auto sd = [&](int i) { return std::sqrt(std::max(0.0, cov(i, i))); };
  bool on_bound = false;
  out.b0 = p[0];
  out.b0_err = sd(0);
  for (int k : order) {
    out.b.push_back(p[1 + k]);
    out.b_err.push_back(sd(1 + k));
    out.d.push_back(p[1 + K + k]);
    out.d_err.push_back(sd(1 + K + k));
    on_bound = on_bound || p[1 + K + k] > 0.99 * dmax || p[1 + k] < 1e-9 * ymax;
  }
  for (int j = 0; j + 1 < K; ++j) {
    const int ib0 = 1 + order[j], ib1 = 1 + order[j + 1], id0 = 1 + K + order[j], id1 = 1 + K + order[j + 1];
    const double a = p[ib1] / p[ib0], beta = p[id1] / p[id0];
    // First-order propagation with the full covariance: var(ln r) for a ratio r = u/v.
    auto var_ln_ratio = [&](int iu, int iv) {
      return cov(iu, iu) / (p[iu] * p[iu]) + cov(iv, iv) / (p[iv] * p[iv]) - 2.0 * cov(iu, iv) / (p[iu] * p[iv]);
    };
    out.alpha.push_back(a);
    out.alpha_err.push_back(a * std::sqrt(std::max(0.0, var_ln_ratio(ib1, ib0))));
    out.beta.push_back(beta);
    out.beta_err.push_back(beta * std::sqrt(std::max(0.0, var_ln_ratio(id1, id0))));
  }
  out.rms = std::sqrt(best_ssr / N);
  out.iterations = best_iter;
  out.status = status_text(best_status);
  out.ok = best_status >= 1 && best_status <= 4 && !on_bound;
  if (on_bound) out.status += "; a term sits on its bound (d_k → 3/z_min or b_k → 0): fewer terms would do";
  return out;
}

}  // namespace gp
