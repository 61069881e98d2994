#include "camera.hpp"

#include <algorithm>
#include <cmath>

namespace gp::render {

double clamp_camera_depth(double depth, int window_rows, int rows) {
  const double half = 0.5 * window_rows;
  const double top = half - 0.5;               // window's top edge at the surface
  const double bottom = (rows - 1) - half + 0.5;  // window's bottom edge at the floor
  if (bottom <= top) return 0.5 * (rows - 1);  // column shorter than the window: centre it
  return std::clamp(depth, top, bottom);
}

double Camera::follow(double front, int window_rows, int rows) {
  if (std::isnan(depth)) {
    depth = std::isnan(front) ? 0.0 : front;
    velocity = 0;
  } else if (std::isnan(front)) {
    depth += velocity;
  } else {
    const double predicted = depth + velocity;
    const double residual = front - predicted;
    depth = predicted + alpha * residual;
    velocity += beta * residual;
  }
  if (!std::isnan(front)) {
    const double slack = 0.5 * keep_inside * window_rows;
    depth = std::clamp(depth, front - slack, front + slack);
  }
  // Clamp the reported centre but not the internal state's velocity: at the
  // surface the front is "above" the clamped window for the first frames.
  depth = clamp_camera_depth(depth, window_rows, rows);
  return depth;
}

double PeakTracker::update(double peak) {
  if (!std::isfinite(peak)) return value;
  if (std::isnan(value) || peak >= value)
    value = peak;
  else
    value += fall * (peak - value);
  return value;
}

}  // namespace gp::render
