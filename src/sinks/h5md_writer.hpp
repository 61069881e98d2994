// run.h5 in the H5MD 1.1 layout (https://www.nongnu.org/h5md/h5md.html):
//
//   /h5md                      version = [1, 1]; author/, creator/ (name, version)
//   /parameters                attrs scene (canonical TOML), scene_source (as given), summary (JSON)
//   /h5md/modules/units        version, system: what the `unit` strings mean (sinks/units.hpp)
//   /particles/column/box      attrs dimension (scalar), boundary; dataset edges (2D, 3D)
//   /particles/column/ground_state/position   [N][dim]  ground-state centres (x, z)
//   /particles/column/mass, present           [N]
//   /particles/column/position, velocity      step/time/value[T][N][dim]  (only with store.snapshots)
//   /particles/column/kinetic_energy          step/time/value[T][N]       (store.kinetic_energy)
//   /observables/contacts/force               step/time/value[T][C]       (store.contact_forces)
//   /observables/ground_state/{contacts [C][2], overlap [C], force [C]}
//   /observables/pulse_front/{depth,row,speed}            step/time/value
//   /observables/energy/{kinetic,contact,gravitational,total,sideways_kinetic}  step/time/value
//   /observables/c_of_z/{depth,c,c0,arrival}              time-independent
//   /observables/arrival_time                              [deepest+1] arrival at each depth
//   /observables/sensor_<k>/{velocity,force}             step/time/value, k from 1 ([[sensor]], observers/sensors.hpp)
//   /checkpoint/...                 interrupted runs: the state to resume from (sinks/checkpoint_io.hpp)
//   /  attrs status, interrupted, state_hash (FNV-1a of the final state's bits)
//
// Every dimensionful dataset carries an H5MD `unit` attribute (time datasets too); indices, counts
// and flags none.
//
// The file is written under a temporary name and renamed by close(), so a
// run.h5 that exists is always complete; status says completed/interrupted/failed.
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace gp {

class Simulation;
struct ColumnSnapshot;
struct ColumnModel;
struct ColumnState;

class H5mdWriter {
 public:
  explicit H5mdWriter(const std::filesystem::path& final_path);
  ~H5mdWriter();  // discards the temporary file if close() was not called
  H5mdWriter(const H5mdWriter&) = delete;
  H5mdWriter& operator=(const H5mdWriter&) = delete;

  // Model, ground state and scene: written once at the start.
  void write_static(const Simulation& sim);
  // Appends a position/velocity snapshot (time-dependent H5MD elements).
  void append_snapshot(const Simulation& sim);
  // Appends a snapshot frame read back from an earlier file (resume). The per-grain kinetic energy and
  // contact forces [store] asks for are derived from it, as for a live frame.
  void append_snapshot_frame(std::int64_t step, double time, const std::vector<double>& position,
                             const std::vector<double>& velocity);
  std::int64_t snapshot_frames() const;
  // Writes everything so far to disk (snapshot frames survive a kill up to here).
  void flush();
  // Observables and status (an interrupted run also gets a final checkpoint);
  // then close and rename into place.
  void close(const Simulation& sim, const std::string& status, const std::string& summary_json);
  const std::filesystem::path& temp_path() const;

 private:
  void write_static_impl(const Simulation& sim);
  void close_impl(const Simulation& sim, const std::string& status, const std::string& summary_json);
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Positions and velocities per grain as H5MD stores them (dimension components x, [y,] z per
// grain, positions absolute), from a state and back into one sized for the model.
void pack_components(const ColumnModel& m, const ColumnState& s, std::vector<double>& pos, std::vector<double>& vel);
void unpack_components(const ColumnModel& m, const std::vector<double>& pos, const std::vector<double>& vel, ColumnState& s);

}  // namespace gp
