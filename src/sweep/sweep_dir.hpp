// The sweep folder DIR:
//
//   DIR/sweep.toml        the sweep file it was made from (a different sweep file is refused)
//   DIR/base_scene.toml   the scene part (the [sweep] table blanked) every run starts from
//   DIR/runs/<id>/        one run: scene.toml (its complete scene), summary.json, run.h5
//   DIR/sweep.csv, .h5    the table (one row per run)
//   DIR/shards/           the tables of `--shard k/N` invocations
//
// Several processes may share DIR (shards of a Slurm array, MPI ranks on a
// shared file system): files they might write together are written under a
// per-process temporary name, and sweep.toml is created exclusively.
#pragma once

#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "sweep/sweep_file.hpp"
#include "sweep/sweep_table.hpp"

namespace gp::sweep {

// DIR cannot hold this sweep (made from another sweep file, or not a sweep folder): bad input.
struct SweepDirError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct SweepDir {
  std::filesystem::path root;
  std::filesystem::path manifest() const { return root / "sweep.toml"; }
  std::filesystem::path base_scene() const { return root / "base_scene.toml"; }
  std::filesystem::path run_dir(const SweepPoint& p) const { return root / "runs" / p.id; }
  std::filesystem::path table(const std::string& ext) const { return root / ("sweep." + ext); }
  std::filesystem::path shard_table(int k, int n, const std::string& ext) const {
    return root / "shards" / ("shard-" + std::to_string(k) + "-of-" + std::to_string(n) + "." + ext);
  }
};

// Who may work in DIR at once: one whole sweep (or one --merge), or any number of different shards.
// Two processes running the same runs would write the same files; the second is refused instead.
// (flock: released when the process ends, however it ends.)
class SweepLock {
 public:
  SweepLock() = default;
  SweepLock(SweepLock&& o) noexcept : fds_(std::move(o.fds_)) { o.fds_.clear(); }
  SweepLock& operator=(SweepLock&& o) noexcept;
  ~SweepLock();
  // shard < 0: the whole sweep (or a merge). Throws SweepDirError when another process holds it.
  static SweepLock acquire(const SweepDir& dir, int shard, int shards);

 private:
  std::vector<int> fds_;
};

// Makes DIR a folder for this sweep, or checks that it is one (same sweep file up to comments
// and blank lines), and locks it for this whole sweep or shard. Throws SweepDirError with the
// reason, std::runtime_error for I/O problems.
SweepLock prepare_sweep_dir(const SweepDir& dir, const SweepFile& sweep, int shard = -1, int shards = 1);

// The sweep file DIR was made from (for --merge). Throws SweepDirError when DIR is no sweep folder.
std::string read_manifest(const SweepDir& dir);

// The row of a run that ran in DIR before, if its scene is this run's scene (scene.toml) and it
// finished: completed only (resume), or failed too (merge: a failure is a result).
std::optional<SweepRow> finished_row(const SweepDir& dir, const SweepPoint& p, bool failed_too = false);

// Before a run (re)starts: the run folder without stale results, holding the run's scene.
void start_run_dir(const SweepDir& dir, const SweepPoint& p);

// Writes content to path through a temporary name unique to this process, then renames it.
void write_shared_file(const std::filesystem::path& path, const std::string& content);

}  // namespace gp::sweep
