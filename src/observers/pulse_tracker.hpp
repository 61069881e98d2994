// The pulse front, tracked two ways at every sample.
//
// Leading edge (`FrontSample::edge`): the deepest row whose speed exceeds a
// threshold, refined to a sub-row depth by interpolating log speed to the
// threshold between that row and the next deeper one. The threshold is
// kEdgeFraction of the pulse's amplitude (the fastest row at the last sample)
// and at least kNoiseFactor × the noise floor, the median row speed measured
// ahead of the edge (sideways noise or rattlers ahead must not be taken for
// the pulse). Nothing behind the edge can capture it: heavy or light surfaces,
// rattlers and voids leave it where the disturbance has reached. It decides
// whether the front is still advancing (Simulation's stall guard).
//
// Fastest row (`FrontSample::depth`, the paper's definition): the row of
// largest speed, searched over a window around the last one (physics.md: with
// voids, energy scattered near the surface can outweigh the pulse) and never
// deeper than the leading edge. It is refined by a parabola through its
// neighbours' speeds, which turns the staircase of integer rows into a smooth
// track for the derivative; c(z) and the arrival times are read from it. In a
// pristine column the edge runs ahead of the fastest row by a little (the
// precursor), so the fastest-row track is the one the paper's protocol gives;
// when it falls behind the edge by more than max_lag() rows, grains behind the
// pulse stay faster than the pulse and the paper's front is lost (Simulation
// stops the run, naming it).
#pragma once

#include <cmath>
#include <cstdint>
#include <optional>
#include <utility>
#include <vector>

#include "model/column.hpp"
#include "run/simulation.hpp"

namespace gp {

class PulseTracker {
 public:
  // The fastest-row search covers track_window rows ahead of the last front and at most
  // kBehindRows behind it (a pulse is narrower than that; rattlers behind it are not the front).
  static constexpr int kBehindRows = 16;
  // Leading-edge threshold, relative to the pulse's amplitude: the fastest row at the last sample
  // (at the first sample, the kicked surface). The precursor
  // ahead of a pulse falls off super-exponentially, so the edge leads the fastest row by only a little
  // (measured: 28 rows at depth 270 in 2D, 101 at depth 9000 in 1D). It is small so that a pulse
  // crossing a much heavier grain (which transmits ~2 m/M of the speed) still moves the edge: at 1e-3
  // a 30 % × 1000-heavier column stalled at depth 18.
  static constexpr double kEdgeFraction = 1e-6;
  // The threshold is at least this multiple of the noise floor (the median row speed 32–160 rows ahead).
  static constexpr double kNoiseFactor = 10.0;
  static constexpr std::size_t kNoiseEvery = 16;  // samples between noise-floor measurements
  // How far the fastest row may lag the leading edge before the pulse counts as lost: twice the
  // largest lag measured on the asset scenes, which grows like the pulse's width, z^(1/3) (1D n = 6
  // weak: 193 rows at depth 9193, 0.49 of this bound; n = 5/2: 101 rows at 9101, 0.25).
  static int max_lag(int edge_depth) { return 64 + int(16.0 * std::cbrt(double(edge_depth))); }
  PulseTracker(const ColumnModel& m, int track_window);
  FrontSample sample(const ColumnState& s);
  // sample() at a step inside a multi-step pass, from what the pass recorded there
  // (Stepper::step_many's StepRecording; 1D): vz of grains [lo, hi) at that step, time and
  // active region. The same sample, bit for bit, as sample() of the state at that step, as
  // long as the window holds what it reads (grains_read_by_next); a read outside it throws.
  FrontSample sample_recorded(std::int64_t step, double time, int active_from, const double* vz, int lo, int hi);
  // Grains [lo, hi) that the next `samples` samples can read at most, provided that no grain
  // deeper than depth `moving` moves meanwhile; none (whole-column search, or no sample yet):
  // they may read anything. The bound follows find_edge and sample: the edge moves only to a
  // moving row or ≤ 16 rows up a sample, the fastest row ≤ 16 rows up from it or the edge.
  std::optional<std::pair<int, int>> grains_read_by_next(int samples, int moving) const;
  const std::vector<FrontSample>& track() const { return track_; }
  double deepest() const { return deepest_; }            // deepest fastest-row depth seen so far
  double deepest_edge() const { return deepest_edge_; }  // deepest leading-edge depth seen so far
  int front_row() const { return front_row_; }           // centre of the next fastest-row search
  double noise_floor() const { return noise_; }          // last measured row-speed noise ahead of the edge
  // Continues from a checkpoint (run/checkpoint.hpp); the edge's depth is read off the track.
  void restore(std::vector<FrontSample> track, int front_row, double deepest, double noise_floor);

 private:
  // What a sample reads: the live state, or a pass's recorded window of velocities.
  struct Input {
    std::int64_t step;
    double time;
    int active_from;
    const ColumnState* state = nullptr;
    const double* vz = nullptr;  // recorded, grains [lo, hi)
    int lo = 0, hi = 0;
  };
  FrontSample sample(const Input& in);
  double row_speed2(const Input& in, int row) const;
  double find_edge(const Input& in);  // updates edge_row_, returns the refined edge depth
  const ColumnModel& m_;
  int window_;
  int front_row_;
  int edge_row_;
  double deepest_ = 0.0, deepest_edge_ = 0.0;
  double noise_ = 0.0;  // last measured noise floor (row speed) ahead of the edge
  std::vector<FrontSample> track_;
  std::vector<double> ahead_;  // scratch: squared row speeds well ahead of the edge
};

}  // namespace gp
