// The one rule for output paths (render.movie, render.frames, and the --movie, --frames and
// --png flags of `run` and `render`): a relative path is relative to the output folder — `run
// --out DIR`, or for `render` the run file's folder unless its --out names another — never to
// the current folder, so `render.movie = "pulse.mp4"` in a scene run with --out runs/x writes
// runs/x/pulse.mp4 however it was given. An absolute path is taken as it is.
#pragma once

#include <filesystem>
#include <string>

namespace gp {

inline std::filesystem::path output_path(const std::filesystem::path& out_dir, const std::string& path) {
  const std::filesystem::path p(path);
  return p.is_absolute() || out_dir.empty() ? p : out_dir / p;
}

}  // namespace gp
