#include "observers/pulse_tracker.hpp"

#include <algorithm>
#include <cmath>

namespace gp {

PulseTracker::PulseTracker(const ColumnModel& m, int track_window)
    : m_(m), window_(track_window), front_row_(m.rows - 1), edge_row_(m.rows - 1) {}

void PulseTracker::restore(std::vector<FrontSample> track, int front_row, double deepest, double noise_floor) {
  track_ = std::move(track), front_row_ = front_row, deepest_ = deepest, noise_ = noise_floor;
  deepest_edge_ = 0.0;
  for (const auto& f : track_) deepest_edge_ = std::max(deepest_edge_, f.edge);
  edge_row_ = track_.empty() ? m_.rows - 1 : m_.row_of_depth(int(std::floor(track_.back().edge)));
}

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

double PulseTracker::find_edge(const ColumnState& s) {
  // Depths that can move: rows below active_from are exactly at rest (and row 0 is fixed).
  const int d_max = m_.depth_of_row(std::max(1, s.active_from));
  const int E = m_.depth_of_row(edge_row_);
  const int reach = window_ > 0 ? window_ : m_.rows;
  const int lo = std::max(0, E - reach), hi = std::min(d_max, E + reach);
  if (hi < lo) return double(E);
  speed_.assign(std::size_t(hi - lo + 1), 0.0);
  double amplitude = 0.0;
  for (int d = lo; d <= hi; ++d) {
    speed_[d - lo] = std::sqrt(row_speed2(s, m_.row_of_depth(d)));
    amplitude = std::max(amplitude, speed_[d - lo]);
  }
  // Noise floor: the median row speed well ahead of the edge, where only noise (or the pulse's
  // super-exponentially small precursor) lives. Near the bottom that band runs out: the last
  // measured floor stands (without it, noise near the bottom would pull the edge down to it).
  const int ahead_from = E + 32;
  if (hi - ahead_from >= 16) {
    ahead_.assign(speed_.begin() + (ahead_from - lo), speed_.end());
    auto mid = ahead_.begin() + ahead_.size() / 2;
    std::nth_element(ahead_.begin(), mid, ahead_.end());
    noise_ = *mid;
  }
  const double threshold = std::max(kEdgeFraction * amplitude, kNoiseFactor * noise_);
  if (!(threshold > 0.0)) return double(E);
  int edge = -1;
  for (int d = hi; d >= lo; --d)
    if (speed_[d - lo] > threshold) {
      edge = d;
      break;
    }
  if (edge < 0) return double(E);
  edge_row_ = m_.row_of_depth(edge);
  // Sub-row depth: where log speed crosses the threshold between the edge row and the next deeper one.
  double frac = 0.0;
  if (edge < hi) {
    const double s0 = speed_[edge - lo], s1 = speed_[edge + 1 - lo];
    if (s1 > 0.0) frac = std::clamp(std::log(s0 / threshold) / std::log(s0 / s1), 0.0, 1.0);
  }
  return edge + frac;
}

FrontSample PulseTracker::sample(const ColumnState& s) {
  const double edge = find_edge(s);
  const int edge_depth = m_.depth_of_row(edge_row_);
  int lo = std::max(1, s.active_from), hi = m_.rows - 1;
  if (window_ > 0) {
    // Ahead of the front the window is wide (a strong pulse can move many rows
    // between samples); behind it only kBehindRows, so grains left rattling
    // near voids or the surface cannot capture the tracker once the pulse has gone.
    lo = std::max(lo, front_row_ - window_);
    hi = std::min(hi, front_row_ + std::min(window_, kBehindRows));
    // Never more than track_window rows behind the leading edge: something behind the pulse
    // that stays faster (a heavy kicked surface) must not hold the front back.
    hi = std::min(hi, m_.row_of_depth(std::max(0, edge_depth - window_)));
  }
  lo = std::max(lo, edge_row_);  // never deeper than the leading edge
  if (lo > hi) lo = edge_row_, hi = std::min(m_.rows - 1, edge_row_ + kBehindRows);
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
  FrontSample f{s.step, s.time, double(m_.depth_of_row(best)) - offset, best, std::sqrt(std::max(best_v2, 0.0)), edge};
  deepest_ = std::max(deepest_, f.depth);
  deepest_edge_ = std::max(deepest_edge_, edge);
  track_.push_back(f);
  return f;
}

}  // namespace gp
