// `grainpulse render RUN.h5 --movie out.mp4 [--frames DIR] [--set render.colour=…]`:
// draws the snapshots stored in a run again, with other render settings,
// without re-simulating; `--time T --png F.png` draws the one stored nearest T.
// Relative output paths are relative to --out, by default the run file's folder
// (sinks/output_path.hpp).
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace gp {

struct RenderOptions {
  std::string run_file;
  std::vector<std::string> overrides;  // only render.* keys
  std::string movie, frames;
  std::string out;             // output folder ("" = the run file's)
  std::optional<double> time;  // --time: one snapshot, the stored one nearest this time
  std::string png;             // --png: its picture
  bool quiet = false;
};

int render_command(const RenderOptions& opt);

}  // namespace gp
