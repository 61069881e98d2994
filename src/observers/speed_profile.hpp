// Local pulse speed c(z) from the front track, and the log–log power-law fit.
//
// Derivative used (stated in the README): c(z) is the median of secant
// slopes Δdepth/Δt of the sampled front track, over pairs of samples a lag τ
// apart (τ = a quarter of the time the front spends in z(1 ± w), w = 0.05),
// both inside that depth window. Deep in the column the pulse is a wave
// packet whose leading lobes have nearly equal speed, so the fastest grain
// now and then hops to a lobe ~30 grains behind or ahead; a plain regression
// (or the derivative of the arrival curve) turns each hop into a 5 % error,
// while the median ignores the minority of secants that straddle a hop.
// The fit of log c against log z uses depths spaced 16 per decade; its
// standard error is the ordinary least-squares one (neighbouring windows
// overlap, so it is a nominal figure). T(z), the first time the refined
// front reached z, is reported separately as the arrival time.
#pragma once

#include <vector>

#include "run/simulation.hpp"

namespace gp {

// T(z) for z = 0..max_depth (NaN where the front has not arrived).
std::vector<double> arrival_times(const std::vector<FrontSample>& track, int max_depth);

// Local speed at depth z, NaN if the window is not covered by the track.
double local_speed(const std::vector<FrontSample>& track, double z, double window);

// What a frame header, the panel and `grainpulse render` show of the pulse at one moment, from the
// front track up to that moment alone (the run's live track, or run.h5's stored one cut at the
// frame's time: the same samples, so the same numbers). c is the local speed at the newest depth
// whose window z(1 ± w) the track has passed, `speed_depth`; the caller evaluates c0 there too,
// so that c/c0 compares one depth (with c0 at the front's depth it was off by the window's lag).
FrontReading front_reading(const std::vector<FrontSample>& track, double window);

// Depths spaced `per_decade` per decade in [from, to].
std::vector<double> log_spaced_depths(double from, double to, int per_decade = 16);

PowerLawFit fit_power_law(const std::vector<double>& z, const std::vector<double>& c);

}  // namespace gp
