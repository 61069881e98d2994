#include "analysis/shock.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Dense>

#include "observers/speed_profile.hpp"

namespace gp {

std::vector<XiPoint> xi_profile(const Simulation& strong, const Simulation& weak, const std::vector<double>& depths) {
  std::vector<XiPoint> out;
  for (double z : depths) {
    const double cs = strong.speed_at(z).c, cw = weak.speed_at(z).c;
    if (!(std::isfinite(cs) && std::isfinite(cw) && cw > 0)) continue;
    out.push_back({z, cs, cw, (cs - cw) / cw});
  }
  return out;
}

double shock_pi(double v, double a, double n, double g) { return v * v * std::pow(a, 1.0 / (n - 1)) / std::pow(g, n / (n - 1)); }

double shock_phi(double v, double a, double n, double g) { return std::pow(shock_pi(v, a, n, g), (n - 1) / n); }

double shallow_xi_limit(double v, double v_weak, double n) { return std::pow(v / v_weak, (n - 2) / n) - 1.0; }

std::vector<double> local_log_slope(const std::vector<double>& z, const std::vector<double>& y, double half_decades) {
  std::vector<double> out(z.size(), NAN);
  for (std::size_t i = 0; i < z.size(); ++i) {
    double sx = 0, sy = 0, sxx = 0, sxy = 0;
    int n = 0;
    for (std::size_t j = 0; j < z.size(); ++j) {
      if (!(z[j] > 0 && y[j] > 0) || std::fabs(std::log10(z[j] / z[i])) > half_decades + 1e-12) continue;
      const double x = std::log(z[j]), l = std::log(y[j]);
      sx += x, sy += l, sxx += x * x, sxy += x * l, ++n;
    }
    const double d = n * sxx - sx * sx;
    if (n >= 3 && d > 0) out[i] = (n * sxy - sx * sy) / d;
  }
  return out;
}

XiShape analyse_xi_shape(const std::vector<double>& z, const std::vector<double>& xi, double from, double to, int terms) {
  XiShape s;
  std::vector<double> fz, fy;
  for (std::size_t i = 0; i < z.size(); ++i)
    if (z[i] >= from * (1 - 1e-9) && z[i] <= to * (1 + 1e-9) && xi[i] > 0) fz.push_back(z[i]), fy.push_back(xi[i]);
  s.points = int(fz.size());
  s.exp_sum = fit_exponential_sum(fz, fy, terms);
  s.power_law = fit_power_law(fz, fy);
  double e2 = 0, p2 = 0;
  for (std::size_t i = 0; i < fz.size(); ++i) {
    e2 += std::pow(std::log(fy[i] / s.exp_sum.eval(fz[i])), 2);
    p2 += std::pow(std::log(fy[i]) - s.power_law.intercept - s.power_law.slope * std::log(fz[i]), 2);
  }
  s.exp_rms_ln = fz.empty() ? NAN : std::sqrt(e2 / double(fz.size()));
  s.power_rms_ln = fz.empty() ? NAN : std::sqrt(p2 / double(fz.size()));
  // Quadratic in ln z, centred (x = ln z − mean) so the normal equations are well conditioned.
  const int N = int(fz.size());
  if (N > 4) {
    double xm = 0;
    for (double x : fz) xm += std::log(x);
    xm /= N;
    Eigen::MatrixXd A(N, 3);
    Eigen::VectorXd b(N);
    for (int i = 0; i < N; ++i) {
      const double x = std::log(fz[i]) - xm;
      A(i, 0) = 1, A(i, 1) = x, A(i, 2) = x * x, b[i] = std::log(fy[i]);
    }
    const Eigen::MatrixXd AtA = A.transpose() * A;
    const Eigen::VectorXd c = AtA.ldlt().solve(A.transpose() * b);
    const double s2 = (A * c - b).squaredNorm() / (N - 3);
    s.log_curvature = c[2];
    s.log_curvature_err = std::sqrt(s2 * AtA.inverse()(2, 2));
  }
  return s;
}

double nesterenko_speed_ratio(double f_r, double n) {
  const double p = n - 1.0;
  if (!(f_r > 1.0)) return 1.0;
  const double s = std::pow(f_r, 1.0 / p);
  if (s - 1.0 < 1e-6) return 1.0 + (p - 1.0) * (s - 1.0) / 6.0;  // series: avoids 0/0 (V²/c0² ≈ 1 + (p−1)(s−1)/3)
  const double v2 = (2.0 / p) * ((std::pow(s, p + 1.0) - 1.0) / (p + 1.0) - (s - 1.0)) / ((s - 1.0) * (s - 1.0));
  return std::sqrt(v2);
}

PeakForceProbe::PeakForceProbe(const ColumnModel& m, int halfwidth) : halfwidth_(halfwidth) {
  f0_.assign(m.rows, 0.0);
  fm_.assign(m.rows, 0.0);
  bonds_.assign(m.rows, 0);
  for (std::size_t c = 0; c < m.contact_count(); ++c) {
    const int ra = m.ca[c] / m.width, rb = m.cb[c] / m.width;
    if (rb != ra + 1) continue;  // in-row bonds carry no static load
    const int z = m.depth_of_row(rb);
    f0_[z] += m.f0[c];
    bonds_[z]++;
  }
  for (int z = 0; z < m.rows; ++z)
    if (bonds_[z]) f0_[z] /= bonds_[z];
}

void PeakForceProbe::sample(const ColumnModel& m, const ColumnState& s, int front_row) {
  const int lo = std::max(0, front_row - halfwidth_ - 1), hi = std::min(m.rows - 1, front_row + halfwidth_);
  std::vector<double> sum(hi - lo + 2, 0.0);
  dispatch_force_law(m.law, [&](const auto& law) {
    for (int c = m.contact_row_begin[lo]; c < m.contact_row_begin[hi]; ++c) {
      const int ra = m.ca[c] / m.width, rb = m.cb[c] / m.width;
      if (rb != ra + 1) continue;
      sum[rb - lo] += law.contact_force(contact_overlap(m, s, c));
    }
    return 0;
  });
  for (int r = lo; r <= hi; ++r) {
    const int z = m.depth_of_row(r);
    if (bonds_[z]) fm_[z] = std::max(fm_[z], sum[r - lo] / bonds_[z]);
  }
}

}  // namespace gp
