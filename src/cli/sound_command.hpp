// `grainpulse sound [SCENE] [--set …] --out DIR`: sound the scene's column for its [[inclusion]]s
// (analysis/sounding.hpp) and write DIR/sounding.json, DIR/sounding.png, DIR/run.h5 (the column with its
// inclusions, the surface sensor first) and DIR/reference.h5 (the same column without them).
#pragma once

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace gp {

struct SoundOptions {
  std::string scene_path;
  std::vector<std::string> overrides;
  std::string out_dir = "sounding";
  double max_time = 0;  // 0: until the deepest inclusion's echo is back (analysis/sounding.hpp)
  bool quiet = false;
};

CLI::App* add_sound_command(CLI::App& app, SoundOptions& opt);
int sound_command(const SoundOptions& opt);

}  // namespace gp
