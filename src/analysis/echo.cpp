#include "analysis/echo.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace gp::echo {

namespace {

double median_of(std::vector<double> x) {
  if (x.empty()) return 0.0;
  const std::size_t h = x.size() / 2;
  std::nth_element(x.begin(), x.begin() + h, x.end());
  return x[h];
}

}  // namespace

double gaussian_threshold(std::size_t samples, double p) {
  // N erfc(k/√2) is decreasing in k: bisect on [0, 40].
  double lo = 0.0, hi = 40.0;
  for (int i = 0; i < 200; ++i) {
    const double k = 0.5 * (lo + hi);
    (double(samples) * std::erfc(k / std::sqrt(2.0)) > p ? lo : hi) = k;
  }
  return hi;
}

Pick first_lobe(const std::vector<double>& t, const std::vector<double>& r, double t_from, double floor_abs) {
  Pick p;
  p.listen_from = t_from;
  const std::size_t i0 = std::lower_bound(t.begin(), t.end(), t_from) - t.begin();
  if (i0 >= t.size()) return p;
  const std::vector<double> w(r.begin() + i0, r.end());
  const double med = median_of(w);
  std::vector<double> dev(w.size());
  for (std::size_t i = 0; i < w.size(); ++i) dev[i] = std::fabs(w[i] - med);
  p.noise = 1.4826 * median_of(dev);
  p.threshold = std::max(gaussian_threshold(w.size()) * p.noise, floor_abs);
  for (double x : w) p.peak_residual = std::max(p.peak_residual, std::fabs(x));
  if (!(p.peak_residual > p.threshold)) return p;
  // Lobes: runs of one sign above the threshold; the first whose peak reaches kLobeFraction of the largest.
  const double need = std::max(p.threshold, kLobeFraction * p.peak_residual);
  for (std::size_t i = i0; i < t.size();) {
    if (!(std::fabs(r[i]) > p.threshold)) {
      ++i;
      continue;
    }
    const int sign = r[i] > 0 ? 1 : -1;
    std::size_t best = i;
    const std::size_t start = i;
    for (; i < t.size() && (r[i] > 0 ? 1 : -1) == sign && r[i] != 0; ++i)
      if (std::fabs(r[i]) > std::fabs(r[best])) best = i;
    if (std::fabs(r[best]) >= need) {
      p.detected = true;
      p.time = t[best], p.amplitude = r[best], p.polarity = sign, p.onset = t[start];
      return p;
    }
  }
  return p;
}

Pick in_difference(const std::vector<double>& t, const std::vector<double>& v, const std::vector<double>& v_ref,
                   double t_from) {
  std::vector<double> r(v.size());
  double vmax = 0.0;
  for (std::size_t i = 0; i < v.size(); ++i) r[i] = v[i] - v_ref[i], vmax = std::max(vmax, std::fabs(v_ref[i]));
  return first_lobe(t, r, t_from, kRoundOff * std::numeric_limits<double>::epsilon() * vmax);
}

std::vector<double> median_trend(const std::vector<double>& t, const std::vector<double>& v) {
  std::vector<double> trend(v.size(), 0.0);
  if (t.size() < 3) return v;
  // Knots log-spaced in t (the span grows with t), the median of v over each knot's span.
  const double t_lo = std::max(t[1], 1e-12), t_hi = t.back();
  const int knots = 400;
  std::vector<double> kt, kv;
  for (int k = 0; k < knots; ++k) {
    const double tk = t_lo * std::pow(t_hi / t_lo, double(k) / (knots - 1));
    const auto a = std::lower_bound(t.begin(), t.end(), tk * (1 - kTrendSpan)) - t.begin();
    const auto b = std::upper_bound(t.begin(), t.end(), tk * (1 + kTrendSpan)) - t.begin();
    if (b <= a) continue;
    kt.push_back(tk);
    kv.push_back(median_of(std::vector<double>(v.begin() + a, v.begin() + b)));
  }
  for (std::size_t i = 0; i < t.size(); ++i) {
    const auto j = std::upper_bound(kt.begin(), kt.end(), t[i]) - kt.begin();
    if (j == 0) trend[i] = kv.front();
    else if (std::size_t(j) == kt.size()) trend[i] = kv.back();
    else {
      const double f = (t[i] - kt[j - 1]) / (kt[j] - kt[j - 1]);
      trend[i] = kv[j - 1] + f * (kv[j] - kv[j - 1]);
    }
  }
  return trend;
}

Pick in_raw(const std::vector<double>& t, const std::vector<double>& v, std::vector<double>* trend_out) {
  std::vector<double> trend = median_trend(t, v), r(v.size());
  double vmax = 0.0;
  for (std::size_t i = 0; i < v.size(); ++i) r[i] = v[i] - trend[i], vmax = std::max(vmax, std::fabs(v[i]));
  // Blanking: from the last sample at which the direct signal is above kBlankingFraction of its peak.
  double t_from = 0.0;
  for (std::size_t i = 0; i < v.size(); ++i)
    if (std::fabs(v[i]) > kBlankingFraction * vmax) t_from = t[i];
    else if (t[i] > 2 * t_from && t_from > 0) break;  // long past the shot: what rises now is an echo
  Pick p = first_lobe(t, r, t_from, kRoundOff * std::numeric_limits<double>::epsilon() * vmax);
  if (trend_out) *trend_out = std::move(trend);
  return p;
}

std::vector<double> travel_times(const std::function<double(double)>& c, int max_depth, double p) {
  std::vector<double> T(std::max(0, max_depth) + 1, 0.0);
  if (max_depth >= 1) T[1] = 1.0 / ((1.0 - p) * c(1.0));  // ∫0^1 dz / (c(1) z^p)
  for (int z = 1; z < max_depth; ++z)
    T[z + 1] = T[z] + (1.0 / c(z) + 4.0 / c(z + 0.5) + 1.0 / c(z + 1.0)) / 6.0;
  return T;
}

double depth_for_round_trip(const std::vector<double>& one_way, double t_echo) {
  const double half = 0.5 * t_echo;
  for (std::size_t z = 1; z < one_way.size(); ++z) {
    if (!std::isfinite(one_way[z])) break;
    if (one_way[z] >= half) {
      const double a = one_way[z - 1], b = one_way[z];
      return double(z - 1) + (b > a ? (half - a) / (b - a) : 0.0);
    }
  }
  return std::numeric_limits<double>::quiet_NaN();
}

}  // namespace gp::echo
