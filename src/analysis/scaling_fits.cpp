#include "analysis/scaling_fits.hpp"

#include <algorithm>
#include <cmath>

namespace gp {

FixedExponentPrefactor prefactor_at_fixed_exponent(const std::vector<double>& z, const std::vector<double>& c, double p) {
  FixedExponentPrefactor out;
  std::vector<double> r;
  for (std::size_t i = 0; i < z.size() && i < c.size(); ++i)
    if (z[i] > 0 && c[i] > 0 && std::isfinite(c[i])) r.push_back(std::log(c[i]) - p * std::log(z[i]));
  out.points = int(r.size());
  if (r.empty()) return out;
  double mean = 0.0;
  for (double x : r) mean += x;
  mean /= r.size();
  double var = 0.0;
  for (double x : r) var += (x - mean) * (x - mean);
  const double se = r.size() > 1 ? std::sqrt(var / (r.size() - 1) / r.size()) : 0.0;
  out.A = std::exp(mean);
  out.A_err = out.A * se;
  return out;
}

LinearFit linear_fit(const std::vector<double>& x, const std::vector<double>& y) {
  LinearFit f;
  const std::size_t n = std::min(x.size(), y.size());
  f.points = int(n);
  if (n < 2) return f;
  double xm = 0, ym = 0;
  for (std::size_t i = 0; i < n; ++i) xm += x[i], ym += y[i];
  xm /= n, ym /= n;
  double sxx = 0, sxy = 0, syy = 0;
  for (std::size_t i = 0; i < n; ++i) {
    sxx += (x[i] - xm) * (x[i] - xm);
    sxy += (x[i] - xm) * (y[i] - ym);
    syy += (y[i] - ym) * (y[i] - ym);
  }
  if (!(sxx > 0)) return f;
  f.slope = sxy / sxx;
  f.intercept = ym - f.slope * xm;
  double ssr = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double r = y[i] - f.intercept - f.slope * x[i];
    ssr += r * r;
  }
  f.r2 = syy > 0 ? 1.0 - ssr / syy : 1.0;
  if (n > 2) {
    const double s2 = ssr / (n - 2);
    f.slope_err = std::sqrt(s2 / sxx);
    f.intercept_err = std::sqrt(s2 * (1.0 / n + xm * xm / sxx));
  }
  return f;
}

CurveSpread curve_spread(const std::vector<std::vector<double>>& curves) {
  CurveSpread out;
  if (curves.empty()) return out;
  std::size_t n = curves.front().size();
  for (const auto& c : curves) n = std::min(n, c.size());
  double sum2 = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    double lo = INFINITY, hi = -INFINITY, mean = 0.0;
    bool ok = true;
    for (const auto& c : curves) {
      if (!std::isfinite(c[i])) ok = false;
      lo = std::min(lo, c[i]), hi = std::max(hi, c[i]), mean += c[i];
    }
    if (!ok) continue;
    mean /= curves.size();
    const double rel = (hi - lo) / mean;
    out.max_rel = std::max(out.max_rel, rel);
    sum2 += rel * rel;
    out.depths++;
  }
  out.rms_rel = out.depths ? std::sqrt(sum2 / out.depths) : 0.0;
  return out;
}

}  // namespace gp
