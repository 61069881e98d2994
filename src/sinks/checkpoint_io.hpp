// Checkpoints on disk.
//
// Layout of a /checkpoint group (in run.h5 of an interrupted run, and in the
// checkpoint file below):
//   /checkpoint                     attrs step, time, active_from, front_row, deepest,
//                                   snapshot_frames, model/state/observer hashes, statistics
//   /checkpoint/{ux,uz,vx,vz,ax,az,bx,bz,uy,vy,ay,by}  the state arrays present for this column/integrator (kStateArrays)
//   /checkpoint/front/{step,time,depth,row,speed}
//   /checkpoint/energy/{step,time,kinetic,contact,gravitational,total,sideways_kinetic}
//   /checkpoint/recorders/velocity/vz_K, /checkpoint/recorders/kinetic_profiles/ke_K
//                                   the grain recorders' samples, when the scene records
//
// Periodic checkpoints (run.checkpoint_every) go to DIR/.checkpoint.h5, a
// small self-contained file (creator, scene, /checkpoint) written under a
// temporary name, fsync'ed and renamed over the previous one: whatever kills
// the run — SIGKILL, a full disk, a power cut — the last complete checkpoint
// survives. They are not kept inside run.h5's temporary because a failed
// write leaves that file unopenable ("truncated file: eof < EOA", measured
// with a file-size limit), taking any checkpoint in it along.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

#include <hdf5.h>

#include "run/checkpoint.hpp"
#include "scene/scene.hpp"

namespace gp {

struct StoredCheckpoint {
  Checkpoint checkpoint;
  std::int64_t snapshot_frames = 0;  // position/velocity frames in run.h5 when it was taken
};

// Writes the /checkpoint group (the file must not have one yet).
void write_checkpoint_group(hid_t file, const Checkpoint& c, std::int64_t snapshot_frames);
// Reads it back and verifies its hashes; nothing (with the reason in why) when absent or damaged.
std::optional<StoredCheckpoint> read_checkpoint_group(hid_t file, std::string* why = nullptr);

// The periodic checkpoint file next to run.h5.
std::filesystem::path checkpoint_file_for(const std::filesystem::path& run_h5);  // DIR/.checkpoint.h5

// Atomically replaces path with a checkpoint of a run of `scene`. Throws std::runtime_error naming the path.
void write_checkpoint_file(const std::filesystem::path& path, const Scene& scene, const Checkpoint& c,
                           std::int64_t snapshot_frames);

struct CheckpointFile {
  std::string scene_toml, scene_name, scene_source, creator_version;
  StoredCheckpoint checkpoint;
};
// Throws std::runtime_error "path: reason" when the file is missing, foreign or damaged.
CheckpointFile read_checkpoint_file(const std::filesystem::path& path);

}  // namespace gp
