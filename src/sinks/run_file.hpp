// Reading run.h5 back: validation (is this a complete grainpulse H5MD file?),
// and what `--resume` needs (scene, newest checkpoint, snapshot frames).
//
// Every failure is a RunFileError whose message starts with the path and says
// what is wrong in words a user can act on ("not an HDF5 file", "written by
// 'lammps', not grainpulse", "truncated or corrupt", ...).
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "sinks/checkpoint_io.hpp"

namespace gp {

struct RunFileError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct RunFileInfo {
  std::string status;           // completed | interrupted | failed | "" (file still being written)
  std::string creator_version;  // /h5md/creator version
  std::string scene_toml;       // canonical scene (/parameters scene)
  std::string scene_name;       // where the scene came from
  std::string scene_source;     // the scene text as given (/parameters scene_source)
  int dimension = 0;
  std::size_t grains = 0;
  std::int64_t snapshot_frames = 0;  // frames in /particles/column/position
  bool has_checkpoint = false;
};

// Checks the H5MD structure, our creator name and the datasets every reader
// relies on. unfinished = true accepts a file whose close() never ran (a
// crashed run's hidden temporary), which has no status yet.
RunFileInfo validate_run_file(const std::filesystem::path& path, bool unfinished = false);

struct SnapshotFrame {
  std::int64_t step = 0;
  double time = 0;
  std::vector<double> position, velocity;  // [N][dim], flattened
};

// A validated run.h5 opened read-only.
class RunFile {
 public:
  explicit RunFile(const std::filesystem::path& path, bool unfinished = false);
  ~RunFile();
  RunFile(const RunFile&) = delete;
  RunFile& operator=(const RunFile&) = delete;

  const RunFileInfo& info() const { return info_; }
  const std::filesystem::path& path() const { return path_; }
  // Newest intact checkpoint; why says why there is none.
  std::optional<StoredCheckpoint> checkpoint(std::string* why = nullptr) const;
  SnapshotFrame snapshot(std::int64_t frame) const;

 private:
  std::filesystem::path path_;
  RunFileInfo info_;
  long long file_ = -1;  // hid_t
};

}  // namespace gp
