// A stored run read back as the column it ran: run.h5's scene rebuilds the same column (the builder
// is deterministic), and each stored snapshot becomes that column's state and ColumnSnapshot at its
// time. `grainpulse render` draws them, `grainpulse export` writes them out; both read them here.
#pragma once

#include <cstddef>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "model/column.hpp"
#include "observers/snapshot.hpp"
#include "run/simulation.hpp"
#include "scene/scene.hpp"
#include "sinks/h5md_reader.hpp"

namespace gp {

class StoredRun {
 public:
  // Opens run_file (RunFileError naming it and the reason), parses its stored scene with overrides
  // applied (SceneError), builds the column and checks that the snapshots are its grains.
  StoredRun(const std::string& run_file, const std::vector<std::string>& overrides = {});

  const RunFile& file() const { return file_; }
  const Scene& scene() const { return scene_; }
  const Simulation& simulation() const { return *sim_; }
  const ColumnModel& model() const { return sim_->model(); }
  std::size_t snapshot_count() const { return file_.snapshot_count(); }

  // Snapshot k as the column's state at its time (displacements from the ground state, velocities).
  const ColumnState& read_state(std::size_t k);
  const ColumnState& state() const { return state_; }  // the one read last
  // And as a ColumnSnapshot of that state, contact forces from the column's force law when asked.
  ColumnSnapshot read_snapshot(std::size_t k, bool with_forces);

 private:
  RunFile file_;
  Scene scene_;
  std::unique_ptr<Simulation> sim_;
  ColumnState state_;
  std::vector<double> position_, velocity_;
};

}  // namespace gp
