// Arrival time of the pulse at a fixed depth, smooth in dt: the time at which
// the grain (1D) or row (2D, row-mean velocity) at that depth reaches its
// first large speed maximum.
//
// The probe samples (v, a) on a uniform time grid t_j = j Δ (the state after
// every k-th step, Δ = k dt). A maximum of |v| lies where sign(v)·a changes
// from + to −; it is located by the root of the cubic through a at the four
// samples around the change, and its height by the cubic through v. The
// "first large" maximum is the first whose height is at least half the
// largest seen (for a weak pulse the grain's velocity is a Bessel-like wave
// train whose first lobe is the largest; for a strong one a single hump).
//
// Comparing two runs sampled on the *same* grid, the interpolation's own
// error (a smooth function of the samples) cancels to first order, leaving
// the integrators' difference: hence the precision study samples every run
// at the coarsest dt of the sweep.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "model/column.hpp"

namespace gp {

class PeakProbe {
 public:
  // depth in grains/rows below the surface; every: sample every `every` steps; grid: Δ = every · dt.
  PeakProbe(const ColumnModel& m, double depth, std::int64_t every, double grid);
  // Call with the state after every step (samples when s.step % every == 0).
  void observe(const ColumnState& s);
  double depth() const { return depth_; }
  // Peak time (NaN if no maximum was seen) and speed there.
  double peak_time() const;
  double peak_speed() const;

  struct Peak {
    double time, speed;
  };
  const std::vector<Peak>& maxima() const { return maxima_; }

 private:
  void sample(double v, double a);
  const ColumnModel& m_;
  double depth_;
  int row_;
  std::int64_t every_;
  double grid_;
  std::int64_t j_ = -1;                       // index of the newest sample
  std::array<double, 4> v_{}, a_{};           // last four samples (oldest first)
  int filled_ = 0;
  double running_max_ = 0;
  std::vector<Peak> maxima_;
};

}  // namespace gp
