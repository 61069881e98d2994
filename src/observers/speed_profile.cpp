#include "observers/speed_profile.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace gp {

std::vector<double> arrival_times(const std::vector<FrontSample>& track, int max_depth) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::vector<double> T(std::size_t(max_depth) + 1, nan);
  if (track.empty()) return T;
  double reached = track.front().depth, t_prev = track.front().time;
  int next = 0;
  while (next <= max_depth && next <= reached) T[next++] = t_prev;
  for (std::size_t k = 1; k < track.size(); ++k) {
    const double d = track[k].depth, t = track[k].time;
    if (d > reached) {
      while (next <= max_depth && next <= d) {
        // Linear interpolation of the envelope between (t_prev, reached) and (t, d).
        double frac = (next - reached) / (d - reached);
        T[next] = t_prev + frac * (t - t_prev);
        ++next;
      }
      reached = d;
    }
    t_prev = t;
  }
  return T;
}

FrontReading front_reading(const std::vector<FrontSample>& track, double window) {
  FrontReading r;
  if (track.empty()) return r;
  r.front_depth = track.back().depth;
  double deepest = 0;
  for (const auto& s : track) deepest = std::max(deepest, s.depth);
  const double z = deepest / (1.0 + window) - 4.0;  // newest depth whose window is covered
  if (z < 5) return r;
  const double c = local_speed(track, z, window);
  if (std::isfinite(c)) r.speed_depth = z, r.c = c;
  return r;
}

double local_speed(const std::vector<FrontSample>& track, double z, double window) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double half = std::max(3.0, z * window);
  const double lo = z - half, hi = z + half;
  if (lo < 0 || track.empty()) return nan;
  // Samples inside the depth window, in time order; the track must have passed the far end.
  std::vector<const FrontSample*> in;
  bool beyond = false;
  for (const auto& s : track) {
    if (s.depth > hi) beyond = true;
    if (s.depth >= lo && s.depth <= hi) in.push_back(&s);
  }
  if (!beyond || in.size() < 8) return nan;
  const double span = in.back()->time - in.front()->time;
  if (!(span > 0)) return nan;
  // Median of secant slopes over a lag of a quarter of the window's duration:
  // a hop of the fastest grain to another lobe spoils only the secants that straddle it.
  const double lag = 0.25 * span;
  std::vector<double> slopes;
  slopes.reserve(in.size());
  std::size_t j = 0;
  for (std::size_t i = 0; i < in.size(); ++i) {
    if (j < i) j = i;
    while (j < in.size() && in[j]->time < in[i]->time + lag) ++j;
    if (j == in.size()) break;
    slopes.push_back((in[j]->depth - in[i]->depth) / (in[j]->time - in[i]->time));
  }
  if (slopes.size() < 4) return nan;
  auto mid = slopes.begin() + slopes.size() / 2;
  std::nth_element(slopes.begin(), mid, slopes.end());
  return *mid;
}

std::vector<double> log_spaced_depths(double from, double to, int per_decade) {
  std::vector<double> z;
  if (!(from > 0) || !(to > from)) return z;
  const double l0 = std::log10(from), l1 = std::log10(to);
  const int n = std::max(2, int(std::ceil((l1 - l0) * per_decade)) + 1);
  for (int i = 0; i < n; ++i) z.push_back(std::pow(10.0, l0 + (l1 - l0) * i / (n - 1)));
  return z;
}

PowerLawFit fit_power_law(const std::vector<double>& z, const std::vector<double>& c) {
  PowerLawFit f;
  std::vector<double> x, y;
  for (std::size_t i = 0; i < z.size(); ++i)
    if (z[i] > 0 && c[i] > 0 && std::isfinite(c[i])) {
      x.push_back(std::log(z[i]));
      y.push_back(std::log(c[i]));
    }
  f.points = int(x.size());
  if (f.points < 3) return f;
  double xm = 0, ym = 0;
  for (std::size_t i = 0; i < x.size(); ++i) xm += x[i], ym += y[i];
  xm /= x.size();
  ym /= y.size();
  double sxx = 0, sxy = 0;
  for (std::size_t i = 0; i < x.size(); ++i) sxx += (x[i] - xm) * (x[i] - xm), sxy += (x[i] - xm) * (y[i] - ym);
  f.slope = sxy / sxx;
  f.intercept = ym - f.slope * xm;
  double ssr = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    double r = y[i] - (f.intercept + f.slope * x[i]);
    ssr += r * r;
  }
  f.slope_err = std::sqrt(ssr / (x.size() - 2) / sxx);
  f.from = std::exp(x.front());
  f.to = std::exp(x.back());
  return f;
}

}  // namespace gp
