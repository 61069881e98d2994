// A one-line progress bar with ETA, drawn only when stdout is a terminal.
#pragma once

#include <chrono>
#include <string>

namespace gp {

class ProgressBar {
 public:
  explicit ProgressBar(bool enabled);
  // fraction in [0, 1]; label is shown after the bar.
  void update(double fraction, const std::string& label);
  void done();

 private:
  bool enabled_;
  std::chrono::steady_clock::time_point start_, last_;
  bool drawn_ = false;
};

bool stdout_is_terminal();

}  // namespace gp
