// Reading a grainpulse run.h5 back: validation, the stored scene, snapshots.
//
// Used by `grainpulse render` to re-render a run without re-simulating. A file
// that is not HDF5, not H5MD, not written by grainpulse, or lacks the parts a
// caller needs is refused with a message naming the file and what is missing.
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace gp {

struct RunFileError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class RunFile {
 public:
  explicit RunFile(const std::filesystem::path& path);  // throws RunFileError
  ~RunFile();
  RunFile(const RunFile&) = delete;
  RunFile& operator=(const RunFile&) = delete;

  const std::filesystem::path& path() const;
  std::string scene_text() const;   // /parameters@scene (complete, canonical TOML)
  std::string status() const;       // root @status
  int dimension() const;
  std::size_t grains() const;
  std::size_t snapshot_count() const;  // 0 when the run stored no snapshots
  // Snapshot k: time, step, positions and velocities flattened [N][dim].
  void read_snapshot(std::size_t k, double& time, std::int64_t& step, std::vector<double>& position,
                     std::vector<double>& velocity) const;
  // Any stored dataset by path (e.g. "/observables/c_of_z/c"), as doubles; has() first: an older
  // run may lack it. unit_of gives its H5MD `unit` attribute ("" when it has none).
  bool has(const std::string& dataset) const;
  std::vector<double> read_doubles(const std::string& dataset) const;
  std::string unit_of(const std::string& dataset) const;
  // The sampled pulse front (time, depth), for on-frame text.
  void read_front(std::vector<double>& time, std::vector<double>& depth) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace gp
