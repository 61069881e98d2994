#include "study/peak_probe.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace gp {

namespace {

// Cubic through (−1, y0), (0, y1), (1, y2), (2, y3), evaluated at x.
double cubic(const std::array<double, 4>& y, double x) {
  const double l0 = -x * (x - 1) * (x - 2) / 6.0;
  const double l1 = (x + 1) * (x - 1) * (x - 2) / 2.0;
  const double l2 = -(x + 1) * x * (x - 2) / 2.0;
  const double l3 = (x + 1) * x * (x - 1) / 6.0;
  return l0 * y[0] + l1 * y[1] + l2 * y[2] + l3 * y[3];
}

// Root in [0, 1] of the cubic through y, given y[1] and y[2] of opposite signs (bisection, then it is exact to ~1e-16).
double cubic_root(const std::array<double, 4>& y) {
  double lo = 0.0, hi = 1.0;
  const double flo = y[1];
  for (int i = 0; i < 80; ++i) {
    const double mid = 0.5 * (lo + hi);
    const double f = cubic(y, mid);
    if ((f > 0) == (flo > 0)) lo = mid;
    else hi = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace

PeakProbe::PeakProbe(const ColumnModel& m, double depth, std::int64_t every, double grid)
    : m_(m), depth_(depth), row_(m.row_of_depth(int(std::lround(depth)))), every_(every), grid_(grid) {
  if (row_ < 1 || row_ >= m.rows) throw std::invalid_argument("PeakProbe: depth outside the column's free grains");
}

void PeakProbe::observe(const ColumnState& s) {
  if (s.step % every_ != 0) return;
  const std::size_t b = std::size_t(row_) * m_.width, e = b + m_.width;
  double v = 0, a = 0;
  int n = 0;
  for (std::size_t i = b; i < e; ++i) {
    if (!m_.present[i]) continue;
    v += s.vz[i];
    a += s.az[i];
    ++n;
  }
  if (n) v /= n, a /= n;
  j_ = s.step / every_;
  sample(v, a);
}

void PeakProbe::sample(double v, double a) {
  for (int k = 0; k < 3; ++k) v_[k] = v_[k + 1], a_[k] = a_[k + 1];
  v_[3] = v;
  a_[3] = a;
  filled_ = std::min(filled_ + 1, 4);
  if (filled_ < 4) return;
  // d|v|/dt has the sign of v·a: a maximum of |v| between samples 1 and 2 (times (j−2)Δ and (j−1)Δ).
  const double sgn = v_[1] >= 0 ? 1.0 : -1.0;
  const double f1 = sgn * a_[1], f2 = sgn * a_[2];
  if (!(f1 > 0 && f2 <= 0) || v_[1] == 0.0) return;
  std::array<double, 4> f{sgn * a_[0], f1, f2, sgn * a_[3]};
  const double x = f2 == 0.0 ? 1.0 : cubic_root(f);
  const double t = (double(j_ - 2) + x) * grid_;
  const double speed = std::fabs(cubic(v_, x));
  // A maximum below half the largest so far can never be selected: keep the list short.
  running_max_ = std::max(running_max_, speed);
  if (speed >= 0.5 * running_max_) maxima_.push_back({t, speed});
}

double PeakProbe::peak_time() const {
  double vmax = 0;
  for (const auto& p : maxima_) vmax = std::max(vmax, p.speed);
  for (const auto& p : maxima_)
    if (p.speed >= 0.5 * vmax && vmax > 0) return p.time;
  return std::numeric_limits<double>::quiet_NaN();
}

double PeakProbe::peak_speed() const {
  double vmax = 0;
  for (const auto& p : maxima_) vmax = std::max(vmax, p.speed);
  for (const auto& p : maxima_)
    if (p.speed >= 0.5 * vmax && vmax > 0) return p.speed;
  return std::numeric_limits<double>::quiet_NaN();
}

}  // namespace gp
