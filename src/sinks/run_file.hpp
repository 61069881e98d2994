// Validating run.h5 (is this a complete grainpulse H5MD file?) and reading the
// checkpoint `--resume` continues from. sinks/h5md_reader.hpp reads the rest
// (snapshots, for `grainpulse render`) and calls validate_run_file first.
//
// Every failure is a RunFileError whose message starts with the path and says
// what is wrong in words a user can act on ("not an HDF5 file", "written by
// 'LAMMPS', not grainpulse", "truncated or corrupt", ...).
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

#include "sinks/checkpoint_io.hpp"
#include "sinks/h5md_reader.hpp"

namespace gp {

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

// The checkpoint an interrupted run's run.h5 ends on (sinks/checkpoint_io.hpp);
// nothing, with the reason in why, when it holds none or it is damaged.
std::optional<StoredCheckpoint> read_run_checkpoint(const std::filesystem::path& path, std::string* why = nullptr);

}  // namespace gp
