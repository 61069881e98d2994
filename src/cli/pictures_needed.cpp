#include "cli/pictures_needed.hpp"

#include <filesystem>
#include <optional>
#include <string>

#include "scene/scene.hpp"
#include "sinks/checkpoint_io.hpp"
#include "sinks/run_file.hpp"
#include "sweep/ranks.hpp"
#include "sweep/sweep_file.hpp"

namespace gp {

namespace fs = std::filesystem;

namespace {

bool draws(const Scene& s) { return !s.render.movie.empty() || !s.render.frames.empty(); }

// The scene `run --resume DIR` would continue, looked for where find_resume_point looks
// (the periodic checkpoint first, then an interrupted run.h5), but read only: that one
// moves a dead run's temporary aside, which must happen once, in the program that resumes.
std::optional<std::string> stored_scene_toml(const fs::path& dir) {
  const fs::path run_h5 = dir / "run.h5";
  try {
    return read_checkpoint_file(checkpoint_file_for(run_h5)).scene_toml;
  } catch (const std::exception&) {
  }
  try {
    return validate_run_file(run_h5).scene_toml;
  } catch (const std::exception&) {
  }
  return std::nullopt;
}

}  // namespace

bool run_needs_pictures(const RunOptions& opt) {
  if (!opt.movie.empty() || !opt.frames.empty()) return true;
  try {
    if (opt.resume_dir.empty()) return draws(load_scene(opt.scene_path, opt.overrides));
    const auto toml = stored_scene_toml(opt.resume_dir);
    return toml && draws(parse_scene(*toml, "<stored scene>"));
  } catch (const std::exception&) {
    return false;
  }
}

bool sweep_needs_pictures(const SweepOptions& opt) {
  if (sweep::launched_by_mpi_launcher()) return true;
  if (opt.file.empty() || !opt.merge_dir.empty() || opt.list) return false;  // runs nothing
  try {
    for (const auto& run : sweep::load_sweep(opt.file).runs)
      if (draws(parse_scene(run.scene_toml, run.id))) return true;
  } catch (const std::exception&) {
  }
  return false;
}

}  // namespace gp
