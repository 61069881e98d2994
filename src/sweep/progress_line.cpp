#include "sweep/progress_line.hpp"

#include <cmath>

#include <fmt/format.h>

namespace gp::sweep {

std::string format_duration(double s) {
  if (!std::isfinite(s) || s < 0) return "--";
  if (s < 10) return fmt::format("{:.1f} s", s);
  if (s < 60) return fmt::format("{:.0f} s", s);
  if (s < 3600) return fmt::format("{} min {:02d} s", int(s / 60), int(std::fmod(s, 60)));
  return fmt::format("{} h {:02d} min", int(s / 3600), int(std::fmod(s, 3600) / 60));
}

ProgressLine::ProgressLine(std::size_t total, std::size_t done_before, double cost_to_run, bool terminal, bool enabled,
                           double log_every_s)
    : total_(total),
      before_(done_before),
      cost_to_run_(cost_to_run),
      terminal_(terminal),
      enabled_(enabled),
      log_every_s_(log_every_s),
      start_(std::chrono::steady_clock::now()),
      last_(start_) {}

void ProgressLine::started() { ++running_, dirty_ = true; }

void ProgressLine::finished(bool failed, double cost) {
  if (running_ > 0) --running_;
  ++done_;
  failed_ += failed;
  cost_done_ += cost;
  dirty_ = true;
}

void ProgressLine::cancelled() {
  if (running_ > 0) --running_;
  dirty_ = true;
}

std::string ProgressLine::text() const {
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  std::string eta = "ETA --";
  if (done_ + before_ >= total_) eta = "done";
  else if (cost_done_ > 0) eta = "ETA " + format_duration(elapsed * std::max(0.0, cost_to_run_ - cost_done_) / cost_done_);
  return fmt::format("sweep: {}/{} runs done{}, {} failed, {} running | {} elapsed, {}", done_ + before_, total_,
                     before_ ? fmt::format(" ({} before)", before_) : "", failed_, running_, format_duration(elapsed), eta);
}

void ProgressLine::print(bool final_line) {
  if (!enabled_) return;
  const std::string t = text();
  if (terminal_) std::fprintf(stdout, "\r%-100s%s", t.c_str(), final_line ? "\n" : "");
  else std::fprintf(stdout, "%s\n", t.c_str());
  std::fflush(stdout);
  last_ = std::chrono::steady_clock::now();
  dirty_ = false;
}

void ProgressLine::tick() {
  const double since = std::chrono::duration<double>(std::chrono::steady_clock::now() - last_).count();
  if (terminal_ ? (dirty_ || since > 1.0) && since > 0.2 : dirty_ && since >= log_every_s_) print(false);
}

void ProgressLine::done() { print(true); }

}  // namespace gp::sweep
