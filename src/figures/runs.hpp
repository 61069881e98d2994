// The runs behind the figures: scenes built from the embedded default plus
// overrides, run to completion on a few threads (each Simulation is
// independent; PLplot drawing happens afterwards, on one thread).
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "run/simulation.hpp"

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
};

class RunSet {
 public:
  // Runs every spec on `jobs` threads; log receives one line per finished run.
  RunSet(const std::vector<RunSpec>& specs, int jobs, const std::function<void(const std::string&)>& log);
  const RunOutcome& at(const std::string& name) const;  // throws if unknown
  bool ok(const std::string& name) const { return at(name).sim != nullptr; }
  const Simulation& sim(const std::string& name) const;  // throws (with the run's error) if refused
  double total_wall_s() const { return wall_s_; }

 private:
  std::map<std::string, RunOutcome> runs_;
  double wall_s_ = 0;
};

// Runs one spec (used by RunSet; exposed for tests).
RunOutcome run_spec(const RunSpec& spec);

}  // namespace gp::figures
