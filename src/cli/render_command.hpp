// `grainpulse render RUN.h5 --movie out.mp4 [--frames DIR] [--set render.colour=…]`:
// draws the snapshots stored in a run again, with other render settings,
// without re-simulating.
#pragma once

#include <string>
#include <vector>

namespace gp {

struct RenderOptions {
  std::string run_file;
  std::vector<std::string> overrides;  // only render.* keys
  std::string movie, frames;
  bool quiet = false;
};

int render_command(const RenderOptions& opt);

}  // namespace gp
