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
};

// Returns the process exit code: 0 completed, 3 numerical failure, 130/143 interrupted by SIGINT/SIGTERM.
int run_command(const RunOptions& opt);

// Installs SIGINT/SIGTERM handlers that ask running loops to stop at the next step boundary.
void install_stop_handlers();
bool stop_requested();
int stop_signal();

}  // namespace gp
