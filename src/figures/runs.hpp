// The runs behind the figures: scenes built from the embedded default plus
// overrides, run to completion through the sweep engine (sweep/runner.hpp,
// sweep/ranks.hpp) — `jobs` at a time in this process and, under mpirun, on
// every rank, dearest expected first. PLplot drawing happens afterwards, on
// rank 0 only, which therefore needs every run as a Simulation.
//
// A run another rank did comes back to rank 0 through a file: that rank
// leaves the run's end checkpoint (run/checkpoint.hpp: state, front track,
// energies, recorder samples) and outcome.json in DIR/.runs/<name>/, and
// rank 0 rebuilds the column from the scene and restores the checkpoint,
// which proves by its hashes that the rebuilt run is the one that ran. DIR
// must be a folder every rank sees (as a sweep's DIR is).
#pragma once

#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "run/simulation.hpp"
#include "sweep/ranks.hpp"

namespace gp::figures {

struct RunSpec {
  std::string name;                    // unique key, e.g. "1d_n2.5_v0.01"
  std::vector<std::string> overrides;  // "key=value" on top of the default scene
  bool probe_force = false;            // record the peak contact force per depth (Nesterenko)
};

struct RunOutcome {
  std::string name;
  std::unique_ptr<Simulation> sim;  // null if the scene was refused (then error says why)
  std::string error;
  std::vector<double> static_force, peak_force;  // per depth, when probe_force
  double wall_s = 0;
  std::string worker;  // where it ran: "job 0" in this process, "rank 1 job 0" under mpirun
};

// Where the runs go.
struct RunEngine {
  sweep::Ranks ranks;                   // one rank unless started under an MPI launcher
  int jobs = 2;                         // runs at a time per rank
  std::filesystem::path transfer_dir;   // DIR/.runs: other ranks' outcomes on their way to rank 0
};

class RunSet {
 public:
  // Runs every spec; log receives one line per finished run (on rank 0). On ranks other than 0
  // the set stays empty: they only run what rank 0 hands them.
  RunSet(const std::vector<RunSpec>& specs, const RunEngine& engine, const std::function<void(const std::string&)>& log);
  // In this process only, on `jobs` threads.
  RunSet(const std::vector<RunSpec>& specs, int jobs, const std::function<void(const std::string&)>& log);
  const RunOutcome& at(const std::string& name) const;  // throws if unknown
  bool ok(const std::string& name) const { return at(name).sim != nullptr; }
  const Simulation& sim(const std::string& name) const;  // throws (with the run's error) if refused
  double total_wall_s() const { return wall_s_; }
  // Rank 0's cost of taking back the other ranks' runs (reading records, rebuilding their columns).
  double handback_s() const { return handback_s_; }

 private:
  std::map<std::string, RunOutcome> runs_;
  double wall_s_ = 0, handback_s_ = 0;
};

// Runs one spec (used by RunSet; exposed for tests).
RunOutcome run_spec(const RunSpec& spec);

// The file transfer between ranks (exposed for tests): writes DIR/<name>/{checkpoint.h5, outcome.json}
// (outcome.json last, so a folder without it holds no result), and reads it back into an outcome whose
// Simulation is rebuilt from the spec's scene and restored. Both throw std::runtime_error naming the file.
void write_outcome_record(const std::filesystem::path& dir, const RunSpec& spec, const RunOutcome& outcome);
RunOutcome read_outcome_record(const std::filesystem::path& dir, const RunSpec& spec);

}  // namespace gp::figures
