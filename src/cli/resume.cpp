#include "cli/resume.hpp"

#include <cstdio>
#include <optional>
#include <stdexcept>

#include <fmt/format.h>

#include "sinks/atomic_file.hpp"
#include "sinks/run_file.hpp"

namespace gp {

namespace fs = std::filesystem;

namespace {

bool present(const fs::path& p) {
  std::error_code ec;
  return fs::exists(p, ec);
}

Scene stored_scene(const fs::path& from, const std::string& toml, const std::string& name, const std::string& source) {
  try {
    Scene s = parse_scene(toml, name);
    s.source_text = source;
    return s;
  } catch (const SceneError& e) {
    throw std::runtime_error(fmt::format("{}: its stored scene no longer parses: {}", from.string(), e.what()));
  }
}

// A dead run's snapshot frames, from its temporary if that still opens.
void recover_frames(ResumePoint& p, const fs::path& dir) {
  const std::int64_t needed = p.checkpoint.snapshot_frames;
  if (needed == 0) return;
  const fs::path tmp = temp_path_for(dir / "run.h5"), aside = dir / ".run.h5.resume";
  // The resumed run writes its own temporary under the dead run's name: move that aside first.
  if (present(tmp) && std::rename(tmp.c_str(), aside.c_str()) != 0)
    throw std::runtime_error(fmt::format("{}: cannot move aside to {}", tmp.string(), aside.string()));
  if (present(aside)) p.moved_aside = aside;
  try {
    auto f = std::make_unique<RunFile>(aside);
    if (std::int64_t(f->snapshot_count()) >= needed) {
      p.frames = std::move(f);
      return;
    }
  } catch (const std::exception&) {
  }
  p.frames_lost = needed;
}

}  // namespace

ResumePoint find_resume_point(const fs::path& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw std::runtime_error(fmt::format("--resume {}: no such folder", dir.string()));
  const fs::path run_h5 = dir / "run.h5", sidecar = checkpoint_file_for(run_h5);
  std::string why;

  if (present(sidecar)) {
    try {
      CheckpointFile c = read_checkpoint_file(sidecar);
      ResumePoint p;
      p.scene = stored_scene(sidecar, c.scene_toml, c.scene_name, c.scene_source);
      p.checkpoint = std::move(c.checkpoint);
      p.from = sidecar;
      recover_frames(p, dir);
      return p;
    } catch (const std::exception& e) {
      why += "\n  " + std::string(e.what());
    }
  }
  if (present(run_h5)) {
    try {
      const RunFileInfo info = validate_run_file(run_h5);
      if (info.status == "completed") throw std::runtime_error(run_h5.string() + ": the run completed; there is nothing to resume");
      if (info.status == "failed")
        throw std::runtime_error(run_h5.string() + ": the run failed numerically; resuming would fail again (see summary.json)");
      std::string reason;
      auto ck = read_run_checkpoint(run_h5, &reason);
      if (!ck) throw std::runtime_error(run_h5.string() + ": " + reason);
      ResumePoint p;
      p.scene = stored_scene(run_h5, info.scene_toml, info.scene_name, info.scene_source);
      p.checkpoint = std::move(*ck);
      p.from = run_h5;
      if (p.checkpoint.snapshot_frames > 0) p.frames = std::make_unique<RunFile>(run_h5);
      return p;
    } catch (const std::exception& e) {
      why += "\n  " + std::string(e.what());
    }
  }
  if (why.empty())
    why = present(temp_path_for(run_h5))
              ? "\n  a run died here before its first checkpoint (set run.checkpoint_every to make long runs resumable)"
              : "\n  no run.h5 and no checkpoint in it";
  throw std::runtime_error(fmt::format("--resume {}: nothing to resume:{}", dir.string(), why));
}

void finish_resume(ResumePoint& p) {
  p.frames.reset();
  if (!p.moved_aside.empty()) {
    std::error_code ec;
    fs::remove(p.moved_aside, ec);
  }
}

}  // namespace gp
