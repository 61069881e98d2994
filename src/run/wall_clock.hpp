// Wall-clock timing for the cost figures every run reports (stepping, build, frames).
#pragma once

#include <chrono>

namespace gp {

using WallClock = std::chrono::steady_clock;

inline double seconds_since(WallClock::time_point t0) {
  return std::chrono::duration<double>(WallClock::now() - t0).count();
}

// Adds the wall time of its own lifetime to total, also when the scope is left by an exception.
class AddElapsed {
 public:
  explicit AddElapsed(double& total) : total_(total) {}
  ~AddElapsed() { total_ += seconds_since(t0_); }
  AddElapsed(const AddElapsed&) = delete;
  AddElapsed& operator=(const AddElapsed&) = delete;

 private:
  double& total_;
  WallClock::time_point t0_ = WallClock::now();
};

}  // namespace gp
