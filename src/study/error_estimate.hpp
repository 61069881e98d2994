// `grainpulse run --error-estimate`: step doubling. The run is repeated at
// dt/2 (dopri5: at tolerance/32, same sampling interval) and the arrival
// times at depths 100, 300, 1000, 3000 compared. The arrival time is the
// probe's (study/peak_probe.hpp: first large speed maximum of the grain or
// row at that depth), sampled on the main run's step grid in both runs; the
// difference estimates the main run's error, and for a method of order p the
// Richardson value difference · 2^p/(2^p − 1) is the estimate itself. The
// tracker's reported arrival_times are compared too: their difference also
// contains the tracker's sampling error, which does not shrink with dt.
#pragma once

#include <functional>
#include <vector>

#include <nlohmann/json.hpp>

#include "model/column.hpp"
#include "scene/scene.hpp"
#include "study/peak_probe.hpp"

namespace gp {

class Simulation;

// Depths 100, 300, 1000, 3000 that the run covers (≤ 0.95 until_depth).
std::vector<double> error_estimate_depths(const Scene& scene);

// Probes at several depths, fed by Simulation::set_step_observer.
class ArrivalProbes {
 public:
  ArrivalProbes(const ColumnModel& m, const std::vector<double>& depths, std::int64_t every, double grid);
  void observe(const ColumnState& s);
  std::vector<double> peak_times() const;

 private:
  std::vector<PeakProbe> probes_;
};

// Reruns `scene` at half the step of `main` (which has finished) and compares. stop() may abort the rerun (returns null).
nlohmann::json step_doubling_estimate(const Simulation& main, const std::vector<double>& depths,
                                      const std::vector<double>& main_peaks, const std::function<bool()>& stop = {});

}  // namespace gp
