// The sweep's one progress line: runs done / total, failures, running, ETA.
//
// On a terminal it is redrawn in place; in a log (a Slurm job's output file)
// a line is printed at most every `log_every_s` seconds, and at the end. The
// ETA weighs the runs by their expected cost (sweep/run_cost.hpp), since the
// dearest runs go first and a count-based ETA would be far too pessimistic.
#pragma once

#include <chrono>
#include <cstddef>
#include <cstdio>
#include <string>

namespace gp::sweep {

class ProgressLine {
 public:
  ProgressLine(std::size_t total, std::size_t done_before, double cost_to_run, bool terminal, bool enabled,
               double log_every_s = 10.0);
  void started();
  void finished(bool failed, double cost);
  void cancelled();        // handed out, but a stop came before it started
  void tick();             // redraws or logs if due
  void done();             // the final line
  std::string text() const;

 private:
  void print(bool final_line);
  std::size_t total_, before_, done_ = 0, failed_ = 0, running_ = 0;
  double cost_to_run_, cost_done_ = 0;
  bool terminal_, enabled_;
  double log_every_s_;
  std::chrono::steady_clock::time_point start_, last_;
  bool dirty_ = false;
};

std::string format_duration(double seconds);  // "42 s", "3 min 05 s", "2 h 07 min"

}  // namespace gp::sweep
