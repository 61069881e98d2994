// `grainpulse run --resume DIR`: where an interrupted or killed run continues from.
//
// Two files can hold a checkpoint:
//   DIR/.checkpoint.h5  periodic checkpoint of a run that died (killed, full disk, ...);
//                       removed whenever a run ends properly, so if present it is the newest
//   DIR/run.h5          closed by an interrupted run (status "interrupted", checkpoint at the stop)
// Snapshot frames taken before the checkpoint are copied from run.h5, or from
// a dead run's hidden DIR/.run.h5.tmp (moved aside to DIR/.run.h5.resume while
// read) when it can still be opened.
#pragma once

#include <filesystem>
#include <memory>
#include <string>

#include "scene/scene.hpp"
#include "sinks/checkpoint_io.hpp"
#include "sinks/h5md_reader.hpp"

namespace gp {

struct ResumePoint {
  Scene scene;                        // as stored (canonical, every key); source_text as first given
  StoredCheckpoint checkpoint;
  std::filesystem::path from;         // the file holding the checkpoint
  std::unique_ptr<RunFile> frames;    // where earlier snapshot frames are copied from (null if none)
  std::int64_t frames_lost = 0;       // frames that could not be recovered (the dead run's file is unreadable)
  std::filesystem::path moved_aside;  // a dead run's temporary moved aside (removed by finish_resume), or empty
};

// Throws std::runtime_error naming DIR and why it cannot be resumed.
ResumePoint find_resume_point(const std::filesystem::path& dir);

// Once the resumed run's run.h5 is in place: removes the moved-aside temporary.
void finish_resume(ResumePoint& p);

}  // namespace gp
