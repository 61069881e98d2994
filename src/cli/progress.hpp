// A one-line progress bar with ETA, drawn only when stdout is a terminal.
#pragma once

#include <chrono>
#include <string>

namespace gp {

class ProgressBar {
 public:
  // start_fraction: what was done before this process (a resumed run), left out of the ETA's rate.
  explicit ProgressBar(bool enabled, double start_fraction = 0.0);
  // fraction in [0, 1] of the run's cost (not its depth: the cost per row grows as the active
  // region does); label is shown after the bar.
  void update(double fraction, const std::string& label);
  void done();

 private:
  bool enabled_;
  double start_fraction_;
  std::chrono::steady_clock::time_point start_, last_;
  bool drawn_ = false;
};

bool stdout_is_terminal();

}  // namespace gp
