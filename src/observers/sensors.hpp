// Sensors ([[sensor]]): what an instrument on (or in) the column reads. Each averages `width` grains of one
// row (nearest its (x, y); kinds/column_kind.hpp, grains_near): their vertical velocity, and the dynamic
// contact force on them from below — the vertical force of the bonds to the row beneath, less its
// ground-state value, so a column at rest reads 0 and a compression reads positive. Sampled every `every` steps from t = 0 (the Simulation picks
// the front tracker's interval, ≤ 0.2 grain of travel at the column's fastest c0: the pulse, many grains
// long, is resolved many times over).
#pragma once

#include <cstdint>
#include <vector>

#include "model/column.hpp"
#include "scene/scene.hpp"

namespace gp {

struct SensorTrace {
  SensorDef def;              // as the scene gave it
  double x = 0, y = 0;        // the centre used ("middle" resolved)
  std::vector<int> grains;    // the grains averaged
  std::vector<std::int64_t> step;
  std::vector<double> time;
  std::vector<double> velocity;  // mean vz (negative: downward)
  std::vector<double> force;     // mean dynamic vertical contact force from below (positive: pushed up)
};

class SensorRecorder {
 public:
  SensorRecorder(const ColumnModel& m, const std::vector<SensorDef>& sensors, std::int64_t every);
  // Records when s.step is a multiple of every().
  void sample(const ColumnState& s);
  std::int64_t every() const { return every_; }
  const std::vector<SensorTrace>& traces() const { return traces_; }

 private:
  const ColumnModel& m_;
  std::int64_t every_;
  std::vector<SensorTrace> traces_;
  std::vector<std::vector<int>> below_;  // per sensor: the contacts from its grains to the row beneath
};

}  // namespace gp
