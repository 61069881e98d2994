// Running a sweep's runs: on `jobs` threads of this process, or handed out by
// rank 0 to every MPI rank (sweep/ranks.hpp). Either way the runs are taken
// in the given order (dearest first), one at a time per free slot, so a
// short run never waits behind a long one that has not started.
//
// Stopping: once stop_signal() is non-zero no run starts; the runs in flight
// stop themselves (they poll the same signal) and report as interrupted.
#pragma once

#include <chrono>
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "sweep/sweep_table.hpp"

namespace gp::sweep {

struct SweepHooks {
  // Runs sweep run `index` here and returns its row (any thread, any rank).
  std::function<SweepRow(std::size_t index)> execute;
  // The row of a run handed out but not started because a stop came first (status "pending").
  std::function<SweepRow(std::size_t index)> not_run;
  // On the coordinator only (rank 0's main thread): a run was handed to a worker; it finished.
  std::function<void(std::size_t index, const std::string& worker)> on_start;
  std::function<void(std::size_t index, const std::string& worker, const SweepRow& row)> on_finish;
  std::function<void()> tick;  // on the coordinator, every few tens of milliseconds
  std::function<int()> stop_signal;          // non-zero once this process was asked to stop (SIGINT, SIGTERM)
  std::function<void(int)> request_stop;     // ask this process's runs to stop (a stop relayed from another rank)
};

// Runs `order` on `jobs` threads; returns the stop signal (0 = every run finished).
int run_local(const std::vector<std::size_t>& order, int jobs, const SweepHooks& hooks);

}  // namespace gp::sweep
