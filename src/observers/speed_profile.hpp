// Local pulse speed c(z) from the front track, and the log–log power-law fit.
//
// Derivative used (stated in the README): the arrival time T(z) of the front
// at each integer depth is the first time the (monotone envelope of the)
// refined front depth reaches z, interpolated linearly between samples; c(z)
// is the least-squares slope of depth against T over the depths z(1 ± w),
// at least ±3 rows. The fit of log c against log z uses depths spaced 16 per
// decade; its standard error is the ordinary least-squares one (neighbouring
// points share arrivals, so it is a nominal figure, not an independent one).
#pragma once

#include <vector>

#include "run/simulation.hpp"

namespace gp {

// T(z) for z = 0..max_depth (NaN where the front has not arrived).
std::vector<double> arrival_times(const std::vector<FrontSample>& track, int max_depth);

// Local speed at depth z, NaN if the window is not covered.
double local_speed(const std::vector<double>& arrival, double z, double window);

// Depths spaced `per_decade` per decade in [from, to].
std::vector<double> log_spaced_depths(double from, double to, int per_decade = 16);

PowerLawFit fit_power_law(const std::vector<double>& z, const std::vector<double>& c);

}  // namespace gp
