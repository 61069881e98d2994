#include "observers/pulse_tracker.hpp"

#include <algorithm>
#include <cmath>

namespace gp {

PulseTracker::PulseTracker(const ColumnModel& m, int track_window)
    : m_(m), window_(track_window), front_row_(m.rows - 1) {}

// Mean squared speed of the grains present in a row.
double PulseTracker::row_speed2(const ColumnState& s, int row) const {
  const std::size_t b = std::size_t(row) * m_.width, e = b + m_.width;
  double sum = 0.0;
  int n = 0;
  for (std::size_t i = b; i < e; ++i) {
    if (!m_.present[i]) continue;
    double v2 = s.vz[i] * s.vz[i];
    if (m_.dimension == 2) v2 += s.vx[i] * s.vx[i];
    sum += v2;
    ++n;
  }
  return n ? sum / n : 0.0;
}

FrontSample PulseTracker::sample(const ColumnState& s) {
  int lo = std::max(1, s.active_from), hi = m_.rows - 1;
  if (window_ > 0) {
    // Ahead of the front the window is wide (a strong pulse can move many rows
    // between samples); behind it only kBehindRows, so grains left rattling
    // near voids or the surface cannot capture the tracker once the pulse has gone.
    lo = std::max(lo, front_row_ - window_);
    hi = std::min(hi, front_row_ + std::min(window_, kBehindRows));
  }
  int best = hi;
  double best_v2 = -1.0;
  for (int r = lo; r <= hi; ++r) {
    double v2 = row_speed2(s, r);
    if (v2 > best_v2) best_v2 = v2, best = r;
  }
  // Parabolic refinement on speeds (not squared speeds: the peak is closer to a parabola).
  double offset = 0.0;
  if (best > 1 && best < m_.rows - 1) {
    double sm = std::sqrt(row_speed2(s, best - 1)), s0 = std::sqrt(best_v2), sp = std::sqrt(row_speed2(s, best + 1));
    double denom = sm - 2.0 * s0 + sp;
    if (denom < 0.0) offset = std::clamp(0.5 * (sm - sp) / denom, -0.5, 0.5);
  }
  front_row_ = best;
  FrontSample f{s.step, s.time, double(m_.depth_of_row(best)) - offset, best, std::sqrt(std::max(best_v2, 0.0))};
  deepest_ = std::max(deepest_, f.depth);
  track_.push_back(f);
  return f;
}

}  // namespace gp
