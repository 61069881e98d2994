#include "cli/progress.hpp"

#include <algorithm>
#include <cstdio>
#include <unistd.h>

#include <fmt/format.h>

namespace gp {

bool stdout_is_terminal() { return ::isatty(STDOUT_FILENO) == 1; }

ProgressBar::ProgressBar(bool enabled, double start_fraction)
    : enabled_(enabled), start_fraction_(std::clamp(start_fraction, 0.0, 1.0)), start_(std::chrono::steady_clock::now()),
      last_(start_ - std::chrono::seconds(1)) {}

void ProgressBar::update(double fraction, const std::string& label) {
  if (!enabled_) return;
  auto now = std::chrono::steady_clock::now();
  if (now - last_ < std::chrono::milliseconds(200)) return;
  last_ = now;
  fraction = std::clamp(fraction, 0.0, 1.0);
  const int width = 30, filled = int(fraction * width);
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const double done_here = fraction - start_fraction_;
  std::string eta = done_here > 0.01 ? fmt::format("ETA {:.0f} s", elapsed * (1 - fraction) / done_here) : "ETA --";
  std::string bar(filled, '#');
  bar += std::string(width - filled, '.');
  std::fprintf(stdout, "\r[%s] %3.0f%%  %s  %s   ", bar.c_str(), 100 * fraction, label.c_str(), eta.c_str());
  std::fflush(stdout);
  drawn_ = true;
}

void ProgressBar::done() {
  if (enabled_ && drawn_) {
    std::fprintf(stdout, "\r%*s\r", 100, "");
    std::fflush(stdout);
  }
}

}  // namespace gp
