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

namespace {

// The lobe search, with a threshold per sample.
Pick lobe_above(const std::vector<double>& t, const std::vector<double>& r, std::size_t i0, const std::vector<double>& thr,
                Pick p) {
  p.peak_residual = 0.0;
  double need = 0.0;
  for (std::size_t i = i0; i < t.size(); ++i)
    if (std::fabs(r[i]) > thr[i]) p.peak_residual = std::max(p.peak_residual, std::fabs(r[i]));
  if (p.peak_residual == 0.0) {  // nothing above: report the largest residual all the same
    for (std::size_t i = i0; i < t.size(); ++i) p.peak_residual = std::max(p.peak_residual, std::fabs(r[i]));
    return p;
  }
  // Lobes: runs of one sign above the threshold; the first whose peak reaches kLobeFraction of the largest.
  need = kLobeFraction * p.peak_residual;
  for (std::size_t i = i0; i < t.size();) {
    if (!(std::fabs(r[i]) > thr[i])) {
      ++i;
      continue;
    }
    const int sign = r[i] > 0 ? 1 : -1;
    std::size_t best = i;
    const std::size_t start = i;
    for (; i < t.size() && r[i] != 0 && (r[i] > 0 ? 1 : -1) == sign; ++i)
      if (std::fabs(r[i]) > std::fabs(r[best])) best = i;
    if (std::fabs(r[best]) >= need) {
      p.detected = true;
      p.time = t[best], p.amplitude = r[best], p.polarity = sign, p.onset = t[start], p.threshold = thr[start];
      return p;
    }
  }
  return p;
}

// σ of x[a, b) by the median absolute deviation.
double robust_sigma(const std::vector<double>& x, std::size_t a, std::size_t b) {
  if (b <= a) return 0.0;
  const std::vector<double> w(x.begin() + a, x.begin() + b);
  const double med = median_of(w);
  std::vector<double> dev(w.size());
  for (std::size_t i = 0; i < w.size(); ++i) dev[i] = std::fabs(w[i] - med);
  return 1.4826 * median_of(dev);
}

}  // namespace

Pick first_lobe(const std::vector<double>& t, const std::vector<double>& r, double t_from, double floor_abs) {
  Pick p;
  p.listen_from = t_from;
  const std::size_t i0 = std::lower_bound(t.begin(), t.end(), t_from) - t.begin();
  if (i0 >= t.size()) return p;
  p.noise = robust_sigma(r, i0, r.size());
  p.threshold = std::max(gaussian_threshold(r.size() - i0) * p.noise, floor_abs);
  return lobe_above(t, r, i0, std::vector<double>(t.size(), p.threshold), p);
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
    // Symmetric about t_k, shrinking near the trace's end: the median of a monotone stretch sampled evenly is
    // then its value at t_k, and a monotone tail leaves no residual (a one-sided window would, measured).
    const double h = std::min(kTrendSpan * tk, t.back() - tk);
    const auto a = std::lower_bound(t.begin(), t.end(), tk - h) - t.begin();
    const auto b = std::upper_bound(t.begin(), t.end(), tk + h) - t.begin();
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
  Pick p;
  // Blanking: the shot rings, then the direct signal settles into a monotone tail. Listen from twice the time
  // of the first extremum after which v stays monotone kRingingGap times as long (the trend's window must
  // clear it).
  std::vector<double> extrema;
  for (std::size_t i = 1; i + 1 < v.size(); ++i)
    if ((v[i] - v[i - 1]) * (v[i + 1] - v[i]) < 0) extrema.push_back(t[i]);
  for (std::size_t e = 0; e < extrema.size(); ++e)
    if (e + 1 == extrema.size() || extrema[e + 1] > kRingingGap * extrema[e]) {
      p.listen_from = 2 * extrema[e];
      break;
    }
  const std::size_t i0 = std::lower_bound(t.begin(), t.end(), p.listen_from) - t.begin();
  if (trend_out) *trend_out = trend;
  if (i0 >= t.size()) return p;
  // The noise before each sample, over [kTrailFrom t, kTrailTo t]: the direct ringing decays, so what it was
  // a little earlier bounds what it is now; an echo stands out of it.
  const double k = gaussian_threshold(t.size() - i0), floor_abs = kRoundOff * std::numeric_limits<double>::epsilon() * vmax;
  std::vector<double> thr(t.size(), floor_abs);
  double tk = -1, sigma = 0;
  for (std::size_t i = i0; i < t.size(); ++i) {
    if (tk < 0 || t[i] > tk * (1 + 0.5 * (1 - kTrailTo))) {  // re-measured every half the gap (log-spaced)
      tk = t[i];
      const std::size_t a = std::lower_bound(t.begin(), t.end(), kTrailFrom * tk) - t.begin();
      const std::size_t b = std::lower_bound(t.begin(), t.end(), kTrailTo * tk) - t.begin();
      sigma = robust_sigma(r, std::max(a, std::size_t(0)), std::max(b, a));
    }
    thr[i] = std::max(k * sigma, floor_abs);
  }
  p.noise = robust_sigma(r, i0, r.size());
  p.threshold = thr[i0];
  return lobe_above(t, r, i0, thr, p);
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
