#include "observers/pulse_tracker.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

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
double PulseTracker::row_speed2(const Input& in, int row) const {
  const std::size_t b = std::size_t(row) * m_.layer_size(), e = b + m_.layer_size();
  double sum = 0.0;
  int n = 0;
  for (std::size_t i = b; i < e; ++i) {
    if (!m_.present[i]) continue;
    if (in.state) {
      sum += speed2(*in.state, i);
    } else {
      if (long(i) < in.lo || long(i) >= in.hi)
        throw std::logic_error(fmt::format("PulseTracker: a recorded sample at step {} read grain {}, outside the "
                                           "recorded grains [{}, {}) (grains_read_by_next is too narrow)",
                                           in.step, i, in.lo, in.hi));
      const double v = in.vz[i - in.lo];
      sum += v * v;  // speed2() of a 1D state: vz² alone
    }
    ++n;
  }
  return n ? sum / n : 0.0;
}

std::optional<std::pair<int, int>> PulseTracker::grains_read_by_next(int samples, int moving) const {
  if (window_ <= 0 || track_.empty() || m_.layer_size() != 1) return std::nullopt;
  const int E = m_.depth_of_row(edge_row_), F = m_.depth_of_row(front_row_);
  // Deepest: the noise band reaches 160 rows past the edge, which never passes a moving row.
  const int deep = std::max(E, moving) + 161;
  // Shallowest: each sample may move the edge 16 rows up and the fastest row 16 above that,
  // and reads one row above its fastest row.
  const long shallow = long(std::min(E, F)) - 32L * (samples + 1) - 17;
  const int lo = std::max(0, m_.row_of_depth(std::min(deep, m_.rows - 1)));
  const int hi = int(std::min<long>(m_.rows, m_.row_of_depth(int(std::max(0L, shallow))) + 1L));
  return std::make_pair(lo, hi);
}

double PulseTracker::find_edge(const Input& s) {
  // Depths that can move: rows below active_from are exactly at rest (and row 0 is fixed).
  const int d_max = m_.depth_of_row(std::max(1, s.active_from));
  const int E = m_.depth_of_row(edge_row_);
  const int reach = window_ > 0 ? window_ : m_.rows;
  const int hi = std::min(d_max, E + reach);
  if (hi < 0) return double(E);
  auto speed2 = [&](int d) { return row_speed2(s, m_.row_of_depth(d)); };
  // Noise floor, every kNoiseEvery samples (every sample until it is nonzero): the median row speed
  // well ahead of the edge, where only noise (or the pulse's super-exponentially small precursor)
  // lives. Near the bottom that band runs out: the last measured floor stands (without it, noise near
  // the bottom would pull the edge down).
  const int ahead_from = E + 32, ahead_to = std::min(hi, E + 32 + 128);
  if ((noise_ == 0.0 || track_.size() % kNoiseEvery == 0) && ahead_to - ahead_from >= 16) {
    ahead_.clear();
    for (int d = ahead_from; d <= ahead_to; ++d) ahead_.push_back(speed2(d));
    auto mid = ahead_.begin() + ahead_.size() / 2;
    std::nth_element(ahead_.begin(), mid, ahead_.end());
    noise_ = std::sqrt(*mid);
  }
  // Amplitude: the fastest row at the last sample (the first sample has none: the kicked surface).
  double amplitude2 = track_.empty() ? 0.0 : track_.back().speed * track_.back().speed;
  if (track_.empty())
    for (int d = 0; d <= std::min(hi, E + kBehindRows); ++d) amplitude2 = std::max(amplitude2, speed2(d));
  const double threshold = std::max(kEdgeFraction * std::sqrt(amplitude2), kNoiseFactor * noise_);
  if (!(threshold > 0.0)) return double(E);
  const double threshold2 = threshold * threshold;
  // Walk from a few rows ahead of the last edge: deeper while rows are above the threshold, else
  // shallower to the first row above it. The edge moves ≤ 0.2 rows per sample at c0 (sample_every),
  // so this reads a handful of rows; the precursor ahead falls off monotonically, and an isolated
  // fast row far ahead (a rattler, noise) is never reached.
  int d = std::min(hi, E + 8);
  int edge = -1;
  double s0 = speed2(d), s1 = 0.0;
  if (s0 > threshold2) {
    while (d < hi) {
      const double next = speed2(d + 1);
      if (!(next > threshold2)) {
        s1 = next;
        break;
      }
      s0 = next, ++d;
    }
    edge = d;
  } else {
    for (s1 = s0, --d; d >= std::max(0, E - kBehindRows); s1 = s0, --d)
      if ((s0 = speed2(d)) > threshold2) {
        edge = d;
        break;
      }
  }
  if (edge < 0) return double(E);
  edge_row_ = m_.row_of_depth(edge);
  // Sub-row depth: where log speed crosses the threshold between the edge row and the next deeper one.
  double frac = 0.0;
  if (edge < hi && s1 > 0.0) frac = std::clamp(std::log(s0 / threshold2) / std::log(s0 / s1), 0.0, 1.0);
  return edge + frac;
}

FrontSample PulseTracker::sample(const ColumnState& s) { return sample(Input{s.step, s.time, s.active_from, &s}); }

FrontSample PulseTracker::sample_recorded(std::int64_t step, double time, int active_from, const double* vz, int lo,
                                          int hi) {
  return sample(Input{step, time, active_from, nullptr, vz, lo, hi});
}

FrontSample PulseTracker::sample(const Input& s) {
  const double edge = find_edge(s);
  int lo = std::max(1, s.active_from), hi = m_.rows - 1;
  if (window_ > 0) {
    // Ahead of the front the window is wide (a strong pulse can move many rows
    // between samples); behind it only kBehindRows, so grains left rattling
    // near voids or the surface cannot capture the tracker once the pulse has gone.
    lo = std::max(lo, front_row_ - window_);
    hi = std::min(hi, front_row_ + std::min(window_, kBehindRows));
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
