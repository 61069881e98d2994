// `grainpulse run`: scene → simulation → observers → sinks (run.h5, summary.json, frames).
#pragma once

#include <string>
#include <vector>

namespace gp {

struct RunOptions {
  std::string scene_path;              // empty = embedded default scene
  std::vector<std::string> overrides;  // --set key=value
  std::string out_dir = "out";
  std::string movie, frames;           // shortcuts for render.movie / render.frames
  bool quiet = false;
  bool error_estimate = false;         // step-doubling rerun at dt/2 (summary.json: error_estimate)
  std::string resume_dir;              // --resume DIR: continue the run in DIR from its newest checkpoint
};

// Returns the process exit code: 0 completed, 3 numerical failure, 128 + signal when interrupted
// (130 SIGINT, 143 SIGTERM, 129 SIGHUP). Throws SceneError / std::runtime_error for refused input.
int run_command(const RunOptions& opt);

// Installs SIGINT/SIGTERM/SIGHUP handlers that ask running loops to stop at the next step
// boundary; a second signal exits at once.
void install_stop_handlers();
bool stop_requested();
int stop_signal();
// Asks running loops to stop as if `sig` had arrived (a stop relayed from another MPI rank of a
// sweep). A real signal afterwards still counts as the first one, so it does not exit at once.
void request_stop(int sig);

}  // namespace gp
