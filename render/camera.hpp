// Camera: where the main view looks, following the pulse front smoothly.
//
// Exponential smoothing toward the front depth, once per rendered frame. Plain
// smoothing lags a steadily moving target by v·(1−α)/α, which for a fast pulse
// can exceed half the window; so the camera also smooths the front's velocity
// (an alpha-beta tracker: no lag on a steady front). β = (α/2)² makes it
// critically damped in the continuous limit: a jump of the front is followed
// with ~10 % overshoot and no ringing. As a last guard the front never leaves
// the middle `keep_inside` fraction of the window.
#pragma once

#include <limits>

namespace gp::render {

struct Camera {
  double alpha = 0.3;         // position gain per frame (1 = jump to the front)
  double beta = 0.0225;       // velocity gain per frame, (alpha/2)²
  double keep_inside = 0.7;   // the front stays within this central fraction of the window

  double depth = std::numeric_limits<double>::quiet_NaN();  // current centre (rows below surface)
  double velocity = 0;        // rows per frame

  // Advances one frame toward front_depth (NaN: keep course) and returns the new
  // centre, clamped so the window stays inside a column of `rows` rows.
  double follow(double front_depth, int window_rows, int rows);
  void reset() { depth = std::numeric_limits<double>::quiet_NaN(); velocity = 0; }
};

// Centre depth that keeps a window of window_rows inside [0, rows − 1].
double clamp_camera_depth(double depth, int window_rows, int rows);

// Smooths a colour-scale maximum over frames: follows rises at once (so new
// peaks are never clipped) and falls back slowly (so colours don't flicker).
struct PeakTracker {
  double fall = 0.05;  // fraction of the gap closed per frame when the peak drops
  double value = std::numeric_limits<double>::quiet_NaN();
  double update(double peak);
};

}  // namespace gp::render
