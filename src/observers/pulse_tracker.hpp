// Pulse front: the grain (1D) or row (2D) of largest speed, as in the paper.
//
// The search runs over a window around the last known front (physics.md: with
// voids, energy scattered near the surface can outweigh the pulse, so the
// global fastest grain stops marking the front). The fastest row is refined to
// a sub-row depth by a parabola through its neighbours' speeds, which turns the
// staircase of integer rows into a smooth track for the derivative.
#pragma once

#include <utility>
#include <vector>

#include "model/column.hpp"
#include "run/simulation.hpp"

namespace gp {

class PulseTracker {
 public:
  // The search covers track_window rows ahead of the last front and at most
  // kBehindRows behind it (a pulse is narrower than that; rattlers behind it are not the front).
  static constexpr int kBehindRows = 16;
  PulseTracker(const ColumnModel& m, int track_window);
  FrontSample sample(const ColumnState& s);
  const std::vector<FrontSample>& track() const { return track_; }
  double deepest() const { return deepest_; }  // deepest front depth seen so far
  int front_row() const { return front_row_; }  // centre of the next search window
  // Continues from a checkpoint (run/checkpoint.hpp).
  void restore(std::vector<FrontSample> track, int front_row, double deepest) {
    track_ = std::move(track), front_row_ = front_row, deepest_ = deepest;
  }

 private:
  double row_speed2(const ColumnState& s, int row) const;
  const ColumnModel& m_;
  int window_;
  int front_row_;
  double deepest_ = 0.0;
  std::vector<FrontSample> track_;
};

}  // namespace gp
