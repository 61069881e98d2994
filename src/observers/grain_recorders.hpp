// Recorders a scene asks for, and only then: the vertical velocity of chosen
// grains (for power spectra, analysis.spectra_depths) and the kinetic energy
// per row at chosen times (analysis.ke_profile_times, the paper's Fig. 2).
// The Simulation owns them and calls sample() after every step; with the keys
// unset it builds none and nothing is recorded.
#pragma once

#include <vector>

#include "model/column.hpp"
#include "run/simulation.hpp"

namespace gp {

class VelocityRecorder {
 public:
  // One grain per depth (in 2D the grain in column 0 of that row), recorded
  // every `every` steps of length dt.
  VelocityRecorder(const ColumnModel& m, const std::vector<double>& depths, double dt, int every);
  void sample(const ColumnState& s);
  const std::vector<VelocityTrace>& traces() const { return traces_; }
  // Continues from a checkpoint's samples; throws std::runtime_error when they are not this recorder's grains.
  void restore(const std::vector<VelocityTrace>& traces);

 private:
  int every_;
  std::vector<VelocityTrace> traces_;
};

class KineticProfileRecorder {
 public:
  KineticProfileRecorder(const ColumnModel& m, std::vector<double> times);
  // Records a profile when the state's time first reaches the next requested time.
  void sample(const ColumnState& s);
  const std::vector<KineticProfile>& profiles() const { return profiles_; }
  // Continues from the profiles a checkpoint of state s holds; throws std::runtime_error when they are
  // not those this recorder would have taken by then.
  void restore(const std::vector<KineticProfile>& profiles, const ColumnState& s);

 private:
  const ColumnModel& m_;
  std::vector<double> times_;  // sorted, not yet recorded
  std::size_t next_ = 0;
  std::vector<KineticProfile> profiles_;
};

// Mean kinetic energy per grain present in each row, indexed by depth (0 = surface).
std::vector<double> kinetic_energy_by_depth(const ColumnModel& m, const ColumnState& s);

}  // namespace gp
